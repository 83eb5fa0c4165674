// expect error line 2, column 5: syntax error near '{'
x = { Volume{1}; Delete; };
