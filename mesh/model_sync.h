// From the geometry model to the mesh: fills the mesh's entities (topology with
// orientation signs, physical groups, names, bounding boxes) from the built-in CAD
// model, as Gmsh synchronises its GEO kernel into its model. The meshers then fill the
// entities (curve_mesher.h, surface_mesher.h, volume_mesher.h).
#pragma once
#include <map>

#include "geometry/model.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Replaces the entities of `mesh` (and their mesh) by those of `model`.
void syncEntities(const geo::Model& model, Mesh& mesh);

// Adds the entities of another kernel k (the OpenCASCADE one) after the built-in
// model's, as Gmsh's model holds both kernels' entities: topology read through
// geo::Kernel (a curve's begin and -end point, a surface's wires' curves, a volume's
// shells' surfaces), boxes, the kernel's names, and the physical groups and entity
// names of `tables` on them. A tag the built-in model holds already is skipped.
void syncKernelEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh);

// The points of Gmsh's model by tag: the kernel's and those only Gmsh's model still
// holds (Model::stalePoints).
std::map<int, const geo::Point*> modelPoints(const geo::Model& model);

}  // namespace geovm::mesh
