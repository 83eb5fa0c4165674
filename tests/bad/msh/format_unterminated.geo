// $MeshFormat without its end.
Merge "format_unterminated.msh";
// expect error: 'format_unterminated.msh', line 3, column 1: expected '$EndMeshFormat', found 'end of file'
