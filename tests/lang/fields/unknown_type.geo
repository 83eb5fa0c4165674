// An unknown field type is an error listing the types.
Field[1] = Ball;
Field[2] = Sphere;                  // expect error line 3, column 1: Unknown field type 'Sphere' (the field types: Attractor, AttractorAnisoCurve, AutomaticMeshSizeField, Ball, BoundaryLayer, Box, Constant, Curvature, Cylinder, Distance, Extend, ExternalProcess, Frustum, Gradient, IntersectAniso, Laplacian, LonLat, MathEval, MathEvalAniso, Max, MaxEigenHessian, Mean, Min, MinAniso, Octree, Param, PostView, Restrict, Structured, Threshold)
