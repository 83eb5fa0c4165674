// Internal interface of the 2D refinement and optimisation passes (tri2d_refine.cpp,
// tri2d_quality.cpp): the per-vertex size field and the passes that work on a classified
// constrained Delaunay triangulation.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh/tri2d/delaunay2d.h"
#include "mesh/tri2d/tri2d_core.h"

namespace geovm::mesh::tri2d {

// The size field at the triangulation's vertices: an isotropic size h (interpolated for new
// points) and the metric used to measure lengths, M = {m11, m12, m22}.
struct SizeField {
  const Tri2DOptions* opt = nullptr;
  BigVector<double> h;  // per vertex
  BigVector<double> m;  // 3 per vertex
  // Sets vertex v's size from the callbacks and, when extending from the boundary, from the
  // interpolated size hInterp (<= 0 or inf: none).
  void set(int v, double x, double y, double hInterp);
};

// Metric-aware quality of triangle abc under metric m (nullptr: Euclidean): 2 r / R.
double gammaMetric(const double* a, const double* b, const double* c, const double* m);
// Circumradius of abc in metric m, normalised so an equilateral triangle of unit metric
// edges has 1.
double radiusRatio(const double* a, const double* b, const double* c, const double* m);

struct RefineStats {
  bool hitLimit = false;
  int64_t rejected = 0;
};
RefineStats refine(Triangulation& t, SizeField& size, const Tri2DOptions& opt);
// MeshAdapt (tri2d_adapt.cpp): edge splits, collapses, swaps and smoothing of a classified
// constrained triangulation until every edge has about the size field's length. Vertices
// below firstFree (the input and bounding points) are never moved or removed.
RefineStats adapt(Triangulation& t, SizeField& size, const Tri2DOptions& opt, int firstFree);

// Shape quality 4 sqrt(3) A / sum of squared edge lengths in metric m (nullptr: Euclidean).
double shapeQuality(const double* a, const double* b, const double* c, const double* m);
// Quality edge swaps of free inside edges that raise the worse of the two triangles'
// shape qualities (a work list from the triangles of quality below `below`, edges whose
// worse triangle is at least that good are left alone); returns the flip count.
int64_t qualitySwaps(Triangulation& t, const SizeField& size, int64_t maxFlips, double below);
// Removes free vertices with 3 or 4 incident triangles when the retriangulated hole (one
// or two triangles) is better than their star. Returns the number removed.
int64_t removeLowValence(Triangulation& t, const SizeField& size, int firstFree);
// Moves the free vertices of triangles of shape quality below `below` to the best of a few
// candidate positions (maximising the worst quality of their star).
void optimizeWorst(Triangulation& t, const SizeField& size, int firstFree, double below);
// One Laplacian smoothing pass over vertices >= firstFree (never the input points).
void laplaceSmooth(Triangulation& t, const SizeField& size, int firstFree);

}  // namespace geovm::mesh::tri2d
