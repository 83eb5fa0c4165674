// A field type that does not exist.
Field[1] = NoSuchField;
// expect error line 2, column 1: Unknown field type 'NoSuchField' (the field types: Attractor, AttractorAnisoCurve, AutomaticMeshSizeField, Ball, BoundaryLayer, Box, Constant, Curvature, Cylinder, Distance, Extend, ExternalProcess, Frustum, Gradient, IntersectAniso, Laplacian, LonLat, MathEval, MathEvalAniso, Max, MaxEigenHessian, Mean, Min, MinAniso, Octree, Param, PostView, Restrict, Structured, Threshold)
