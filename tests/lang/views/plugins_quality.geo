// Plugin(AnalyseMeshQuality) on straight triangles and lines: minJ/maxJ and ICN
// ElementData views per dimension (ICN of the right isosceles triangle sqrt(3)/2, of
// lines 0 as Gmsh's). Expected values from a gmsh 4.8.4 run of this file.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 3; Transfinite Curve{2,4} = 2;
Transfinite Surface{1};
Mesh 2;
Plugin(AnalyseMeshQuality).ICNMeasure = 1;
Plugin(AnalyseMeshQuality).JacobianDeterminant = 1;
Plugin(AnalyseMeshQuality).CreateView = 1;
Plugin(AnalyseMeshQuality).Run;
Printf("%g %.10g %.10g", PostProcessing.NbViews, View[0].Min, View[0].Max); // expect: 2 1 1
Printf("%.10g %.10g", View[1].Min, View[1].Max); // expect: 0.8660254038 0.8660254038
Plugin(AnalyseMeshQuality).DimensionOfElements = 1;
Plugin(AnalyseMeshQuality).Run;
Printf("%g %g %g", PostProcessing.NbViews, View[2].Min, View[3].Max); // expect: 4 1 0
