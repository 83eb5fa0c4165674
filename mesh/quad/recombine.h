// Recombination of surface triangles into quadrangles and the surface smoother, on the
// mesh data model (used by the 2D driver through surface_parts.h, and by the
// `RecombineMesh;` and `OptimizeMesh "Laplace2D";` commands).
//
// Mesh.RecombinationAlgorithm: 0 simple (greedy by quality, quadrangles whose corners
// deviate at most `angle` degrees from a right angle), 1 blossom (Gmsh's graph: a
// minimum-cost perfect matching of the triangles, pairs and boundary links, see
// recombine.cpp; quadrangles of eta < 0.1 are split again by splitBadQuads), 2 simple full-quad and
// 3 blossom full-quad (the surface is meshed on every other node of its boundary, recombined, then
// every element is split into quadrangles: recombine_fullquad.cpp). Quadrangles keep the triangles'
// orientation.
#pragma once
#include <cstddef>
#include <functional>

#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/quality.h"

namespace geovm::mesh {

struct RecombineStats {
  std::size_t quads = 0, triangles = 0, badQuads = 0;  // badQuads: eta < 0.1
  QualitySummary eta;                                  // of the quadrangles
  std::size_t internalEdges = 0, boundaryEdges = 0;    // of the triangulation
  bool oddTriangles = false;       // blossom asked, odd number of triangles: simple done
  bool noPerfectMatching = false;  // blossom graph without a perfect matching
  double seconds = 0;
};

// Coordinates of any node of the mesh (pointers stay valid while no node is added).
using NodeCoords = std::function<const double*(Tag)>;

// Recombines the 3-node triangles of surface entity e. `fixed` says whether an edge
// (two node tags) is a curve edge that must stay (embedded curves); `algorithm` 0 or 1
// (the full-quad variants recombine as 0 or 1). New elements reuse the triangles' tags,
// lowest first; nextElement is lowered when those were the last tags given.
RecombineStats recombineTriangles(MeshEntity& e, const NodeCoords& coords,
                                  const std::function<bool(Tag, Tag)>& fixed, int algorithm,
                                  double angle, Tag& nextElement);

// Gmsh's last step of recombination: each quadrangle of eta below minEta becomes two
// triangles again, along the diagonal that gives the better worst gamma, unless one
// diagonal folds (Gmsh checks only the second: we check both). The first triangle keeps the
// quadrangle's tag, the second takes nextElement++. Returns the number of quadrangles split.
inline constexpr double kMinQuadEta = 0.1;  // Gmsh's threshold after recombination
std::size_t splitBadQuads(MeshEntity& e, const NodeCoords& coords, double minEta, Tag& nextElement);

// Gmsh's topological clean-up after recombination (Mesh.RecombineOptimizeTopology): each
// node of the surface (not of its boundary) shared by exactly two quadrangles and nothing
// else is removed, the two merged into one (repeated until none is left); returns the
// number of nodes removed.
std::size_t removeTwoQuadNodes(MeshEntity& e);

// Each quadrangle of interior nodes, not touching a triangle, whose opposite corners a and
// c both belong to exactly three quadrangles (a diamond) is removed by merging c into a at
// their middle (on `geom` when given), when that raises the worst eta of the quadrangles
// around them (repeated until none is left); returns the number of diamonds removed.
std::size_t removeDiamonds(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceShape* geom);

// Sweeps of smoothSurface per Mesh.Smoothing step after recombination: the quadrangles
// of a recombined triangulation need more relaxation than triangles (on a graded square,
// mean eta 0.73 after 1 sweep, 0.77 after 5).
inline constexpr int kQuadSmoothingSweeps = 5;

// Laplacian smoothing of the nodes of surface entity e (its own nodes; the boundary stays):
// `passes` sweeps moving each node to the mean of its neighbours along element edges,
// snapped to the surface `geom` (when given; `form` is its SurfaceForm) and refused when
// it would invert an element.
void smoothSurface(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceShape* geom,
                   int passes, geo::SurfaceForm form = geo::SurfaceForm::Other);

// Sets the counts and the quadrangles' eta statistics of st from surface entity e.
void quadStatistics(const MeshEntity& e, const NodeCoords& coords, RecombineStats& st);

// The log line Gmsh prints after recombining a surface, and the one before ("Blossom:
// N internal M closed", the triangulation's interior and boundary edges).
std::string blossomReport(const RecombineStats& st);
std::string recombineReport(const RecombineStats& st, bool blossom);

}  // namespace geovm::mesh
