// Gmsh's subdivision of the volumes extruded with Layers but without Recombine (see
// volume_extrude.h). Each prism (v0 v1 v2 below, v3 v4 v5 above) gets one diagonal on
// each of its three side faces: first by Gmsh's greedy rule (a face takes the diagonal
// its neighbour did not exclude), then diagonals are swapped until no prism has three
// diagonals turning the same way (which no split into 3 tetrahedra allows); when the
// swaps cycle, the rule becomes Gmsh's second one (diagonals from the lower node tag),
// and when that cycles too the subdivision fails as Gmsh's does. Each prism then gives
// the 3 tetrahedra its diagonals define (those that collapse on a rotation axis are
// dropped), and the lateral surfaces extruded from curves are re-triangulated with the
// same diagonals.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/source_loc.h"
#include "mesh/structured/volume_extrude.h"

namespace geovm::mesh {
namespace {

using Edge = std::pair<Tag, Tag>;

class EdgeSet {
 public:
  bool has(Tag a, Tag b) const { return s_.count(key(a, b)) > 0; }
  void add(Tag a, Tag b) { s_.insert(key(a, b)); }
  void remove(Tag a, Tag b) { s_.erase(key(a, b)); }
  void clear() { s_.clear(); }

 private:
  static Edge key(Tag a, Tag b) { return {std::min(a, b), std::max(a, b)}; }
  std::set<Edge> s_;
};

// One volume to subdivide: its source triangles and their layer columns.
struct Region {
  int volume = 0;
  const ElementBlock* triangles = nullptr;
  std::unique_ptr<LayerPlacement> placement;
  std::unique_ptr<LayerColumns> columns;

