// MSH 4.1: $Nodes never ends.
Merge "section_unterminated_41.msh";
// expect error: 'section_unterminated_41.msh', line 9, column 1: expected '$EndNodes', found 'end of file'
