// Hexahedra and prisms by extrusion of a recombined transfinite square and a triangle;
// prism.msh is gmsh 4.8.4's -3 mesh, prism2.msh its -3 -order 2 mesh.
Point(1)={0,0,0,0.5}; Point(2)={1,0,0,0.5}; Point(3)={1,1,0,0.5}; Point(4)={0,1,0,0.5};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
Transfinite Curve{1,3}=3; Transfinite Curve{2,4}=3; Transfinite Surface{1}; Recombine Surface{1};
Point(5)={2,0,0,0.5}; Line(5)={2,5}; Line(6)={5,3}; Curve Loop(2)={5,6,-2}; Plane Surface(2)={2};
e[] = Extrude{0,0,1}{Surface{1,2}; Layers{2}; Recombine;};
Physical Volume("vol") = {1,2}; Physical Surface(3) = {1,2};
