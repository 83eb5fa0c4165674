// The partition topology (Gmsh 4.8.4's createPartitionTopology, learnt from its
// meshPartition.cpp): the boundaries of the partitioned entities found from the element
// graph, then the boundaries between parts as new entities, dimension by dimension:
// faces shared by volume elements of two parts, edges shared by surface pieces of
// different partitions, nodes shared by curve pieces. The candidate sides are kept in
// hash maps with Gmsh's hash (FNV-1a on the sorted node tags) and visited in the map's
// order, so that the new entities and elements are numbered as gmsh numbers them.
#include <algorithm>
#include <climits>
#include <cstring>
#include <set>
#include <tuple>
#include <unordered_map>

#include "mesh/partition/builder.h"

namespace geovm::mesh::partition {

namespace {

using Local = std::vector<std::vector<int>>;

// First-order faces and edges of each family, in Gmsh's local numbering.
const Local& facesOf(Family f) {
  static const Local tri{{0, 1, 2}}, quad{{0, 1, 2, 3}},
      tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 1, 2}},
      hex{{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}},
      prism{{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}},
      pyramid{{0, 1, 4}, {3, 0, 4}, {1, 2, 4}, {2, 3, 4}, {0, 3, 2, 1}}, none{};
  switch (f) {
    case Family::Triangle: return tri;
    case Family::Quadrangle: return quad;
    case Family::Tetrahedron: return tet;
    case Family::Hexahedron: return hex;
    case Family::Prism: return prism;
    case Family::Pyramid: return pyramid;
    default: return none;
  }
}

const Local& edgesOf(Family f) {
  static const Local line{{0, 1}}, tri{{0, 1}, {1, 2}, {2, 0}},
      quad{{0, 1}, {1, 2}, {2, 3}, {3, 0}}, tet{{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}},
      hex{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 5}, {2, 3},
          {2, 6}, {3, 7}, {4, 5}, {4, 7}, {5, 6}, {6, 7}},
      prism{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}},
      pyramid{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}, none{};
  switch (f) {
    case Family::Line: return line;
    case Family::Triangle: return tri;
    case Family::Quadrangle: return quad;
    case Family::Tetrahedron: return tet;
    case Family::Hexahedron: return hex;
    case Family::Prism: return prism;
    case Family::Pyramid: return pyramid;
    default: return none;
  }
}

using FaceKey = std::array<size_t, 4>;
using EdgeKey = std::array<size_t, 2>;

// Gmsh's MFaceHash / MEdgeHash: FNV-1a over the bytes of the sorted node tags.
template <class K>
struct Fnv1a {
  size_t operator()(const K& k) const {
    unsigned char bytes[sizeof(K)];
    std::memcpy(bytes, k.data(), sizeof(K));
    size_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ size_t(c)) * 1099511628211ull;
    return h;
  }
};

FaceKey faceKey(const Tag* n, const std::vector<int>& local) {
  FaceKey k{0, 0, 0, 0};
  for (size_t i = 0; i < local.size(); i++) k[i] = n[local[i]];
  std::sort(k.begin(), k.begin() + long(local.size()));
  return k;
}

EdgeKey edgeKey(const Tag* n, const std::vector<int>& local) {
  Tag a = n[local[0]], b = n[local[1]];
  return {std::min(a, b), std::max(a, b)};
}

constexpr size_t kNone = size_t(-1);

// The element whose entity a boundary side belongs to (Gmsh's getReferenceElement): among
// the sides with the fewest partitions, the one with the smallest partitions; none when
// every side has the same partitions.
size_t reference(std::vector<Side> sides) {
  size_t least = SIZE_MAX;
  std::vector<Side> pick;
  for (const Side& s : sides) {
    if (s.second.size() < least) pick.clear(), least = s.second.size();
    if (s.second.size() == least) pick.push_back(s);
  }
  if (pick.size() == sides.size() && std::all_of(pick.begin(), pick.end(), [&](const Side& s) {
        return s.second == pick[0].second;
      }))
    return kNone;
  while (pick.size() > 1) {
    int low = INT_MAX;
    for (const Side& s : pick) {
      if (s.second.empty()) return pick[0].first;
      low = std::min(low, s.second[0]);
    }
    std::vector<Side> next;
    for (Side& s : pick)
      if (s.second[0] == low) {
        s.second.erase(s.second.begin());
        next.push_back(std::move(s));
      }
    pick = std::move(next);
  }
  return pick[0].first;
}

std::vector<int> unionOf(const std::vector<Side>& sides) {
  std::vector<int> parts;
  for (const Side& s : sides)
    for (int p : s.second)
      if (std::find(parts.begin(), parts.end(), p) == parts.end()) parts.push_back(p);
  std::sort(parts.begin(), parts.end());
  return parts;
}

}  // namespace

