// Transfinite (structured) meshing of volumes: `Transfinite Volume {v} = {corners};` on
// volumes bounded by 6 (hexahedral block) or 5 (prismatic block) transfinite surfaces.
#pragma once
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Meshes transfinite volume `volume` of kernel k (its shells' surfaces read through
// geo::Kernel, which have their transfinite grids; the corners in `attrs`) and returns
// the number of elements made; the node/element tag counters advance. Throws
// ScriptError (naming the volume) when it cannot.
size_t meshTransfiniteVolume(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                             int volume, Tag& nextNode, Tag& nextElement);

}  // namespace geovm::mesh
