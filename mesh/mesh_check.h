// The consistency checks of -check, as Gmsh's checkMeshCoherence: duplicate nodes,
// duplicate elements (elements whose barycentres coincide), elements of negative or zero
// measure and nodes that no element of the mesh's dimension uses, each logged in Gmsh's
// words. Points closer than the tolerance in every coordinate count as the same.
#pragma once
#include <vector>

#include "common/log.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

struct DuplicateNode {
  Tag tag;
  double xyz[3];
};

// Checks `mesh` with tolerance `relTol` times its bounding box's diagonal (Gmsh's
// Geometry.Tolerance), logging what it finds; returns the nodes involved in duplicates,
// by tag (Gmsh lists them in duplicate_nodes.pos). A mesh without elements is not checked.
std::vector<DuplicateNode> checkMeshCoherence(const Mesh& mesh, double relTol, Log& log);

}  // namespace geovm::mesh
