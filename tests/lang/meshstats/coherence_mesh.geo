// Coherence Mesh; (Gmsh's removeDuplicateMeshVertices): the 5 nodes the two squares' meshes
// duplicate on x = 1 (AutoCoherence off: separate points and curves there) are merged
// into the first surface's; a second Coherence Mesh finds none. Node counts and the
// "Found N duplicate nodes" lines from gmsh 4.8.4 -0 on this file (the log lines as gmsh's too).
Geometry.AutoCoherence = 0;
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25}; Point(3) = {1, 1, 0, 0.25}; Point(4) = {0, 1, 0, 0.25};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Point(5) = {1, 0, 0, 0.25}; Point(6) = {2, 0, 0, 0.25}; Point(7) = {2, 1, 0, 0.25}; Point(8) = {1, 1, 0, 0.25};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(2) = {2};
Transfinite Curve {1:8} = 5; Transfinite Surface {1, 2};
Mesh 2;
Printf("%g nodes", Mesh.NbNodes);
// expect: 50 nodes
Coherence Mesh;
Printf("%g nodes", Mesh.NbNodes);
// expect: 45 nodes
Coherence Mesh;
Printf("%g nodes", Mesh.NbNodes);
// expect: 45 nodes
