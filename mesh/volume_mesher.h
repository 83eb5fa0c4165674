// 3D meshing of the model's volumes. Today only volumes made by a layered extrusion
// (`Extrude … { Surface{…}; Layers{…}; Recombine; }`) are meshed (volume_extrude.cpp):
// every other volume stops with a clear "not implemented yet" error naming it.
#pragma once
#include "common/log.h"
#include "geometry/model.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Meshes every volume of `model` into `mesh`, whose points, curves and surfaces are
// meshed. Throws ScriptError for a volume it cannot mesh.
void meshVolumes(const geo::Model& model, Mesh& mesh, Log& log);

// Meshes one volume made by a layered extrusion of a meshed surface; returns the number
// of elements made. The node/element tag counters advance. `normals`: those of the
// boundary layers (boundary_layer_extrude.h), required for a boundary-layer volume.
class BoundaryLayerNormals;
size_t meshExtrudedVolume(const geo::Model& model, Mesh& mesh, const geo::Volume& v, Tag& nextNode,
                          Tag& nextElement, const BoundaryLayerNormals* normals = nullptr);

}  // namespace geovm::mesh
