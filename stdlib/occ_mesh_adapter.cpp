// The one place where the OpenCASCADE kernel meets the mesh module: its entities
// (topology with orientation signs, boxes, names) and their physical groups join the
// session's mesh entities after the built-in kernel's, as Gmsh's model holds both
// kernels' entities. Their points and curves are meshed through geo::Kernel by the
// pipeline (mesh::meshKernelCurves); surfaces and volumes stop with a clear error.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "stdlib/model_binding.h"

namespace geovm::stdlib {

void syncOccEntities(Session& s) {
  if (s.occ.empty()) return;
  s.occ.synchronize();
  std::set<std::pair<int, int>> added;
  for (const geo::occ::OccEntity& e : s.occ.entities()) {
    if (s.mesh.find(e.dim, e.tag)) continue;  // the built-in kernel holds this tag
    mesh::MeshEntity& m = s.mesh.entity(e.dim, e.tag);
    m.boundary = e.boundary;
    if (e.dim == 1 && m.boundary.size() == 2) m.boundary[1] = -m.boundary[1];  // begin, -end
    if (e.dim == 0) {
      double x[3] = {e.x.x(), e.x.y(), e.x.z()};
      m.box.add(x);
    } else if (!e.box.empty()) {
      double lo[3] = {e.box.min.x(), e.box.min.y(), e.box.min.z()};
      double hi[3] = {e.box.max.x(), e.box.max.y(), e.box.max.z()};
      m.box.add(lo);
      m.box.add(hi);
    }
    added.insert({e.dim, e.tag});
  }
  // As Gmsh, a group ignores the tags of entities that do not exist.
  for (const auto& [key, g] : s.tables.physicals.all()) {
    std::vector<int> ents;
    for (int t : g.entities)
      if (added.count({g.dim, std::abs(t)})) ents.push_back(t);
    if (!ents.empty()) s.mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [dt, name] : s.occ.names())
    if (added.count({dt.dim, dt.tag})) s.mesh.find(dt.dim, dt.tag)->name = name;
  for (const auto& [key, name] : s.tables.physicals.entityNames())
    if (added.count(key)) s.mesh.find(key.first, key.second)->name = name;
}

void checkOccMeshable(const Session& s, int dim) {
  if (s.occ.empty()) return;
  (void)dim;
  if (!s.model.curves().empty() || !s.model.points().empty())
    throw ScriptError("meshing a model with entities of both kernels is not implemented yet");
}

}  // namespace geovm::stdlib
