// The file ends inside $Elements.
Merge "elements_truncated.msh";
// expect error: 'elements_truncated.msh', line 13, column 1: expected an element tag (an integer), found 'end of file'
