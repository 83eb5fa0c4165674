// Mesh size fields are recorded (newf counts them); tests/lang/fields has the rest.
Field[1] = Distance;
Field[1].NodesList = {1, 2};
Printf("next field: %g", newf);
// expect: next field: 2
Field[2] = Threshold;
Field[2].SizeMin = 0.1;
Field[2].SizeMin *= 2;
Background Field = 2;
Field[5] = Nope;                   // expect error line 10, column 1: Unknown field type 'Nope' (the field types: Attractor, AttractorAnisoCurve, AutomaticMeshSizeField, Ball, BoundaryLayer, Box, Constant, Curvature, Cylinder, Distance, Extend, ExternalProcess, Frustum, Gradient, IntersectAniso, Laplacian, LonLat, MathEval, MathEvalAniso, Max, MaxEigenHessian, Mean, Min, MinAniso, Octree, Param, PostView, Restrict, Structured, Threshold)
