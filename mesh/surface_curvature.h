// Surface curvature as the curve mesh sizes read it: Gmsh sizes a curve point by
// Mesh.MeshSizeFromCurvature from the largest of the curve's own curvature and the
// largest principal curvature of every surface the curve bounds, at that point
// (BackgroundMeshTools' max_surf_curvature).
#pragma once
#include <functional>

#include "geometry/kernel.h"

namespace geovm::mesh {

// The largest principal curvature |k| of surface s at (u, v), from its tangents and the
// normal's derivatives by central differences of steps hu, hv (0 where the
// parametrisation degenerates); exactly where s is also a geo::SurfaceCurvatureQuery.
double maxSurfaceCurvature(const geo::SurfaceShape& s, double u, double v, double hu, double hv);

// For kernel k: (curve, t) -> the largest curvature of the non-planar surfaces bounded
// by `curve` at its point of parameter t (0 when there is none). The function keeps the
// surfaces' shapes it has met; k must outlive it.
std::function<double(int curve, double t)> boundedSurfacesCurvature(const geo::Kernel& k);

}  // namespace geovm::mesh
