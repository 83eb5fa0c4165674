// Mesh partitioning (see partition.h and builder.h): the graph of the mesh, METIS, the
// partitioned entities per part and their split into connected pieces, physicals, ghost
// cells, and the result written back into the mesh; UnpartitionMesh. The partition
// topology (boundaries between parts) is in topology.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

#include "common/source_loc.h"
#include "common/stopwatch.h"
#include "mesh/partition/builder.h"

namespace geovm::mesh::partition {

namespace {

// The rank of a family in Gmsh's per-entity element vectors (points; lines; triangles,
// quadrangles; tetrahedra, hexahedra, prisms, pyramids).
int familyRank(Family f) {
  for (int i = 0; i < 8; i++)
    if (kGmshFamilyOrder[i] == f) return i;
  return 8;
}

// Gmsh's parent type numbers (TYPE_PNT = 1 ... TYPE_HEX = 8) and plural names, for the
// "Repartition of" lines.
int gmshParentType(Family f) {
  switch (f) {
    case Family::Point: return 1;
    case Family::Line: return 2;
    case Family::Triangle: return 3;
    case Family::Quadrangle: return 4;
    case Family::Tetrahedron: return 5;
    case Family::Pyramid: return 6;
    case Family::Prism: return 7;
    case Family::Hexahedron: return 8;
  }
  return 0;
}
const char* parentTypeName(int t, bool plural) {
  static const char* one[] = {"",         "point",      "line",
                              "triangle", "quadrangle", "tetrahedron",
                              "pyramid",  "prism",      "hexahedron"};
  static const char* many[] = {"",           "points",   "lines",  "triangles", "quadrangles",
                               "tetrahedra", "pyramids", "prisms", "hexahedra"};
  return plural ? many[t] : one[t];
}

}  // namespace

Builder::Builder(Mesh& mesh, const Settings& s, Log& log) : mesh_(mesh), s_(s), log_(log) {}

int Builder::newEnt(int dim, const std::vector<int>& parts, int parentDim, int parentTag, int tag) {
  PEnt e;
  e.dim = dim;
  e.tag = tag;
  e.partitions = parts;
  e.parentDim = parentDim;
  e.parentTag = parentTag;
  ents_.push_back(std::move(e));
  byDim_[dim].push_back(int(ents_.size() - 1));
  return int(ents_.size() - 1);
}

std::vector<int> Builder::alive(int dim) const {
  std::vector<int> out;
  for (int i : byDim_[dim])
    if (ents_[size_t(i)].alive) out.push_back(i);
  return out;
}

std::vector<size_t> Builder::ordered(const PEnt& e) const {
  std::vector<size_t> out = e.elems;
  std::stable_sort(out.begin(), out.end(), [&](size_t a, size_t b) {
    return familyRank(store_.info(a).family) < familyRank(store_.info(b).family);
  });
  return out;
}

int Builder::maxTag(int dim) const {
  int m = 0;
  for (const MeshEntity& e : mesh_.entities())
    if (e.dim == dim) m = std::max(m, e.tag);
  for (int i : byDim_[dim])
    if (ents_[size_t(i)].alive) m = std::max(m, ents_[size_t(i)].tag);
  return m;
}

size_t Builder::newElement(int type, const std::vector<Tag>& nodes, int ent) {
  size_t i = store_.add(type, ++elementCounter_, nodes.data(), nodes.size());
  elemEnt_.push_back(ent);
  ents_[size_t(ent)].elems.push_back(i);
  return i;
}

// The mesh's elements in Gmsh's graph order: volumes, surfaces, curves, points; in each
// entity by type (Gmsh's element vectors), each in its order. Checks the request.
void Builder::collect() {
  meshDim_ = mesh_.meshDim();
  if (meshDim_ < 0) throw ScriptError("cannot partition the mesh: it has no elements");
  if (meshDim_ == 0) throw ScriptError("cannot partition the mesh: it has only points");
  const auto& ents = mesh_.entities();
  size_t top = 0;
  for (int d = 3; d >= 0; d--)
    for (size_t i = 0; i < ents.size(); i++) {
      if (ents[i].dim != d) continue;
      for (Family fam : kGmshFamilyOrder)
        for (const ElementBlock& b : ents[i].blocks) {
          const ElementType& t = elementType(b.type);
          if (t.family != fam) continue;
          if (s_.createTopology && t.order > 1)
            throw ScriptError(
                fmt::format("the partition topology of {} elements is not implemented yet "
                            "(Mesh.PartitionCreateTopology = 0 partitions them without it)",
                            t.name));
          const size_t n = size_t(t.numNodes);
          for (size_t k = 0; k < b.size(); k++) {
            graph_.elems.push_back(store_.add(b.type, b.tags[k], &b.nodes[k * n], n));
            origEnt_.push_back(int(i));
          }
          if (d == meshDim_) top += b.size();
        }
    }
  if (s_.numPartitions < 1)
    throw ScriptError(fmt::format("cannot partition the mesh into {} parts", s_.numPartitions));
  if (size_t(s_.numPartitions) > top && !givenParts_)
    throw ScriptError(
        fmt::format("cannot partition the mesh into {} parts: it has {} elements of dimension {}",
                    s_.numPartitions, top, meshDim_));
  elementCounter_ = mesh_.maxElementTag();
  elemEnt_.assign(store_.size(), -1);
}

// One partitioned entity per part of each entity (Gmsh's createNewEntities), numbered
// after the largest tag of its dimension, in the order the parts are met.
void Builder::createEntities() {
  const auto& ents = mesh_.entities();
  for (int d = 0; d < 4; d++) {
    int counter = maxTag(d);
    for (size_t i = 0; i < ents.size(); i++) {
      if (ents[i].dim != d) continue;
      std::vector<int> created(size_t(s_.numPartitions), -1);
      for (size_t v = 0; v < graph_.size(); v++) {
        if (origEnt_[v] != int(i)) continue;
        const size_t p = size_t(givenPart_.empty() ? part_[v] : givenPart_[v]);
        if (created[p] < 0) created[p] = newEnt(d, {int(p) + 1}, d, ents[i].tag, ++counter);
        ents_[size_t(created[p])].elems.push_back(graph_.elems[v]);
        elemEnt_[graph_.elems[v]] = created[p];
      }
    }
  }
}

// Splits the partitioned entities of `dim` that are not connected into one entity per
// piece (Gmsh's divideNonConnectedEntities), moving them into the boundaries they were in.
void Builder::divide(int dim) {
  int counter = maxTag(dim);
  for (int ei : alive(dim)) {
    std::vector<std::vector<size_t>> pieces;
    if (dim == 0) {
      if (ents_[size_t(ei)].elems.size() <= 1) continue;
      for (size_t el : ents_[size_t(ei)].elems) pieces.push_back({el});
    } else {
      Graph g;
      g.elems = ordered(ents_[size_t(ei)]);
      buildDualGraph(store_, g, false);
      const size_t n = g.size(), edges = size_t(g.xadj[n]) / 2;
      if (((n - 1) * (n - 2)) / 2 < edges) continue;  // Gmsh's "surely connected" test
      for (auto& c : components(g)) {
        std::vector<size_t> els;
        for (size_t v : c) els.push_back(g.elems[v]);
        std::sort(els.begin(), els.end(),
                  [&](size_t a, size_t b) { return store_.tag[a] < store_.tag[b]; });
        pieces.push_back(std::move(els));
      }
      if (pieces.size() <= 1) continue;
    }
    const PEnt old = ents_[size_t(ei)];
    ents_[size_t(ei)].alive = false;
    // where the old entity was a boundary: removed, with its orientation kept for the pieces
    std::vector<int> oldOri;
    for (int u : old.up) {
      auto& b = ents_[size_t(u)].bnd;
      auto it = std::find_if(b.begin(), b.end(), [&](auto& x) { return x.first == ei; });
      oldOri.push_back(it == b.end() ? 0 : it->second);
      if (it != b.end()) b.erase(it);
    }
    bool firstPiece = true;
    for (auto& els : pieces) {
      int ne = newEnt(dim, old.partitions, old.parentDim, old.parentTag, ++counter);
      ents_[size_t(ne)].elems = els;
      for (size_t el : els) elemEnt_[el] = ne;
      for (size_t k = 0; k < old.up.size(); k++) {
        PEnt& u = ents_[size_t(old.up[k])];
        if (dim == 0) {  // Gmsh moves a split point's curve ends to its first piece only
          if (!firstPiece) continue;
          if (u.v0 == ei) u.v0 = ne, ents_[size_t(ne)].up.push_back(old.up[k]);
          if (u.v1 == ei) u.v1 = ne, ents_[size_t(ne)].up.push_back(old.up[k]);
          continue;
        }
        if (dim == 3) continue;
        u.bnd.emplace_back(ne, oldOri[k]);
        ents_[size_t(ne)].up.push_back(old.up[k]);
      }
      firstPiece = false;
    }
  }
}

// The partitioned entities' physical groups (Gmsh's assignPhysicals): the parent's, or
// (Mesh.PartitionCreatePhysicals without Mesh.PartitionOldStyleMsh2) new groups named
// "_part{p,...}_physical{g}_dim{d}" numbered after the largest physical tag.
void Builder::physicals() {
  std::map<std::string, int> numbers;
  int counter = 0;
  for (const MeshEntity& e : mesh_.entities())
    for (int p : e.physicals) counter = std::max(counter, std::abs(p));
  for (const auto& [key, name] : mesh_.physicalNames()) counter = std::max(counter, key.second);
  for (int d = 3; d >= 0; d--)
    for (int ei : alive(d)) {
      PEnt& e = ents_[size_t(ei)];
      const MeshEntity* parent = mesh_.find(e.parentDim, e.parentTag);
      if (!parent) continue;
      std::vector<int>& out = physicalsOf_[size_t(ei)];
      if (!s_.createPhysicals || s_.oldStyleMsh2) {
        out = parent->physicals;
        continue;
      }
      std::string parts;
      for (size_t i = 0; i < e.partitions.size(); i++)
        parts += (i ? "," : "") + std::to_string(e.partitions[i]);
      std::vector<int> groups = parent->physicals;
      if (groups.empty()) groups.push_back(0);
      for (int g : groups) {
        std::string name = fmt::format("_part{{{}}}_physical{{{}}}_dim{{{}}}", parts, g, e.dim);
        auto it = numbers.find(name);
        int number = it == numbers.end() ? ++counter : it->second;
        if (it == numbers.end()) {
          numbers.emplace(name, number);
          mesh_.physicalNames()[{e.dim, number}] = name;
        }
        out.push_back(number);
      }
    }
}

// Ghost cells (Mesh.PartitionCreateGhostCells): one ghost entity per part, holding the
// elements of other parts that share a node with it (Gmsh's assignGhostCells).
void Builder::ghostCells() {
  Graph g;
  g.elems = graph_.elems;
  buildDualGraph(store_, g, ghostAnyNode_);
  std::vector<int> ghost;
  int counter = maxTag(meshDim_);
  for (int p = 1; p <= s_.numPartitions; p++) {
    int gi = newEnt(meshDim_, {}, -1, 0, ++counter);
    ents_[size_t(gi)].ghostOf = p;
    ghost.push_back(gi);
  }
  std::vector<int> seen;
  for (size_t i = 0; i < g.size(); i++) {
    if (store_.dim(g.elems[i]) != meshDim_) continue;
    seen.clear();
    for (int k = g.xadj[i]; k < g.xadj[i + 1]; k++) {
      int q = part_[size_t(g.adjncy[size_t(k)])];
      if (q == part_[i] || std::find(seen.begin(), seen.end(), q) != seen.end()) continue;
      ents_[size_t(ghost[size_t(q)])].ghost.emplace_back(store_.tag[g.elems[i]], part_[i] + 1);
      seen.push_back(q);
    }
  }
}

// The result into the mesh: the model entities lose their mesh, the partitioned entities
// are added with their elements, and every node goes to the first entity (points, curves,
// surfaces, volumes, by tag) whose elements use it (Gmsh's assignMeshVertices).
void Builder::writeBack() {
  std::vector<const double*> where(mesh_.maxNodeTag() + 1, nullptr);
  for (const MeshEntity& e : mesh_.entities())
    for (size_t k = 0; k < e.numNodes(); k++) where[e.nodeTags[k]] = &e.xyz[3 * k];
  std::vector<double> xyz(3 * where.size(), 0.0);
  for (size_t t = 0; t < where.size(); t++)
    if (where[t]) std::copy(where[t], where[t] + 3, &xyz[3 * t]);
  for (MeshEntity& e : mesh_.entities()) {
    e.clearMesh();
    if (e.discrete && e.dim > 0) e.box = BBox{};
  }
  std::vector<char> assigned(where.size(), 0);
  for (int d = 0; d < 4; d++)
    for (int ei : alive(d)) {
      const PEnt& p = ents_[size_t(ei)];
      MeshEntity& m = mesh_.entity(d, p.tag);
      m.discrete = true;
      m.partitions = p.partitions;
      m.parentDim = p.parentDim;
      m.parentTag = p.parentTag;
      m.ghostPartition = p.ghostOf;
      m.ghostCells = p.ghost;
      m.physicals = physicalsOf_[size_t(ei)];
      if (d == 1) {
        if (p.v0 >= 0) m.boundary.push_back(ents_[size_t(p.v0)].tag);
        if (p.v1 >= 0) m.boundary.push_back(-ents_[size_t(p.v1)].tag);
      } else {
        for (auto [b, ori] : p.bnd)
          m.boundary.push_back(ori > 0 ? ents_[size_t(b)].tag : -ents_[size_t(b)].tag);
      }
      for (size_t el : ordered(p)) {
        ElementBlock& blk = m.block(store_.type[el]);
        blk.tags.push_back(store_.tag[el]);
        const Tag* n = store_.nodesOf(el);
        for (size_t k = 0; k < store_.numNodes(el); k++) {
          blk.nodes.push_back(n[k]);
          m.box.add(&xyz[3 * n[k]]);
          if (assigned[n[k]]) continue;
          assigned[n[k]] = 1;
          m.addNode(n[k], xyz[3 * n[k]], xyz[3 * n[k] + 1], xyz[3 * n[k] + 2]);
        }
      }
    }
  mesh_.setNumPartitions(s_.numPartitions);
}

void Builder::run() {
  Stopwatch clock;
  log_.info("Partitioning mesh...");
  collect();
  buildDualGraph(store_, graph_, false);
  std::string how;
  long long cut = 0;
  part_ = runMetis(store_, graph_, meshDim_, s_, how, cut);
  log_.infof("Running METIS with {}", how);
  log_.infof("{} partitions, {} total edge-cuts", s_.numPartitions, cut);
  finish(clock, true);
}

void Builder::runWithParts(const std::vector<std::pair<Tag, int>>& parts) {
  Stopwatch clock;
  collect();
  buildDualGraph(store_, graph_, false);
  std::unordered_map<Tag, int> byTag(parts.begin(), parts.end());
  part_.assign(graph_.size(), 0);
  for (size_t v = 0; v < graph_.size(); v++) {
    auto it = byTag.find(store_.tag[graph_.elems[v]]);
    if (it == byTag.end() && givenParts_) throw ScriptError("All elements are not partitioned");
    part_[v] = it == byTag.end() ? 0 : it->second - 1;
  }
  givenPart_ = part_;
  correctParts(store_, graph_, meshDim_, part_);
  finish(clock, false);
}

// What follows the parts (Gmsh's PartitionMesh after METIS, or its conversion of MSH2
// partition tags, which logs less): the partitioned entities, their split into pieces,
// the topology, physicals, ghost cells, the mesh.
void Builder::finish(Stopwatch& clock, bool metis) {
  std::map<int, std::vector<size_t>> count;  // Gmsh type -> elements per part
  for (size_t v = 0; v < graph_.size(); v++) {
    auto& c = count[gmshParentType(store_.info(graph_.elems[v]).family)];
    c.resize(size_t(s_.numPartitions), 0);
    c[size_t(part_[v])]++;
  }
  createEntities();
  if (s_.createTopology)
    for (int d = 0; d < 4; d++) divide(d);
  if (metis) log_.infof("Done partitioning mesh ({})", clock.note());
  for (auto& [type, c] : count) {
    if (!metis) break;
    size_t total = 0, lo = std::numeric_limits<size_t>::max(), hi = 0;
    for (size_t n : c) total += n, lo = std::min(lo, n), hi = std::max(hi, n);
    log_.infof(" - Repartition of {} {}: {}(min) {}(max) {:g}(avg)", total,
               parentTypeName(type, total > 1), lo, hi, double(total) / s_.numPartitions);
  }
  if (s_.createTopology) {
    Stopwatch t;
    log_.info("Creating partition topology...");
    topology();
    if (metis)
      log_.infof("Done creating partition topology ({})", t.note());
    else
      log_.info("Done creating partition topology");
  }
  physicalsOf_.assign(ents_.size(), {});
  physicals();
  if (s_.createGhostCells) {
    Stopwatch t;
    log_.info("Creating ghost cells...");
    ghostCells();
    physicalsOf_.resize(ents_.size());
    log_.infof("Done creating ghost cells ({})", t.note());
  }
  writeBack();
}

void partitionMesh(Mesh& mesh, const Settings& settings, Log& log) {
  unpartitionMesh(mesh);
  Mesh work = mesh;  // the mesh is left as it was when partitioning fails
  Builder(work, settings, log).run();
  mesh = std::move(work);
}

void partitionFromTags(Mesh& mesh, const Settings& settings, Log& log) {
  if (mesh.partitionTags().empty()) return;
  std::vector<std::pair<Tag, int>> parts = std::move(mesh.partitionTags());
  mesh.partitionTags().clear();
  Settings s = settings;
  s.numPartitions = 1;
  for (auto& [tag, p] : parts) s.numPartitions = std::max(s.numPartitions, p);
  log.info("Converting old partitioning...");
  Mesh work = mesh;
  Builder b(work, s, log);
  b.ghostAnyNode_ = false;  // Gmsh's conversion finds ghost cells across faces only
  b.runWithParts(parts);
  mesh = std::move(work);
}

void partitionWithParts(Mesh& mesh, const Settings& settings,
                        const std::vector<std::pair<Tag, int>>& parts, Log& log) {
  unpartitionMesh(mesh);
  Mesh work = mesh;
  Builder b(work, settings, log);
  b.givenParts_ = true;
  b.ghostAnyNode_ = false;  // PartitionUsingThisSplit's ghost cells: across faces only
  b.runWithParts(parts);
  mesh = std::move(work);
}

void unpartitionMesh(Mesh& mesh) {
  if (mesh.numPartitions() == 0) return;
  // elements back to their parents (boundaries between parts are dropped, as Gmsh)
  std::vector<MeshEntity> parts;
  for (const MeshEntity& e : mesh.entities())
    if (e.isPartitioned() || e.isGhost()) parts.push_back(e);
  std::erase_if(mesh.entities(),
                [](const MeshEntity& e) { return e.isPartitioned() || e.isGhost(); });
  Tag maxNode = 0;
  for (const MeshEntity& e : parts)
    for (Tag t : e.nodeTags) maxNode = std::max(maxNode, t);
  std::vector<double> xyz(3 * (maxNode + 1), 0.0);
  for (const MeshEntity& e : parts)
    for (size_t k = 0; k < e.numNodes(); k++)
      std::copy(&e.xyz[3 * k], &e.xyz[3 * k] + 3, &xyz[3 * e.nodeTags[k]]);
  for (const MeshEntity& p : parts) {
    if (p.isGhost() || p.parentDim != p.dim) continue;
    MeshEntity& parent = mesh.entity(p.parentDim, p.parentTag);
    for (const ElementBlock& b : p.blocks) {
      ElementBlock& to = parent.block(b.type);
      to.tags.insert(to.tags.end(), b.tags.begin(), b.tags.end());
      to.nodes.insert(to.nodes.end(), b.nodes.begin(), b.nodes.end());
    }
  }
  std::vector<char> assigned(maxNode + 1, 0);
  for (MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks)
      for (Tag t : b.nodes) {
        if (t > maxNode || assigned[t]) continue;
        assigned[t] = 1;
        e.addNode(t, xyz[3 * t], xyz[3 * t + 1], xyz[3 * t + 2]);
      }
  mesh.setNumPartitions(0);
  mesh.updateBoundingBoxes();
}

}  // namespace geovm::mesh::partition
