// An ASCII STL facet with two vertices.
Merge "stl_facet_short.stl";
// expect error: 'stl_facet_short.stl', line 6, column 1: expected 'vertex'
