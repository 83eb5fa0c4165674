// MSH 2.2: an element claims 2*10^9 tags (a std::bad_alloc abort before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "element_tag_count_22.msh";
// expect error: 'element_tag_count_22.msh', line 11, column 5: wrong number of element tags: 2000000000 does not fit in the file
