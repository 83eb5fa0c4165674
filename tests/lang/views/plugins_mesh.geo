// Plugins on mesh-based views of a transfinite 2x1 rectangle (the same mesh as gmsh's):
// NewView (node data by default, element data of a physical group, NumComp, Value),
// ModifyComponents in place (node data once per node; element data once per node of
// the element, so "v0 + 1" adds 3 on a triangle, as gmsh), MathEval and Integrate of
// them (Dimension; Visible leaves out hidden entities). Expected values from a gmsh
// 4.8.4 run of this file.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 5; Transfinite Curve{2,4} = 3; Transfinite Surface{1};
Physical Surface(7) = {1};
Mesh 2;
Plugin(NewView).Run;
Printf("%g views: %g steps, %g %g", PostProcessing.NbViews, View[0].NbTimeStep, View[0].Min, View[0].Max); // expect: 1 views: 1 steps, 0 0
Plugin(ModifyComponents).Expression0 = "1 + x*y";
Plugin(ModifyComponents).Run;
Printf("%g %g", View[0].Min, View[0].Max); // expect: 1 3
Plugin(Integrate).Dimension = 2;
Plugin(Integrate).Run;
Printf("%.10g", View[1].Max); // expect: 2.958333333
Plugin(Integrate).Dimension = 1;
Plugin(Integrate).View = 0;
Plugin(Integrate).Run;
Printf("%.10g", View[2].Max); // expect: 9
Plugin(NewView).Type = "ElementData";
Plugin(NewView).NumComp = 3;
Plugin(NewView).Value = 2;
Plugin(NewView).PhysicalGroup = 7;
Plugin(NewView).Run;
Printf("%g steps, %g %g, %g views", View[3].NbTimeStep, View[3].Min, View[3].Max, PostProcessing.NbViews); // expect: 1 steps, 3.4641 3.4641, 4 views
Plugin(ModifyComponents).View = 3;
Plugin(ModifyComponents).Expression0 = "v0 + 1";
Plugin(ModifyComponents).Expression1 = "x";
Plugin(ModifyComponents).Run;
Printf("%g %g", View[3].Min, View[3].Max); // expect: 5.38516 5.74456
Plugin(Integrate).View = 3;
Plugin(Integrate).Dimension = -1;
Plugin(Integrate).Run;
Printf("%.10g", View[4].Max); // expect: 4
Plugin(MathEval).View = 0;
Plugin(MathEval).Expression0 = "v0*2 + x";
Plugin(MathEval).Run;
Printf("%g %g %g", View[5].Min, View[5].Max, View[5].NbTimeStep); // expect: 2 8 1
Hide {Line{1,2};}
Plugin(Integrate).View = 0;
Plugin(Integrate).Dimension = 1;
Plugin(Integrate).Run;
Printf("%.10g", View[6].Max); // expect: 5
Plugin(Integrate).Visible = 0;
Plugin(Integrate).Run;
Printf("%.10g", View[7].Max); // expect: 9
