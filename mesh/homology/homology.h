// Homology and cohomology computations requested by `Homology`, `Cohomology` and `Betti`
// (Gmsh's GModel::computeHomology): run after meshing, one cell complex per distinct
// (domain, subdomain) pair, their bases logged and stored in the mesh as physical
// groups, one new discrete entity per chain, named and numbered as Gmsh does.
#pragma once
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh::homology {

// Runs every request on `mesh` (nothing when there is none). Errors Gmsh logs without
// stopping (an empty domain or cell complex) are logged the same way.
void computeHomology(Mesh& mesh, const std::vector<geo::HomologyRequest>& requests, Log& log);

}  // namespace geovm::mesh::homology
