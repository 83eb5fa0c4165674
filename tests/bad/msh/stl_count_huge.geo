// A binary STL announcing 10^6 triangles and holding 1.
Merge "stl_count_huge.stl";
// expect error: 'stl_count_huge.geo', line 2, column 1: 'stl_count_huge.stl': binary STL announces 1000000 triangles but is truncated
