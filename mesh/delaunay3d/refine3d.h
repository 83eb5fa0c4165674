// Delaunay refinement of a boundary-conforming tetrahedral mesh (tet_kernel.h) to a mesh
// size, as Gmsh 4.8.4's Delaunay mesher grows its volumes: a tetrahedron whose
// circumradius exceeds the mean of its corners' sizes gets a point at its
// circumcentre, whose size is the corners' sizes interpolated there, capped by the
// background field. Candidates are made in rounds (every tetrahedron too large at the
// start of the round), sorted along a Hilbert curve, and inserted one after the other
// while the tetrahedron that made each is still in the mesh (this spreads each round's
// points: a cavity that swallowed another candidate's tetrahedron already cut it).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/delaunay3d/tet_kernel.h"

namespace geovm::mesh::d3 {

// The background size at point p (the field, clamped and scaled as the options say).
using SizeAt = std::function<double(const double* p)>;

struct RefineStats {
  size_t inserted = 0, refused = 0, rounds = 0;
  double level = 0;  // the radius ratio of the round's level (the largest still refined)
};

// Refines m until no tetrahedron's circumradius exceeds `radiusFactor` times its size:
// the smaller of the means of its corners' two sizes when `extendFromBoundary` (Gmsh's
// Mesh.MeshSizeExtendFromBoundary), else the mean of their background sizes. A new
// point's sizes are the boundary sizes interpolated there and `bgmAt`; points closer
// than minDistanceFactor times their size to an existing point are refused.
// `progress` (may be empty) hears after each round. `threads` share the evaluation of
// the candidates and their Hilbert keys (the insertions stay in order on one): the same
// mesh for any number.
RefineStats refineMesh(TetMesh& m, const SizeAt& bgmAt, bool extendFromBoundary,
                       double radiusFactor, double minDistanceFactor,
                       const std::function<void(const RefineStats&, size_t candidates)>& progress,
                       int threads = 1);

// The index of point p (inside the box lo..hi) along a Hilbert curve of 2^bits cells a side.
uint64_t hilbertIndex(const double* p, const double* lo, const double* hi, int bits = 16);

}  // namespace geovm::mesh::d3
