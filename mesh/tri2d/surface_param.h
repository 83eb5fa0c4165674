// Unstructured meshing of one surface in its parameter space: plane surfaces in a frame of
// their plane, and curved ones (filled 3- and 4-sided surfaces, `In Sphere` fillings,
// surfaces of extrusion and revolution, plane surfaces drawn on a PolarSphere) in Gmsh's
// parametrisation of them. Boundary nodes get (u, v) from their curve parameters where
// the side of the parameter square is known (else by projection), embedded points and
// curves (`Point|Curve{..} In Surface{s}`) by projection; the 2D kernel triangulates and
// refines there, under the metric J^T J / h^2 the surface induces (so triangles have
// size h in 3D), and the result becomes the surface's mesh: new nodes keep their (u, v).
#pragma once
#include <string>

#include "mesh/surface_parts.h"
#include "mesh/tri2d/delaunay2d.h"

namespace geovm::mesh {

// What the kernel does for a Mesh.Algorithm / `MeshAlgorithm Surface{..} = n` value.
struct AlgorithmChoice {
  Tri2DAlgorithm algorithm = Tri2DAlgorithm::Frontal;
  bool refine = true;    // false: the initial (boundary) mesh only (algorithm 3)
  std::string fallback;  // not empty: the value is not implemented, and why (for a warning)
};
AlgorithmChoice surfaceAlgorithm(int requested, bool plane);

// The algorithm value surface s asks for (its own, else Mesh.Algorithm).
inline int requestedAlgorithm(const geo::SurfaceAttributes& a,
                              const SurfaceMeshSettings& settings) {
  return a.meshAlgorithm > 0 ? a.meshAlgorithm : settings.algorithm;
}

// The kernel's options for a surface asking for algorithm `requested` (sizes, bounds,
// smoothing; `meshSizeFromBoundary` is the surface's MeshSizeFromBoundary, -1 if unset);
// the size and metric callbacks are the caller's.
Tri2DOptions surfaceKernelOptions(const SurfaceMeshSettings& settings, int requested, bool plane,
                                  int meshSizeFromBoundary);

// Anisotropic meshing (metric_surface.cpp): for a surface asking for algorithm 7 (BAMG)
// under an anisotropic background field (settings.metric), installs the field's metric
// pulled back to the parameter plane scaled by (su, sv) (x = su u, y = sv v), bounded by
// Mesh.AnisoMax, in place of the sizes; false (opt unchanged) otherwise.
bool setBackgroundMetric(Tri2DOptions& opt, const SurfaceMeshSettings& settings, int requested,
                         int tag, const geo::SurfaceShape& g, double su, double sv);

// The triangulation of `in` refined to opt.metric as Gmsh's BAMG loop does it (see
// metric_surface.cpp): from the isotropic mesh, adapted to the metric sampled at the
// nodes of the previous mesh, keeping them, until the triangle count settles.
Tri2DMesh triangulateInMetric(const Tri2DInput& in, const Tri2DOptions& opt);

// The 3D distance between two nodes of the points' and curves' meshes.
double nodeDistance(const NodeIndex& nodes, Tag a, Tag b);

// Meshes surface s (any kind the unstructured path takes) with triangles; returns their count.
size_t meshParametricSurface(SurfaceMeshContext& ctx, int s);

}  // namespace geovm::mesh
