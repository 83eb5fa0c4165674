// SyncModel; brings Gmsh's model up to date at once: a point that Coherence deletes
// afterwards stays in that model while its old curve lists it, so Point{:} still has
// it; without SyncModel the model never saw it (3 points). Expected values from gmsh
// 4.8.4 runs (gmsh sync_model.geo -0), with and without the SyncModel line.
Point(1) = {0, 0, 0, 0.5}; Point(2) = {0, 0, 0, 0.5};
Point(3) = {1, 0, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 3}; Line(2) = {2, 4};
SyncModel;
Coherence;
p[] = Point{:};
Printf("%g points", #p[]);
// expect: 4 points
