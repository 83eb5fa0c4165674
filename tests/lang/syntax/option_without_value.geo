// args: -check_syntax
// expect error line 3, column 18: syntax error near ';'
Mesh.Algorithm = ;
