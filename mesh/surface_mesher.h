// 2D meshing of the model's plane surfaces: the 1D mesh of each surface's boundary
// loops is mapped into the plane's (u, v) frame, triangulated and refined there by the
// 2D kernel (mesh/delaunay2d.h) with Frontal-Delaunay or Delaunay, and the new nodes are
// mapped back; the boundary mesh is kept unchanged. Other surface kinds, transfinite,
// extruded (layered) and recombined surfaces are not meshed yet: meshing stops with a
// clear error naming the surface.
#pragma once
#include "common/log.h"
#include "geometry/model.h"
#include "mesh/mesh_data.h"
#include "mesh/model_sync.h"

namespace geovm::mesh {

struct SurfaceMeshSettings {
  int algorithm = 6;            // Mesh.Algorithm (5 Delaunay; 6 and the others Frontal)
  double sizeFactor = 1.0;      // Mesh.MeshSizeFactor
  double sizeMin = 0.0, sizeMax = 1e22;
  bool extendFromBoundary = true;  // Mesh.MeshSizeExtendFromBoundary
  int smoothing = 1;            // Mesh.Smoothing
};

// Meshes every surface of `model` into `mesh`, whose points and curves are meshed
// (meshCurves). Throws ScriptError for a surface it cannot mesh.
void meshSurfaces(const geo::Model& model, Mesh& mesh, const SurfaceMeshSettings& settings, Log& log);

}  // namespace geovm::mesh
