// The model-to-mesh synchronisation (see model_sync.h): the mesh entities of each
// kernel with their topology, boxes, physical groups and names.
#include "mesh/model_sync.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace geovm::mesh {
namespace {

// Bounding box of a curve from samples of its shape (and its end points).
BBox curveBox(const geo::CurveShape& g) {
  BBox b;
  constexpr int kSamples = 20;
  const geo::ParamRange r = g.range();
  for (int i = 0; i <= kSamples; ++i) {
    geo::Vec3 p = g.point(r.min + (r.max - r.min) * i / kSamples);
    double x[3] = {p.x(), p.y(), p.z()};
    b.add(x);
  }
  return b;
}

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

}  // namespace

void syncEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh) {
  dropCadEntities(mesh);
  for (const geo::MeshPoint& p : k.meshPoints()) {
    MeshEntity& e = mesh.entity(0, p.tag);
    double x[3] = {p.x.x(), p.x.y(), p.x.z()};
    e.box.add(x);
  }
  for (int tag : k.entityTags(1)) {
    MeshEntity& e = mesh.entity(1, tag);
    const auto [b, en] = k.curveEndPoints(tag);
    e.boundary = {b, -en};
    e.box = curveBox(*k.curveShape(tag));
  }
  for (int d = 2; d <= 3; ++d)
    for (int tag : k.entityTags(d)) {
      MeshEntity& e = mesh.entity(d, tag);
      e.boundary = flatten(d == 2 ? k.surfaceWires(tag) : k.volumeShells(tag));
      for (int b : e.boundary)
        if (const MeshEntity* be = mesh.find(d - 1, std::abs(b))) e.box.add(be->box);
    }
  for (const auto& [key, g] : tables.physicals.all()) {
    // As Gmsh, a group ignores the tags of entities that do not exist.
    std::vector<int> ents;
    for (int t : g.entities)
      if (mesh.find(g.dim, std::abs(t))) ents.push_back(t);
    mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [key, name] : tables.physicals.entityNames())
    if (MeshEntity* e = mesh.find(key.first, key.second)) e->name = name;
}

void syncKernelEntities(const geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh) {
  std::set<std::pair<int, int>> added;
  auto addBox = [](MeshEntity& e, const geo::BoundingBox& b) {
    if (b.empty()) return;
    const double lo[3] = {b.min.x(), b.min.y(), b.min.z()};
    const double hi[3] = {b.max.x(), b.max.y(), b.max.z()};
    e.box.add(lo), e.box.add(hi);
  };
  for (int d = 0; d <= 3; ++d)
    for (int tag : k.entityTags(d)) {
      if (mesh.find(d, tag)) continue;  // the built-in kernel holds this tag
      MeshEntity& e = mesh.entity(d, tag);
      if (d == 0) {
        const geo::Vec3 p = k.pointPosition(tag);
        const double x[3] = {p.x(), p.y(), p.z()};
        e.box.add(x);
      } else if (d == 1) {
        const auto [b, l] = k.curveEndPoints(tag);
        if (b && l) e.boundary = {b, -l};
        addBox(e, k.entityBox(d, tag));
      } else {
        e.boundary = flatten(d == 2 ? k.surfaceWires(tag) : k.volumeShells(tag));
        addBox(e, k.entityBox(d, tag));
      }
      added.insert({d, tag});
    }
  // As Gmsh, a group ignores the tags of entities that do not exist.
  for (const auto& [key, g] : tables.physicals.all()) {
    std::vector<int> ents;
    for (int t : g.entities)
      if (added.count({g.dim, std::abs(t)})) ents.push_back(t);
    if (!ents.empty()) mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [dt, name] : k.entityNames())
    if (added.count({dt.dim, dt.tag})) mesh.find(dt.dim, dt.tag)->name = name;
  for (const auto& [key, name] : tables.physicals.entityNames())
    if (added.count(key)) mesh.find(key.first, key.second)->name = name;
}

}  // namespace geovm::mesh