int Builder::orientation(size_t ref, size_t elem) const {
  const Tag* r = store_.nodesOf(ref);
  const Tag* e = store_.nodesOf(elem);
  const int d = store_.dim(elem);
  if (d == 0) return r[0] == e[0] ? 1 : (r[1] == e[0] ? -1 : 0);
  const Local& locals =
      d == 2 ? facesOf(store_.info(ref).family) : edgesOf(store_.info(ref).family);
  const std::vector<int> own =
      d == 2 ? facesOf(store_.info(elem).family)[0] : std::vector<int>{0, 1};
  if (d == 2) {
    FaceKey k = faceKey(e, own);
    for (const auto& f : locals) {
      if (f.size() != own.size() || faceKey(r, f) != k) continue;
      for (size_t i = 0; i < f.size(); i++)
        if (r[f[i]] != e[i]) return -1;
      return 1;
    }
    return 0;
  }
  EdgeKey k = edgeKey(e, own);
  for (const auto& f : locals)
    if (edgeKey(r, f) == k) return (r[f[0]] == e[0] && r[f[1]] == e[1]) ? 1 : -1;
  return 0;
}

std::vector<std::vector<size_t>> Builder::boundaryElements(const Graph& g,
                                                           const std::vector<int>& part,
                                                           size_t numParts, int dim) const {
  std::vector<std::vector<size_t>> out(numParts);
  for (size_t i = 0; i < g.size(); i++) {
    if (store_.dim(g.elems[i]) != dim) continue;
    for (int k = g.xadj[i]; k < g.xadj[i + 1]; k++)
      if (part[i] != part[size_t(g.adjncy[size_t(k)])]) {
        out[size_t(part[i])].push_back(g.elems[i]);
        break;
      }
  }
  for (auto& v : out)
    std::sort(v.begin(), v.end(),
              [&](size_t a, size_t b) { return store_.tag[a] < store_.tag[b]; });
  return out;
}

std::pair<int, bool> Builder::boundaryEntity(int dim, const std::vector<int>& parts, size_t ref,
                                             int& counter) {
  const int refEnt = elemEnt_[ref];
  auto& list = boundaryKeys_[dim][parts];
  for (auto [ent, r] : list)
    if (r == refEnt) return {ent, false};
  const PEnt& re = ents_[size_t(refEnt)];
  int ent = newEnt(dim, parts, re.parentDim, re.parentTag, ++counter);
  list.emplace_back(ent, refEnt);
  return {ent, true};
}

// A new boundary entity joins the boundaries of the entities on its sides (one element
// each, the first met), oriented against that element (Gmsh's assignBrep).
void Builder::attach(int ent, const std::vector<Side>& sides) {
  std::map<std::pair<int, int>, std::pair<int, size_t>> by;
  for (const Side& s : sides) {
    int g = elemEnt_[s.first];
    by.emplace(std::make_pair(ents_[size_t(g)].dim, ents_[size_t(g)].tag),
               std::make_pair(g, s.first));
  }
  for (auto& [key, v] : by) {
    auto [g, el] = v;
    int ori = orientation(el, ents_[size_t(ent)].elems[0]);
    PEnt& owner = ents_[size_t(g)];
    if (ents_[size_t(ent)].dim == 0) {
      if (ori > 0) owner.v0 = ent;
      if (ori < 0) owner.v1 = ent;
    } else {
      owner.bnd.emplace_back(ent, ori);
    }
    ents_[size_t(ent)].up.push_back(g);
  }
}

void Builder::topology() {
  // boundaries of the partitioned entities from the graph (Gmsh's assignNewEntityBRep):
  // per entity, its lower entities ordered by (orientation, dimension, tag)
  std::set<std::pair<int, int>> seen;
  std::map<int, std::set<std::tuple<int, int, int, int>>> brep;
  for (size_t i = 0; i < graph_.size(); i++)
    for (int k = graph_.xadj[i]; k < graph_.xadj[i + 1]; k++) {
      size_t a = graph_.elems[i], b = graph_.elems[size_t(graph_.adjncy[size_t(k)])];
      if (store_.dim(a) != store_.dim(b) + 1) continue;
      int g1 = elemEnt_[a], g2 = elemEnt_[b];
      if (!seen.insert({g1, g2}).second) continue;
      const PEnt& e2 = ents_[size_t(g2)];
      brep[g1].insert({orientation(a, b), e2.dim, e2.tag, g2});
    }
  for (auto& [g1, set] : brep)
    for (auto [ori, d, t, g2] : set) {
      PEnt& e1 = ents_[size_t(g1)];
      if (e1.dim == 1) {
        if (ori > 0) e1.v0 = g2;
        if (ori < 0) e1.v1 = g2;
      } else {
        e1.bnd.emplace_back(g2, ori);
      }
      ents_[size_t(g2)].up.push_back(g1);
    }
  if (meshDim_ >= 3) {
    log_.info(" - Creating partition surfaces");
    facesStep();
    divide(2);
  }
  if (meshDim_ >= 2) {
    log_.info(" - Creating partition curves");
    edgesStep();
    divide(1);
  }
  log_.info(" - Creating partition points");
  pointsStep();
  divide(0);
}

