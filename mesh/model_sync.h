// From the geometry model to the mesh: fills the mesh's entities (topology with
// orientation signs, physical groups, names, bounding boxes) from the kernels read
// through geo::Kernel, as Gmsh synchronises its GEO and OCC kernels into its model. The meshers
// then fill the entities (curve_mesher.h, surface_mesher.h, volume_mesher.h).
#pragma once
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Replaces the entities of `mesh` (and their mesh) by those of kernel k (the built-in
// one), read through geo::Kernel: its points (Kernel::meshPoints), a curve's begin and
// -end point with the box of 21 samples of its shape, a surface's wires' curves and a
// volume's shells' surfaces with the union of their boundary's boxes; then every
// physical group and entity name of `tables` (a group keeps the entities that exist).
void syncEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh);

// Adds the entities of another kernel k (the OpenCASCADE one) after the built-in
// model's, as Gmsh's model holds both kernels' entities: topology read through
// geo::Kernel (a curve's begin and -end point, a surface's wires' curves, a volume's
// shells' surfaces), boxes, the kernel's names, and the physical groups and entity
// names of `tables` on them. A tag the built-in model holds already is skipped.
void syncKernelEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh);

}  // namespace geovm::mesh
