// The 3D meshing driver (see volume_mesher.h): volumes in tag order, as Gmsh meshes its
// extruded regions first, each by the mesher of its kind.
#include "mesh/volume_mesher.h"

#include <fmt/format.h>

#include "common/source_loc.h"
#include "mesh/boundary_layer_extrude.h"
#include "mesh/volume_extrude.h"

namespace geovm::mesh {

void meshVolumes(const geo::Model& model, Mesh& mesh, Log& log) {
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const auto normals = boundaryLayerNormalsIfAny(model, mesh);
  for (const auto& [tag, v] : model.volumes()) {
    if (!v.extrude || !v.extrude->layers.enabled || v.extrude->mode != geo::ExtrusionInfo::Extruded)
      throw ScriptError(fmt::format(
          "3D meshing of volume {} is not implemented yet (only volumes extruded with Layers are meshed)", tag));
    const size_t n = meshExtrudedVolume(model, mesh, v, nextNode, nextElement, normals.get());
    log.infof("Meshing volume {} (extruded): {} elements", tag, n);
  }
  if (size_t n = subdivideExtrudedVolumes(model, mesh, normals.get(), nextElement, log))
    log.infof("Subdivided extruded volumes: {} tetrahedra", n);
}

}  // namespace geovm::mesh
