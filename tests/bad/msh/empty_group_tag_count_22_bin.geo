// binary MSH 2.2: an empty element group claiming 2^30-1 tags per element, then a
// group of one element with 10^9 tags (found by fuzz_mesh_readers: a 4 GB allocation
// for the empty group's record before the fix).
Merge "empty_group_tag_count_22_bin.msh";
// expect error line 4, column 1: 'empty_group_tag_count_22_bin.msh', byte 152: an element group of 1 with 1000000000 tags and 2 nodes each does not fit in the file
