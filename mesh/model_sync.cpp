// The model-to-mesh synchronisation (see model_sync.h): the mesh entities of each
// kernel with their topology, boxes, physical groups and names.
#include "mesh/model_sync.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace geovm::mesh {
namespace {

// The wires' (shells') entities of a surface (volume), in order, as one list.
std::vector<int> flatten(const std::vector<std::vector<int>>& lists) {
  std::vector<int> out;
  for (const std::vector<int>& l : lists) out.insert(out.end(), l.begin(), l.end());
  return out;
}

// Removes the entities that come from the CAD model (with their mesh), keeping the
// discrete ones read from mesh files. The physical names stay: Gmsh's model keeps the
// name of every group once named, also after `Delete Physicals` (and writes them all).
void dropCadEntities(Mesh& mesh) {
  auto& ents = mesh.entities();
  ents.erase(
      std::remove_if(ents.begin(), ents.end(), [](const MeshEntity& e) { return !e.discrete; }),
      ents.end());
}

void addBox(MeshEntity& e, const geo::BoundingBox& b) {
  if (b.empty()) return;
  const double lo[3] = {b.min.x(), b.min.y(), b.min.z()};
  const double hi[3] = {b.max.x(), b.max.y(), b.max.z()};
  e.box.add(lo), e.box.add(hi);
}

}  // namespace

void syncEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh) {
  dropCadEntities(mesh);
  for (const geo::MeshPoint& p : k.meshPoints()) {
    MeshEntity& e = mesh.entity(0, p.tag);
    double x[3] = {p.x.x(), p.x.y(), p.x.z()};
    e.box.add(x);
  }
  for (int d = 1; d <= 3; ++d)
    for (int tag : k.entityTags(d)) {
      MeshEntity& e = mesh.entity(d, tag);
      if (d == 1) {
        const auto [b, en] = k.curveEndPoints(tag);
        if (b || en) e.boundary = {b, -en};
      } else {
        e.boundary = flatten(d == 2 ? k.surfaceWires(tag) : k.volumeShells(tag));
        for (int b : e.boundary)  // discrete boundary entities, which no kernel holds
          if (const MeshEntity* be = mesh.find(d - 1, std::abs(b)); be && be->discrete)
            e.box.add(be->box);
      }
      addBox(e, k.entityBox(d, tag));  // the kernel's box, as Gmsh's GEntity::bounds
    }
  for (const auto& [key, g] : tables.physicals.all()) {
    // As Gmsh, a group ignores the tags of entities that do not exist.
    std::vector<int> ents;
    for (int t : g.entities)
      if (mesh.find(g.dim, std::abs(t))) ents.push_back(t);
    mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [dt, name] : k.entityNames())  // the kernel's own (STEP labels)
    if (MeshEntity* e = mesh.find(dt.dim, dt.tag)) e->name = name;
  for (const auto& [key, name] : tables.physicals.entityNames())
    if (MeshEntity* e = mesh.find(key.first, key.second)) e->name = name;
}

}  // namespace geovm::mesh
