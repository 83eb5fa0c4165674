// From the geometry model to the mesh: fills the mesh's entities (topology with
// orientation signs, physical groups, names, bounding boxes) from the kernels read
// through geo::Kernel, as Gmsh synchronises its GEO and OCC kernels into its model. The meshers
// then fill the entities (curve_mesher.h, surface_mesher.h, volume_mesher.h).
#pragma once
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Replaces the entities of `mesh` (and their mesh; the discrete ones read from mesh
// files stay) by those of kernel k (the built-in one, or the view over both kernels,
// geometry/kernel_view.h), read through geo::Kernel: its points (Kernel::meshPoints), a
// curve's begin and -end point, a surface's wires' curves and a volume's shells'
// surfaces, each with the kernel's box (Kernel::entityBox, Gmsh's GEntity::bounds); then
// every physical group (keeping the entities that exist) and the entity names, the
// kernel's own and then those of `tables`.
void syncEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh);

}  // namespace geovm::mesh
