// A PostView field needs post-processing views, which do not exist yet: meshing with one
// is an error saying so.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};
Field[1] = PostView;
Field[1].ViewIndex = 0;
Background Field = 1;
Mesh 1;                             // expect error line 7, column 1: Field 1: a PostView field needs post-processing views, and the post-processing module is not implemented yet
