// MSH 2.2: element tag 2^64-1 (the next tag after it wraps to 0): a clear error naming
// the file, the line (or byte) and the value.
Merge "element_tag_huge_22.msh";
// expect error: 'element_tag_huge_22.msh', line 11, column 1: element tag 18446744073709551615 is too large for a file of 1 elements (at most 1048576)
