// Transfinite (structured) meshing of volumes: `Transfinite Volume {v} = {corners};` on
// volumes bounded by 6 (hexahedral block) or 5 (prismatic block) transfinite surfaces.
#pragma once
#include "geometry/model.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Meshes the transfinite volume v, whose bounding surfaces have their transfinite grids,
// and returns the number of elements made; the node/element tag counters advance.
// Throws ScriptError (naming the volume) when it cannot.
size_t meshTransfiniteVolume(const geo::Model& model, Mesh& mesh, const geo::Volume& v,
                             Tag& nextNode, Tag& nextElement);

}  // namespace geovm::mesh
