// The 2D triangulation kernel's public interface: Delaunay triangulation of a point set,
// constrained Delaunay triangulation of a domain bounded by fixed segments (with holes,
// embedded points and embedded segments), and its refinement to a size field by Delaunay
// refinement (Gmsh's "Delaunay", algorithm 5), Frontal-Delaunay (algorithm 6, after
// Rebay) or MeshAdapt (algorithm 1: local splits, collapses and swaps), followed by
// optional edge swaps and Laplacian smoothing.
// Everything works on flat arrays of 2D (parameter-space) coordinates; the caller drives it
// with callbacks for the size field and, on curved surfaces, a 2x2 metric.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/tri2d/tri2d_core.h"

namespace geovm::mesh {

// A 2D domain: points, boundary segments and embedded constraints.
struct Tri2DInput {
  std::vector<double> xy;             // 2 per point
  std::vector<int> segments;          // 2 per boundary segment: closed loops (outer + holes)
  std::vector<int> embeddedSegments;  // 2 per segment kept inside the domain
  // Target size at each input point (<= 0 or missing: the mean length of the point's
  // boundary segments). Input points in no segment are embedded points.
  std::vector<double> pointSize;
};

// Delaunay: Gmsh's algorithm 5; Frontal: 6 (Frontal-Delaunay); MeshAdapt: 1 (edge splits,
// collapses and swaps from the constrained triangulation of the boundary, tri2d_adapt.cpp).
enum class Tri2DAlgorithm { Delaunay, Frontal, MeshAdapt };

struct Tri2DOptions {
  Tri2DAlgorithm algorithm = Tri2DAlgorithm::Frontal;
  bool refine = true;  // false: the constrained Delaunay triangulation of the input only
  // Target size at a parameter point (empty: none). Returning <= 0 means "no constraint".
  std::function<double(double u, double v)> size;
  // Optional metric m = {m11, m12, m22} at a parameter point: lengths are measured as
  // sqrt(d^T M d) and the target length in the metric is 1 (so an isotropic size h is
  // M = I / h^2). When given, it replaces `size` and the boundary sizes for refinement.
  std::function<void(double u, double v, double m[3])> metric;
  // Optional first fundamental form g = J^T J = {du.du, du.dv, dv.dv} of a parametrised
  // surface at a parameter point (J = [dP/du dP/dv]): the metric is then g / h^2 with h the
  // isotropic size at the point (boundary sizes, `size`, factor and bounds, all 3D lengths),
  // so that triangles have size h on the surface. Ignored when `metric` is given.
  std::function<void(double u, double v, double g[3])> firstForm;
  bool anisotropic() const { return metric || firstForm; }
  bool extendFromBoundary =
      true;  // interpolate the boundary sizes (Mesh.MeshSizeExtendFromBoundary)
  // The sizes at the input points as Gmsh sets them (the surface mesher asks for it): the
  // shortest edge at the point in the constrained triangulation of the input (so that
  // thin parts of the domain are refined across), at least half of the longest boundary
  // segment at it; isolated points keep a smaller given size. False: the given size, else
  // the mean length of the point's segments. `inputDistance` measures the edge between
  // two input points (3D length on a surface; empty: the length in the plane).
  bool sizeFromInitialMesh = false;
  std::function<double(int a, int b)> inputDistance;
  double sizeFactor = 1.0;  // Mesh.MeshSizeFactor
  double minSize = 0.0, maxSize = 1e22;
  int smoothingSteps = 1;         // Mesh.Smoothing: Laplacian passes after refinement
  bool optimizeSwaps = true;      // quality edge swaps after refinement
  int64_t maxPoints = 100000000;  // refinement stops (with a flag) beyond this many points
};

struct Tri2DMesh {
  std::vector<double> xy;        // 2 per node: the input points first, unchanged, then new nodes
  std::vector<int> tris;         // 3 per triangle, counter-clockwise
  std::vector<int> duplicateOf;  // per input point: -1, or the earlier point it coincides with
  // Refinement stopped at Tri2DOptions::maxPoints before meeting the size field: the only
  // way an algorithm fails on valid input (invalid input throws Tri2DError, whatever the
  // algorithm), so the flag Mesh.AlgorithmSwitchOnFailure looks at to retry with MeshAdapt.
  bool hitPointLimit = false;
  int64_t rejectedPoints = 0;     // refinement points refused (outside, encroaching, ...)
  double seconds[3] = {0, 0, 0};  // wall time: constrained triangulation, refinement, optimisation
};

// Constrained Delaunay triangulation of the domain, refined as the options say. Throws
// Tri2DError on invalid input (a node on a segment, crossing segments, open loops).
Tri2DMesh triangulate2D(const Tri2DInput& in, const Tri2DOptions& opt);

// Delaunay triangulation of a point set (its convex hull). Throws Tri2DError when all
// points are collinear.
Tri2DMesh delaunay2D(const std::vector<double>& xy);

// Triangle quality gamma = 2 * inradius / circumradius (1: equilateral, 0: degenerate).
double triangleGamma(const double* a, const double* b, const double* c);
struct QualityStats {
  double minGamma = 0, meanGamma = 0;
  int64_t count = 0;
};
QualityStats qualityStats(const std::vector<double>& xy, const std::vector<int>& tris);

// What checkTriangulation verifies.
struct CheckSpec {
  std::vector<int> boundary;  // 2 per segment: must be exactly the edges used by one triangle
  std::vector<int> embedded;  // 2 per segment: must be interior edges
  double expectedArea = -1;   // > 0: total area must match to 1e-12 relative
  bool delaunay = true;       // every free edge locally (constrained) Delaunay
};
// Checks a triangulation's invariants: every edge shared by at most two triangles (exactly
// two unless it is a boundary segment), boundary edges equal to the given segments, all
// triangles strictly counter-clockwise (exact orient2d), the area, the (constrained)
// Delaunay property. Returns "" when valid, else a description of the first problems.
std::string checkTriangulation(const std::vector<double>& xy, const std::vector<int>& tris,
                               const CheckSpec& spec);

}  // namespace geovm::mesh
