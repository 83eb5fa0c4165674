// The structured grid shared by the transfinite surface meshers (transfinite_surface.cpp
// and, for Mesh.TransfiniteTri, transfinite_tri.cpp) and the volume one
// (transfinite_volume.cpp).
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "geometry/kernel.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

// A structured grid of (L+1) x (H+1) nodes; 3-sided grids repeat the first corner
// along the side i = 0.
struct Grid {
  int L = 0, H = 0;
  std::vector<Tag> tag;
  std::vector<Eigen::Vector2d> uv;
  std::vector<geo::Vec3> xyz;
  std::vector<char> fresh;  // 1 for the grid's own (interior) nodes
  size_t at(int i, int j) const { return size_t(i) * (H + 1) + j; }
};

// The boundary list from corner 0 towards corner 1, the corner positions in it, and the
// grid sides' sizes, with Gmsh's checks.
struct Sides {
  std::vector<Tag> nodes;
  int N[4] = {0, 0, 0, 0};
};

// The grid of a transfinite surface already meshed by meshTransfiniteSurface (tags
// only: its boundary nodes from the corners, its interior nodes from the surface's
// nodes, created i by i, j by j); fourSided is false for 3-sided grids. Throws
// ScriptError when the surface's nodes are not such a grid (Mesh.TransfiniteTri).
Grid transfiniteSurfaceGrid(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                            const Mesh& mesh, int surface, bool& fourSided);

// Normalised arc lengths (0 to 1) of the boundary nodes x[a..b].
std::vector<double> arcFractions(const std::vector<geo::Vec3>& x, int a, int b);

// Mesh.TransfiniteTri's grid of a 3-sided surface with three equal sides (Gmsh's
// "transfinite3"): interior nodes (i, j < i) interpolated along the rays from the first
// corner; nodes j >= i are the third side's.
void interpolateTriangleGrid(Grid& g, const Sides& sd, const std::vector<Eigen::Vector2d>& U,
                             const std::vector<geo::Vec3>& X, const geo::SurfaceShape& geom);
// Gmsh's elastic smoother of those grids (n sweeps).
void smoothTriangleGrid(Grid& g, int sweeps, const geo::SurfaceShape& geom);
// Their elements: triangles, or quadrangles and triangles by arrangement (-1 Left,
// 1 Right, +-2 Alternate) with Recombine.
void makeTriangleGridElements(SurfaceMeshContext& ctx, MeshEntity& e, const Grid& g, bool quads,
                              int arrangement);

}  // namespace geovm::mesh
