// Internal interface of the extruded volume meshers (volume_extrude.cpp: nodes and
// recombined layers; volume_subdivide.cpp: tetrahedra for layers without Recombine).
#pragma once
#include <cstdint>
#include <deque>
#include <vector>

#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/structured/extrude_common.h"
#include "mesh/volume_mesher.h"

namespace geovm::mesh {

inline constexpr int kTriangle = 2, kQuadrangle = 3, kTetrahedron = 4, kHexahedron = 5, kPrism = 6,
                     kPyramid = 7;

// Adds the nodes of the volume's boundary (its surfaces, their curves and points).
void insertVolumeBoundary(const geo::Kernel& k, const Mesh& mesh, int volume, PointLocator& pos);

// Gmsh's tolerance for finding nodes: Geometry.Tolerance times the model's size (the
// diagonal of Kernel::modelBox).
double nodeTolerance(const geo::Kernel& k);

// The nodes above each source node at every layer boundary, found by position once per
// node (the references returned stay valid: columns live in a deque, reached from each
// tag up to maxTag through a 4-byte slot number, so only the source's nodes cost a column).
class LayerColumns {
 public:
  LayerColumns(const PointLocator& pos, const NodeIndex& nodes, const LayerPlacement& at,
               Tag maxTag, int volume);
  const std::vector<Tag>& column(Tag t);
  // Gives node t's column in advance: the nodes known at each boundary, 0 where the
  // look-up by position is still to be made (column() makes it).
  void preset(Tag t, std::vector<Tag> known);
  size_t layers() const { return at_.size(); }  // layer boundaries, source included

 private:
  const PointLocator& pos_;
  const NodeIndex& nodes_;
  const LayerPlacement& at_;
  std::vector<Tag>& slot(Tag t);    // t's column, made empty and incomplete on first use
  std::vector<std::int32_t> slot_;  // -1: no column yet
  std::deque<std::vector<Tag>> columns_;
  std::vector<char> complete_;  // by slot
  int volume_;
};

// Reverses the volume elements of negative volume, as Gmsh does after meshing volumes.
void orientVolumeElements(MeshEntity& e, const NodeIndex& nodes);

// Gmsh's subdivision of the volumes extruded without Recombine: every prism of their
// layers is cut into 3 tetrahedra whose diagonals on each prism face agree with the
// neighbours', and their lateral surfaces are re-triangulated along the same diagonals.
// Returns the number of tetrahedra made.
// `normals`: those of the boundary layers (null when the model has none).
size_t subdivideExtrudedVolumes(const geo::Kernel& k, Mesh& mesh,
                                const BoundaryLayerNormals* normals, Tag& nextElement, Log& log);

}  // namespace geovm::mesh
