// expect error line 2, column 18: syntax error near ';'
Mesh.Algorithm = ;
