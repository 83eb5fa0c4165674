// The model-to-mesh synchronisation (see model_sync.h): the mesh entities of the
// built-in CAD model with their topology, boxes, physical groups and names.
#include "mesh/model_sync.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace geovm::mesh {
namespace {

// Bounding box of a curve from samples of its evaluator (and its end points).
BBox curveBox(const geo::CurveGeom& g) {
  BBox b;
  constexpr int kSamples = 20;
  for (int i = 0; i <= kSamples; ++i) {
    geo::Vec3 p = g.point(g.umin() + (g.umax() - g.umin()) * i / kSamples);
    double x[3] = {p.x(), p.y(), p.z()};
    b.add(x);
  }
  return b;
}

// Signed boundary of a volume from its surfaces and their orientations.
std::vector<int> volumeBoundary(const geo::Volume& v) {
  std::vector<int> out;
  for (size_t i = 0; i < v.surfaces.size(); ++i)
    out.push_back(i < v.orientations.size() && v.orientations[i] < 0 ? -v.surfaces[i]
                                                                     : v.surfaces[i]);
  return out;
}

// Removes the entities that come from the CAD model (with their mesh), keeping the
// discrete ones read from mesh files, and the names of the physical groups they use.
void dropCadEntities(Mesh& mesh) {
  auto& ents = mesh.entities();
  ents.erase(
      std::remove_if(ents.begin(), ents.end(), [](const MeshEntity& e) { return !e.discrete; }),
      ents.end());
  std::set<std::pair<int, int>> used;
  for (const MeshEntity& e : ents)
    for (int p : e.physicals) used.insert({e.dim, std::abs(p)});
  auto& names = mesh.physicalNames();
  for (auto it = names.begin(); it != names.end();)
    it = used.count(it->first) ? std::next(it) : names.erase(it);
}

}  // namespace

// The points of Gmsh's model: the kernel's and those only Gmsh's model still holds
// (Model::stalePoints), by tag.
std::map<int, const geo::Point*> modelPoints(const geo::Model& model) {
  std::map<int, const geo::Point*> all;
  for (const auto& [tag, p] : model.points()) all[tag] = &p;
  for (const auto& [tag, p] : model.stalePoints()) all.emplace(tag, &p);
  return all;
}

void syncEntities(const geo::Model& model, Mesh& mesh) {
  dropCadEntities(mesh);
  for (const auto& [tag, p] : modelPoints(model)) {
    MeshEntity& e = mesh.entity(0, tag);
    double x[3] = {p->x.x(), p->x.y(), p->x.z()};
    e.box.add(x);
  }
  for (const auto& [tag, c] : model.curves()) {
    MeshEntity& e = mesh.entity(1, tag);
    e.boundary = {c.beg, -c.end};
    e.box = curveBox(model.curveGeom(tag));
  }
  for (const auto& [tag, s] : model.surfaces()) {
    MeshEntity& e = mesh.entity(2, tag);
    e.boundary = s.curves;
    for (int c : s.curves)
      if (const MeshEntity* ce = mesh.find(1, std::abs(c))) e.box.add(ce->box);
  }
  for (const auto& [tag, v] : model.volumes()) {
    MeshEntity& e = mesh.entity(3, tag);
    e.boundary = volumeBoundary(v);
    for (int s : v.surfaces)
      if (const MeshEntity* se = mesh.find(2, std::abs(s))) e.box.add(se->box);
  }
  for (const auto& [key, g] : model.tables().physicals.all()) {
    // As Gmsh, a group ignores the tags of entities that do not exist.
    std::vector<int> ents;
    for (int t : g.entities)
      if (mesh.find(g.dim, std::abs(t))) ents.push_back(t);
    mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [key, name] : model.tables().physicals.entityNames())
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
        for (const std::vector<int>& w : d == 2 ? k.surfaceWires(tag) : k.volumeShells(tag))
          e.boundary.insert(e.boundary.end(), w.begin(), w.end());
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
