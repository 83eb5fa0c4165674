// Plugin(AnalyseMeshQuality) on a mesh of one tetrahedron (the corner of a unit cube):
// 2D and 3D elements (DimensionOfElements 4), Gmsh's ICN 3 det^(2/3) / |J|^2 of the map
// from the regular tetrahedron. Expected values from a gmsh 4.8.4 run of this file.
Point(1) = {0,0,0,10}; Point(2) = {1,0,0,10}; Point(3) = {0,1,0,10}; Point(4) = {0,0,1,10};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,1}; Line(4) = {1,4}; Line(5) = {2,4}; Line(6) = {3,4};
Curve Loop(1) = {1,2,3}; Plane Surface(1) = {1};
Curve Loop(2) = {1,5,-4}; Plane Surface(2) = {2};
Curve Loop(3) = {2,6,-5}; Plane Surface(3) = {3};
Curve Loop(4) = {3,4,-6}; Plane Surface(4) = {4};
Surface Loop(1) = {1,2,3,4}; Volume(1) = {1};
Mesh 3;
Plugin(AnalyseMeshQuality).ICNMeasure = 1;
Plugin(AnalyseMeshQuality).JacobianDeterminant = 1;
Plugin(AnalyseMeshQuality).CreateView = 1;
Plugin(AnalyseMeshQuality).DimensionOfElements = 4;
Plugin(AnalyseMeshQuality).Run;
Printf("%g %g %.10g %.10g", PostProcessing.NbViews, Mesh.NbTetrahedra, View[0].Min, View[1].Min); // expect: 4 1 1 0.8660254038
Printf("%.10g %.10g", View[2].Min, View[3].Min); // expect: 1 0.8399473666
Printf("%.10g", View[1].Max); // expect: 1