// One step of the topology (Gmsh's faces, edges and points steps): the sides of the
// boundary elements (keysOf: their keys) gathered in a hash map and visited in its order;
// a side between parts gets a new element (make: its type and nodes, from the reference
// element) in the boundary entity of its partitions.
template <class Key, class Hash, class KeysOf, class Make>
void Builder::boundaryStep(int dim, KeysOf keysOf, Make make) {
  std::unordered_map<Key, std::vector<Side>, Hash> sides;
  const Sources src = sources(dim + 1);
  for (size_t p = 0; p < src.elems.size(); p++)
    for (size_t el : src.elems[p])
      for (const Key& k : keysOf(el)) sides[k].push_back({el, src.parts[p]});
  int counter = maxTag(dim);
  for (auto& [key, list] : sides) {
    std::vector<int> parts = unionOf(list);
    if (parts.size() < 2) continue;
    size_t ref = reference(list);
    if (ref == kNone) continue;
    auto [ent, isNew] = boundaryEntity(dim, parts, ref, counter);
    auto [type, nodes] = make(ref, key);
    newElement(type, nodes, ent);
    if (isNew) attach(ent, list);
  }
}

void Builder::facesStep() {
  auto keys = [&](size_t el) {
    std::vector<FaceKey> out;
    for (const auto& f : facesOf(store_.info(el).family))
      out.push_back(faceKey(store_.nodesOf(el), f));
    return out;
  };
  auto make = [&](size_t ref, const FaceKey& key) {
    const Tag* r = store_.nodesOf(ref);
    std::vector<Tag> verts;
    for (const auto& f : facesOf(store_.info(ref).family))
      if (verts.empty() && faceKey(r, f) == key)
        for (int i : f) verts.push_back(r[i]);
    return std::make_pair(verts.size() == 3 ? 2 : 3, verts);
  };
  boundaryStep<FaceKey, Fnv1a<FaceKey>>(2, keys, make);
}

Builder::Sources Builder::sources(int dim) const {
  Sources src;
  if (meshDim_ == dim) {  // the parts of the mesh graph
    src.elems = boundaryElements(graph_, part_, size_t(s_.numPartitions), dim);
    for (int p = 1; p <= s_.numPartitions; p++) src.parts.push_back({p});
    return src;
  }
  Graph g;  // the partitioned entities of `dim` as the parts of their own graph
  std::vector<int> part;
  for (int ei : alive(dim)) {
    const PEnt& e = ents_[size_t(ei)];
    for (size_t el : ordered(e)) {
      g.elems.push_back(el);
      part.push_back(int(src.parts.size()));
    }
    src.parts.push_back(e.partitions);
  }
  buildDualGraph(store_, g, false);
  src.elems = boundaryElements(g, part, src.parts.size(), dim);
  return src;
}

void Builder::edgesStep() {
  auto keys = [&](size_t el) {
    std::vector<EdgeKey> out;
    for (const auto& e : edgesOf(store_.info(el).family))
      out.push_back(edgeKey(store_.nodesOf(el), e));
    return out;
  };
  auto make = [&](size_t ref, const EdgeKey& key) {
    const Tag* r = store_.nodesOf(ref);
    for (const auto& e : edgesOf(store_.info(ref).family))
      if (edgeKey(r, e) == key) return std::make_pair(1, std::vector<Tag>{r[e[0]], r[e[1]]});
    return std::make_pair(1, std::vector<Tag>{key[0], key[1]});
  };
  boundaryStep<EdgeKey, Fnv1a<EdgeKey>>(1, keys, make);
}

void Builder::pointsStep() {
  auto keys = [&](size_t el) {
    const Tag* n = store_.nodesOf(el);
    return std::vector<size_t>(n, n + store_.info(el).numCorners);
  };
  auto make = [](size_t, size_t node) { return std::make_pair(15, std::vector<Tag>{node}); };
  boundaryStep<size_t, std::hash<size_t>>(0, keys, make);
}

}  // namespace geovm::mesh::partition
