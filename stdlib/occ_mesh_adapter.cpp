// The OpenCASCADE kernel's entities join the mesh through geo::Kernel in the pipeline
// itself (mesh::syncEntities, then the common drivers of mesh/, over the view of
// both kernels, geometry/kernel_view.h), as the built-in model's do; only the bounding
// entity lists the mesh files carry ($Entities) are set here afterwards, in the order
// and with the signs of Gmsh's model (the kernel's boundary(), Gmsh's rules: a closed
// curve's loop is positive, signs from connectivity), which the wires' orientations
// that the meshers read do not give.
#include <fmt/format.h>

#include "stdlib/model_binding.h"

namespace geovm::stdlib {

void setOccBoundaryLists(Session& s) {
  if (s.occ.empty()) return;
  for (const geo::occ::OccEntity& e : s.occ.entities()) {
    if (e.dim == 0 || s.model.hasEntity(e.dim, e.tag)) continue;  // a built-in kernel tag
    mesh::MeshEntity* m = s.mesh.find(e.dim, e.tag);
    if (!m || m->discrete) continue;
    m->boundary = e.boundary;
    if (e.dim == 1 && m->boundary.size() == 2) m->boundary[1] = -m->boundary[1];  // begin, -end
  }
}

}  // namespace geovm::stdlib
