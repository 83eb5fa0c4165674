// Mesh operations on the data model (see mesh_ops.h).
#include "mesh/mesh_ops.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/numerics/point_grid.h"
#include "common/source_loc.h"
#include "mesh/element_types.h"

namespace geovm::mesh {
namespace {

bool selected(const MeshEntity& e, const DimTags& ents) {
  if (ents.empty()) return true;
  return std::find(ents.begin(), ents.end(), std::make_pair(e.dim, e.tag)) != ents.end();
}

void checkEntities(const Mesh& mesh, const DimTags& ents, const char* what) {
  for (auto [d, t] : ents)
    if (!mesh.find(d, t)) throw ScriptError(fmt::format("{}: unknown entity ({}, {})", what, d, t));
}

// Rewrites every node reference through map (map[t] = new tag, 0 = unchanged).
void remapNodes(Mesh& mesh, const std::vector<Tag>& map) {
  auto m = [&](Tag t) { return (t < map.size() && map[t]) ? map[t] : t; };
  for (MeshEntity& e : mesh.entities())
    for (ElementBlock& b : e.blocks)
      for (Tag& t : b.nodes) t = m(t);
  for (PeriodicLink& p : mesh.periodic())
    for (auto& [a, b] : p.nodes) a = m(a), b = m(b);
}

}  // namespace

void deleteMesh(Mesh& mesh) { mesh.clearMesh(); }

std::vector<size_t> mergeClosePoints(const std::vector<double>& xyz, double tol) {
  const size_t n = xyz.size() / 3;
  std::vector<size_t> rep(n);
  // Cells of twice the tolerance: a match lies in the cells next to the point's.
  const double h = tol > 0 ? 2 * tol : 1.0;
  numerics::PointGrid grid(h);
  grid.reserve(n);
  for (size_t i = 0; i < n; i++) {
    const double* p = &xyz[3 * i];
    rep[i] = grid.first(p, h, i, [&](std::uint64_t, const double* q) {
      return std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol &&
             std::abs(p[2] - q[2]) <= tol;
    });
    if (rep[i] == i) grid.insert(i, p);
  }
  return rep;
}

size_t coherenceMesh(Mesh& mesh, double tol) {
  std::vector<double> xyz;
  std::vector<Tag> tags;
  for (const MeshEntity& e : mesh.entities()) {
    xyz.insert(xyz.end(), e.xyz.begin(), e.xyz.end());
    tags.insert(tags.end(), e.nodeTags.begin(), e.nodeTags.end());
  }
  std::vector<size_t> rep = mergeClosePoints(xyz, tol);
  std::vector<Tag> map(mesh.maxNodeTag() + 1, 0);
  size_t removed = 0;
  for (size_t i = 0; i < rep.size(); i++)
    if (rep[i] != i) map[tags[i]] = tags[rep[i]], removed++;
  if (!removed) return 0;
  remapNodes(mesh, map);
  for (MeshEntity& e : mesh.entities()) {
    size_t w = 0;
    const int pd = e.hasParams ? e.dim : 0;
    for (size_t k = 0; k < e.numNodes(); k++) {
      if (map[e.nodeTags[k]]) continue;
      e.nodeTags[w] = e.nodeTags[k];
      std::copy_n(&e.xyz[3 * k], 3, &e.xyz[3 * w]);
      if (pd) std::copy_n(&e.params[size_t(pd) * k], pd, &e.params[size_t(pd) * w]);
      w++;
    }
    e.nodeTags.resize(w);
    e.xyz.resize(3 * w);
    if (pd) e.params.resize(size_t(pd) * w);
  }
  return removed;
}

double defaultCoherenceTolerance(const Mesh& mesh, double relTol) {
  BBox b;
  for (const MeshEntity& e : mesh.entities())
    for (size_t k = 0; k < e.numNodes(); k++) b.add(&e.xyz[3 * k]);
  if (b.empty) return relTol;
  double d = 0;
  for (int c = 0; c < 3; c++) d += (b.max[c] - b.min[c]) * (b.max[c] - b.min[c]);
  return relTol * (d > 0 ? std::sqrt(d) : 1.0);
}

namespace {

// Renumbers the nodes in entity order, those with `first[tag]` set before the others.
void renumberNodesFirst(Mesh& mesh, const std::vector<char>& firstOnes, Tag start) {
  std::vector<Tag> map(mesh.maxNodeTag() + 1, 0);
  Tag next = start;
  for (int pass = 0; pass < 2; pass++)
    for (MeshEntity& e : mesh.entities())
      for (Tag t : e.nodeTags)
        if ((firstOnes.empty() || firstOnes[t]) == (pass == 0)) map[t] = next++;
  for (MeshEntity& e : mesh.entities())
    for (Tag& t : e.nodeTags) t = map[t];
  remapNodes(mesh, map);
}

// Renumbers the elements in entity order (in an entity, by family in Gmsh's order, as
// the writers write them), those of entities with `firstOnes` set first.
void renumberElementsFirst(Mesh& mesh, const std::vector<char>& firstOnes, Tag start) {
  Tag next = start;
  auto& ents = mesh.entities();
  std::unordered_map<Tag, Tag> moved;  // for the ghost cells of a partitioned mesh
  const bool ghosts = std::any_of(ents.begin(), ents.end(), [](auto& e) { return e.isGhost(); });
  for (int pass = 0; pass < 2; pass++)
    for (size_t i = 0; i < ents.size(); i++)
      if ((firstOnes.empty() || firstOnes[i]) == (pass == 0))
        for (Family fam : kGmshFamilyOrder)
          for (ElementBlock& b : ents[i].blocks)
            if (elementType(b.type).family == fam)
              for (Tag& t : b.tags) {
                if (ghosts) moved[t] = next;
                t = next++;
              }
  for (MeshEntity& e : ents)
    for (auto& cell : e.ghostCells)
      if (auto it = moved.find(cell.first); it != moved.end()) cell.first = it->second;
}

}  // namespace

void renumberNodes(Mesh& mesh, Tag first) { renumberNodesFirst(mesh, {}, first); }

void renumberElements(Mesh& mesh, Tag first) { renumberElementsFirst(mesh, {}, first); }

void renumberMeshNodes(Mesh& mesh, bool saveAll, Tag first) {
  if (saveAll || !mesh.hasPhysicals()) return renumberNodes(mesh, first);
  std::vector<char> savedNode(mesh.maxNodeTag() + 1, 0);
  for (const MeshEntity& e : mesh.entities())
    if (!e.physicals.empty())
      for (const ElementBlock& b : e.blocks)
        for (Tag t : b.nodes)
          if (t < savedNode.size()) savedNode[t] = 1;
  renumberNodesFirst(mesh, savedNode, first);
}

void renumberMeshElements(Mesh& mesh, bool saveAll, Tag first) {
  if (saveAll || !mesh.hasPhysicals()) return renumberElements(mesh, first);
  std::vector<char> savedEntity;
  for (const MeshEntity& e : mesh.entities()) savedEntity.push_back(!e.physicals.empty());
  renumberElementsFirst(mesh, savedEntity, first);
}

void renumberMesh(Mesh& mesh, bool saveAll, Tag firstNode, Tag firstElement) {
  renumberMeshNodes(mesh, saveAll, firstNode);
  renumberMeshElements(mesh, saveAll, firstElement);
}

void transformMesh(Mesh& mesh, const std::array<double, 16>& m, const DimTags& ents) {
  checkEntities(mesh, ents, "TransformMesh");
  std::vector<char> move(mesh.maxNodeTag() + 1, 0);
  for (const MeshEntity& e : mesh.entities()) {
    if (!selected(e, ents)) continue;
    for (Tag t : e.nodeTags) move[t] = 1;
    for (const ElementBlock& b : e.blocks)
      for (Tag t : b.nodes)
        if (t < move.size()) move[t] = 1;
  }
  for (MeshEntity& e : mesh.entities())
    for (size_t k = 0; k < e.numNodes(); k++) {
      if (!move[e.nodeTags[k]]) continue;
      double* p = &e.xyz[3 * k];
      double q[3];
      for (int r = 0; r < 3; r++)
        q[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
      std::copy_n(q, 3, p);
    }
  mesh.updateBoundingBoxes();
}

void reverseMesh(Mesh& mesh, const DimTags& ents) {
  checkEntities(mesh, ents, "ReverseMesh");
  std::vector<Tag> tmp;
  for (MeshEntity& e : mesh.entities()) {
    if (!selected(e, ents)) continue;
    for (ElementBlock& b : e.blocks) {
      std::span<const int> perm = reversePermutation(b.type);
      if (perm.empty())
        throw ScriptError(
            fmt::format("ReverseMesh: reversing elements of type {} ({}) is not implemented",
                        b.type, elementType(b.type).name));
      const size_t n = perm.size();
      tmp.resize(n);
      for (size_t k = 0; k < b.size(); k++) {
        Tag* v = &b.nodes[k * n];
        for (size_t i = 0; i < n; i++) tmp[i] = v[perm[i]];
        std::copy(tmp.begin(), tmp.end(), v);
      }
    }
  }
}

}  // namespace geovm::mesh
