// 3D meshing of the model's volumes: volumes made by a layered extrusion
// (`Extrude … { Surface{…}; Layers{…}; Recombine; }`, volume_extrude.cpp) and the others
// into tetrahedra (tet_mesher.h); transfinite volumes by transfinite_volume.h.
#pragma once
#include <functional>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/fields/field.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

class TetgenRunner;

// The Mesh.* options of the 3D meshers.
struct VolumeMeshSettings {
  int algorithm = 1;   // Mesh.Algorithm3D (1 Delaunay; the others fall back to it)
  ViewSamplers views;  // the session's views (boundary layers `Using View[i]`)
  // The background field's value at a point (boundary layers `Using View[-5]`; empty: no
  // background field).
  std::function<double(double x, double y, double z)> backgroundSize;
  double sizeFactor = 1.0;  // Mesh.MeshSizeFactor
  double sizeMin = 0.0, sizeMax = 1e22;
  bool extendFromBoundary = true;  // Mesh.MeshSizeExtendFromBoundary
  bool shortestBoundaryEdge =
      false;         // ... = 2: a boundary node's size is its shortest edge, else its longest
  int optimize = 1;  // Mesh.Optimize
  double optimizeThreshold = 0.3;  // Mesh.OptimizeThreshold
  // Mesh.MaxNumThreads3D, else General.NumThreads (-nt): threads sharing the parts of the
  // work whose results do not depend on their number (the same mesh for any).
  int threads = 1;

  // The background field's size at a point of a volume (the model size when there is no
  // field and the boundary does not give the size; empty: neither).
  std::function<double(int volume, double x, double y, double z)> field;

  // The TetGen helper process the volumes share (tet/tetgen_child.h; meshVolumes sets
  // it); null: one per tetrahedralisation.
  TetgenRunner* tetgen = nullptr;
};

// Meshes every volume of kernel k (one kernel, or the view over both:
// geometry/kernel_view.h) into `mesh`, whose points, curves and surfaces are
// meshed, read through geo::Kernel with the attributes `attrs` holds: a layered
// extrusion (Kernel::extrusion) by its layers, a transfinite volume by its grid, the
// others by Delaunay refinement; then the layered ones without Recombine subdivided into
// tetrahedra. Throws ScriptError for a volume it cannot mesh.
void meshVolumes(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                 const VolumeMeshSettings& settings, Log& log);

// Meshes one volume made by a layered extrusion of a meshed surface; returns the number
// of elements made. The node/element tag counters advance. `normals`: those of the
// boundary layers (boundary_layer_extrude.h), required for a boundary-layer volume.
class BoundaryLayerNormals;
size_t meshExtrudedVolume(const geo::Kernel& k, Mesh& mesh, int volume, Tag& nextNode,
                          Tag& nextElement, const BoundaryLayerNormals* normals = nullptr);

}  // namespace geovm::mesh
