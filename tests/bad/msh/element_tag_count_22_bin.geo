// binary MSH 2.2: an element group claims 2*10^9 tags per element: a clear error naming
// the file, the line (or byte) and the value.
Merge "element_tag_count_22_bin.msh";
// expect error line 3, column 1: 'element_tag_count_22_bin.msh', byte 140: an element group of 1 with 2000000000 tags and 2 nodes each does not fit in the file