  // Calls f(v) with the 6 nodes of every prism, triangle by triangle, layer by layer.
  template <class F>
  void forEachPrism(F f) const {
    if (!triangles) return;
    for (size_t i = 0; i < triangles->size(); ++i) {
      const Tag* t = &triangles->nodes[3 * i];
      const std::vector<Tag>* c[3] = {&columns->column(t[0]), &columns->column(t[1]),
                                      &columns->column(t[2])};
      for (size_t l = 0; l + 1 < columns->layers(); ++l) {
        Tag v[6];
        for (int k = 0; k < 3; ++k) v[k] = (*c[k])[l], v[k + 3] = (*c[k])[l + 1];
        f(v);
      }
    }
  }
};

// The initial diagonals (Gmsh's phase 1).
void chooseDiagonals(const Region& r, EdgeSet& e, int attempt) {
  r.forEachPrism([&](const Tag* v) {
    if (attempt == 1) {
      if (!e.has(v[0], v[4])) e.add(v[1], v[3]);
      if (!e.has(v[4], v[2])) e.add(v[1], v[5]);
      if (!e.has(v[3], v[2])) e.add(v[0], v[5]);
    } else {
      v[1] < v[0] ? e.add(v[1], v[3]) : e.add(v[0], v[4]);
      v[1] < v[2] ? e.add(v[1], v[5]) : e.add(v[4], v[2]);
      v[0] < v[2] ? e.add(v[0], v[5]) : e.add(v[3], v[2]);
    }
  });
}

// Swaps one diagonal of each prism whose three diagonals turn the same way (phase 2);
// returns the number of such prisms.
int swapDiagonals(const Region& r, EdgeSet& e, EdgeSet& swapped) {
  int swaps = 0;
  // The three faces' diagonals (a-b turning one way, c-d the other way).
  auto fix = [&](const Tag* v, const int(*faces)[4]) {
    ++swaps;
    for (int f = 0; f < 3; ++f) {
      const int* p = faces[f];
      if (swapped.has(v[p[0]], v[p[1]])) continue;
      e.remove(v[p[0]], v[p[1]]);
      e.add(v[p[2]], v[p[3]]);
      swapped.add(v[p[0]], v[p[1]]);
      swapped.add(v[p[2]], v[p[3]]);
      return;
    }
  };
  static const int kOneWay[3][4] = {{3, 1, 0, 4}, {4, 2, 1, 5}, {0, 5, 3, 2}};
  static const int kOtherWay[3][4] = {{0, 4, 3, 1}, {1, 5, 4, 2}, {3, 2, 0, 5}};
  r.forEachPrism([&](const Tag* v) {
    if (e.has(v[3], v[1]) && e.has(v[4], v[2]) && e.has(v[0], v[5]))
      fix(v, kOneWay);
    else if (e.has(v[0], v[4]) && e.has(v[1], v[5]) && e.has(v[3], v[2]))
      fix(v, kOtherWay);
  });
  return swaps;
}

// The tetrahedra of each prism (phase 3), degenerate ones dropped.
void makeTetrahedra(const Region& r, const EdgeSet& e, MeshEntity& out, Tag& nextElement) {
  ElementBlock& b = out.block(kTetrahedron);
  auto tet = [&](Tag a, Tag c, Tag d, Tag f) {
    if (a == c || a == d || a == f || c == d || c == f || d == f) return;
    b.tags.push_back(nextElement++);
    b.nodes.insert(b.nodes.end(), {a, c, d, f});
  };
  r.forEachPrism([&](const Tag* v) {
    if (e.has(v[3], v[1]) && e.has(v[4], v[2]) && e.has(v[3], v[2])) {
      tet(v[0], v[1], v[2], v[3]), tet(v[3], v[4], v[5], v[2]), tet(v[1], v[3], v[4], v[2]);
    } else if (e.has(v[3], v[1]) && e.has(v[1], v[5]) && e.has(v[3], v[2])) {
      tet(v[0], v[1], v[2], v[3]), tet(v[3], v[4], v[5], v[1]), tet(v[3], v[1], v[5], v[2]);
    } else if (e.has(v[3], v[1]) && e.has(v[1], v[5]) && e.has(v[5], v[0])) {
      tet(v[0], v[1], v[2], v[5]), tet(v[3], v[4], v[5], v[1]), tet(v[1], v[3], v[5], v[0]);
    } else if (e.has(v[4], v[0]) && e.has(v[4], v[2]) && e.has(v[3], v[2])) {
      tet(v[0], v[1], v[2], v[4]), tet(v[3], v[4], v[5], v[2]), tet(v[0], v[3], v[4], v[2]);
    } else if (e.has(v[4], v[0]) && e.has(v[4], v[2]) && e.has(v[5], v[0])) {
      tet(v[0], v[1], v[2], v[4]), tet(v[3], v[4], v[5], v[0]), tet(v[0], v[2], v[4], v[5]);
    } else if (e.has(v[4], v[0]) && e.has(v[1], v[5]) && e.has(v[5], v[0])) {
      tet(v[0], v[1], v[2], v[5]), tet(v[3], v[4], v[5], v[0]), tet(v[0], v[1], v[4], v[5]);
    }
  });
}

// An entity of a layered extrusion without Recombine: its prisms are subdivided.
bool subdividedExtrusion(const geo::ExtrusionInfo* x) {
  return x && x->layers.enabled && x->mode == geo::ExtrusionInfo::Extruded && !x->layers.recombine;
}

// Re-triangulates lateral surface s (extruded from a curve) along the chosen diagonals,
// keeping its triangles' tags: Gmsh's constrained split of each layer cell.
void retriangulate(Mesh& mesh, int surface, const geo::ExtrusionInfo& x, const PointLocator& pos,
                   const NodeIndex& nodes, const EdgeSet& e, const BoundaryLayerNormals* normals,
                   Tag& nextElement) {
  const MeshEntity* from = mesh.find(1, std::abs(x.source));
  MeshEntity* out = mesh.find(2, surface);
  if (!from || !out) return;
  const LayerPlacement at(x, normals, "surface", surface);
  LayerColumns columns(pos, nodes, at, mesh.maxNodeTag(), surface);
  std::vector<Tag> tags, tris, before;
  for (ElementBlock& b : out->blocks)
    if (b.type == kTriangle) tags.swap(b.tags), before.swap(b.nodes);
  auto tri = [&](Tag a, Tag b, Tag c) { tris.insert(tris.end(), {a, b, c}); };
  for (const ElementBlock& b : from->blocks) {
    if (b.type != 1) continue;
    for (size_t i = 0; i < b.size(); ++i) {
      const std::vector<Tag>&ca = columns.column(b.nodes[2 * i]),
            &cb = columns.column(b.nodes[2 * i + 1]);
      for (size_t l = 0; l + 1 < columns.layers(); ++l) {
        const Tag v[4] = {ca[l], cb[l], ca[l + 1], cb[l + 1]};
        if (v[0] == v[1] || v[1] == v[3])
          tri(v[0], v[3], v[2]);
        else if (v[0] == v[2] || v[2] == v[3])
          tri(v[0], v[1], v[3]);
        else if (e.has(v[1], v[2]))
          tri(v[2], v[1], v[0]), tri(v[2], v[3], v[1]);
        else
          tri(v[2], v[3], v[0]), tri(v[0], v[3], v[1]);
      }
    }
  }
  // The new triangles keep the orientation the surface's mesh had (the first cell's
  // triangles before and after lie in the same cell).
  auto normal = [&](const Tag* v) {
    auto at = [&](Tag t) { return geo::Vec3(nodes.xyz(t)[0], nodes.xyz(t)[1], nodes.xyz(t)[2]); };
    return geo::Vec3((at(v[1]) - at(v[0])).cross(at(v[2]) - at(v[0])));
  };
  if (!before.empty() && !tris.empty() && normal(before.data()).dot(normal(tris.data())) < 0)
    for (size_t k = 0; k + 2 < tris.size(); k += 3) std::swap(tris[k + 1], tris[k + 2]);
  ElementBlock& b = out->block(kTriangle);
  b.nodes = std::move(tris);
  while (tags.size() < b.nodes.size() / 3) tags.push_back(nextElement++);
  tags.resize(b.nodes.size() / 3);
  b.tags = std::move(tags);
}

}  // namespace

size_t subdivideExtrudedVolumes(const geo::Kernel& k, Mesh& mesh,
                                const BoundaryLayerNormals* normals, Tag& nextElement, Log& log) {
  std::vector<int> volumes;
  for (int tag : k.entityTags(3))
    if (subdividedExtrusion(k.extrusion(3, tag))) volumes.push_back(tag);
  if (volumes.empty()) return 0;
  log.info("Subdividing extruded mesh");
  PointLocator pos(nodeTolerance(k));
  for (int v : volumes) {
    insertVolumeBoundary(k, mesh, v, pos);
    pos.insertEntity(*mesh.find(3, v));
  }
  const NodeIndex nodes(mesh);
  std::vector<Region> regions;
  for (int v : volumes) {
    const geo::ExtrusionInfo& x = *k.extrusion(3, v);
    Region r;
    r.volume = v;
    const MeshEntity* from = mesh.find(2, std::abs(x.source));
    for (const ElementBlock& b : from->blocks)
      if (b.type == kTriangle) r.triangles = &b;
    r.placement = std::make_unique<LayerPlacement>(x, normals, "volume", v);
    r.columns = std::make_unique<LayerColumns>(pos, nodes, *r.placement, mesh.maxNodeTag(), v);
    regions.push_back(std::move(r));
  }
  EdgeSet edges;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    for (const Region& r : regions) chooseDiagonals(r, edges, attempt);
    EdgeSet swapped;
    int last = 0, swaps = 0;
    do {
      swaps = 0;
      for (const Region& r : regions) swaps += swapDiagonals(r, edges, swapped);
      log.infof("Swapping {}", swaps);
      if (last && last == swaps) {
        if (attempt == 2)
          throw ScriptError(
              "Unable to subdivide extruded mesh: change surface mesh or recombine extrusion "
              "instead");
        log.info("Subdivision failed, trying alternative split");
        edges.clear();
        break;
      }
      last = swaps;
    } while (swaps);
    if (!swaps) break;
  }
  size_t made = 0;
  for (const Region& r : regions) {
    MeshEntity& e = *mesh.find(3, r.volume);
    e.blocks.clear();
    makeTetrahedra(r, edges, e, nextElement);
    orientVolumeElements(e, nodes);
    made += e.numElements();
  }
  std::set<int> lateral;
  for (int v : volumes)
    for (const std::vector<int>& shell : k.volumeShells(v))
      for (int s : shell)
        if (subdividedExtrusion(k.extrusion(2, std::abs(s)))) lateral.insert(std::abs(s));
  for (int s : lateral)
    retriangulate(mesh, s, *k.extrusion(2, s), pos, nodes, edges, normals, nextElement);
  return made;
}

}  // namespace geovm::mesh
