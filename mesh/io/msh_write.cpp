// The MSH writers: format 4.1 (and 4.0, 3, 1) (entities with bounding boxes, physical tags and
// bounding entities, nodes in entity blocks with optional parametric coordinates,
// elements in entity/type blocks, periodic links) and the legacy format 2.2, both in
// ASCII and binary, following Gmsh's layout and physical-group saving rules.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/element_types.h"
#include "mesh/io/io_common.h"

namespace geovm::mesh {
namespace {

using io::Out;
using io::SaveSet;

void formatHeader(Out& o, const char* version, bool binary) {
  o.put("$MeshFormat\n");
  o.put(version);
  o.put(binary ? " 1 8\n" : " 0 8\n");
  if (binary) {
    o.bin<int>(1);
    o.put('\n');
  }
  o.put("$EndMeshFormat\n");
}

void physicalNames(Out& o, const Mesh& mesh) {
  if (mesh.physicalNames().empty()) return;
  o.put("$PhysicalNames\n");
  o.num(mesh.physicalNames().size());
  o.put('\n');
  for (const auto& [key, name] : mesh.physicalNames()) {
    o.num(key.first);
    o.put(' ');
    o.num(key.second);
    o.put(" \"");
    o.put(name);
    o.put("\"\n");
  }
  o.put("$EndPhysicalNames\n");
}

// A list of ints: binary (size_t count, int values) or ASCII ("n v1 v2 ... " each
// followed by a space).
void intList(Out& o, const std::vector<int>& v, bool binary) {
  if (binary) {
    o.bin<size_t>(v.size());
    if (!v.empty()) o.raw(v.data(), v.size() * sizeof(int));
    return;
  }
  o.num(v.size());
  o.put(' ');
  for (int x : v) {
    o.num(x);
    o.put(' ');
  }
}

// MSH 4.0 (Mesh.MshFileVersion 4): 4.1's sections with points' full bounding boxes, no
// tag ranges in the section headers, (tag, dim) block headers, each node's tag on its
// coordinates' line and 2.2's periodic layout. ASCII only, as in Gmsh.
bool msh40(const WriteSettings& s) { return s.mshVersion < 4.1; }

// MSH 1 (Mesh.MshFileVersion 1, ASCII; binary files are 2.2, as Gmsh writes them): 2.2's
// sections without the header and the names, $NOD and $ELM, each element with its node
// count after its physical and elementary tags.
bool msh1(const WriteSettings& s) { return s.mshVersion < 2 && !s.binary; }

// Whether an entity is listed in $Entities (the model's) or in $PartitionedEntities.
bool inSection(const MeshEntity& e, bool partitioned) {
  return partitioned ? e.isPartitioned() : !e.isPartitioned() && !e.isGhost();
}

// The $Entities section or (partitioned) the $PartitionedEntities one: the number of
// partitions and the ghost entities first, then each entity with its parent and
// partitions before the box.
void entities4(Out& o, const Mesh& mesh, const WriteSettings& s, bool partitioned = false) {
  if (mesh.entities().empty()) return;
  const bool bin = s.binary;
  const double f = s.scalingFactor;
  o.put(partitioned ? "$PartitionedEntities\n" : "$Entities\n");
  if (partitioned) {
    std::vector<int> ghosts;
    for (const MeshEntity& e : mesh.entities())
      if (e.isGhost()) ghosts.insert(ghosts.end(), {e.tag, e.ghostPartition});
    if (bin) {
      o.bin<size_t>(size_t(mesh.numPartitions()));
      o.bin<size_t>(ghosts.size() / 2);
      o.raw(ghosts.data(), ghosts.size() * sizeof(int));
    } else {
      o.put(fmt::format("{}\n{}\n", mesh.numPartitions(), ghosts.size() / 2));
      for (size_t i = 0; i < ghosts.size(); i += 2)
        o.put(fmt::format("{} {}\n", ghosts[i], ghosts[i + 1]));
    }
  }
  for (int d = 0; d < 4; d++) {
    size_t n = 0;
    for (const MeshEntity& e : mesh.entities()) n += e.dim == d && inSection(e, partitioned);
    if (bin)
      o.bin<size_t>(n);
    else {
      o.num(n);
      o.put(d < 3 ? ' ' : '\n');
    }
  }
  for (const MeshEntity& e : mesh.entities()) {
    if (!inSection(e, partitioned)) continue;
    if (partitioned) {
      int parent[2] = {e.parentDim < 0 ? 0 : e.parentDim, e.parentDim < 0 ? 0 : e.parentTag};
      if (bin) {
        o.bin<int>(e.tag);
        o.raw(parent, sizeof parent);
        o.bin<size_t>(e.partitions.size());
        o.raw(e.partitions.data(), e.partitions.size() * sizeof(int));
      } else {
        o.put(fmt::format("{} {} {} {} ", e.tag, parent[0], parent[1], e.partitions.size()));
        for (int p : e.partitions) o.put(fmt::format("{} ", p));
      }
    } else if (bin)
      o.bin<int>(e.tag);
    else {
      o.num(e.tag);
      o.put(' ');
    }
    int nb = e.dim == 0 && !msh40(s) ? 3 : 6;
    for (int i = 0; i < nb; i++) {
      double v = (i < 3 ? e.box.min[i] : e.box.max[i - 3]) * f;
      if (partitioned) {  // Gmsh scales a partitioned entity's box about its centre
        const double c = (e.box.min[i % 3] + e.box.max[i % 3]) * 0.5;
        v = ((i < 3 ? e.box.min[i] : e.box.max[i - 3]) - c) * f + c;
      }
      if (bin)
        o.bin<double>(v);
      else {
        o.real(v);
        o.put(' ');
      }
    }
    intList(o, e.physicals, bin);
    if (e.dim > 0) intList(o, e.boundary, bin);
    if (!bin) o.put('\n');
    o.check();
  }
  if (bin) o.put('\n');
  o.put(partitioned ? "$EndPartitionedEntities\n" : "$EndEntities\n");
}

// What a partitioned mesh saves (Gmsh's rules for partitioned files): every node, in
// the partitioned entities; the elements of the partitioned entities in physical groups
// (all of them when there are no groups or with saveAll). `allNodes`: MSH 4.1 writes
// every node of those entities, MSH2 only the nodes of the saved elements.
SaveSet partitionedSaveSet(const Mesh& mesh, bool saveAll, bool allNodes) {
  SaveSet s;
  const auto& ents = mesh.entities();
  const bool filter = !saveAll && mesh.hasPhysicals();
  s.filter = true;
  s.elems.assign(ents.size(), 0);
  s.nodes.assign(ents.size(), 0);
  Tag maxTag = mesh.maxNodeTag();
  s.dense.assign(maxTag + 1, 0);
  std::vector<char> used(maxTag + 1, allNodes ? 1 : 0);
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    // a ghost entity holds elements only in the files of Mesh.PartitionSplitMeshFiles
    const bool ghostMesh = e.isGhost() && !e.blocks.empty();
    s.elems[i] = ghostMesh || (e.isPartitioned() && (!filter || !e.physicals.empty()));
    if (!s.elems[i]) continue;
    for (const ElementBlock& b : e.blocks) {
      s.numElements += b.size();
      for (Tag t : b.nodes)
        if (t <= maxTag) used[t] = 1;
    }
  }
  for (size_t i = 0; i < ents.size(); i++) {
    if (!ents[i].isPartitioned() && !(ents[i].isGhost() && !ents[i].blocks.empty())) continue;
    s.nodes[i] = 1;
    for (Tag t : ents[i].nodeTags)
      if (used[t]) s.dense[t] = ++s.numNodes;
  }
  return s;
}

// $GhostElements: each ghost cell with its owner partition and the partitions that see it.
void ghostElements(Out& o, const Mesh& mesh, bool bin) {
  std::map<Tag, std::vector<int>> cells;
  for (const MeshEntity& e : mesh.entities())
    for (auto [tag, owner] : e.ghostCells) {
      auto& v = cells[tag];
      if (v.empty()) v.push_back(owner);
      v.push_back(e.ghostPartition);
    }
  if (cells.empty()) return;
  o.put("$GhostElements\n");
  if (bin)
    o.bin<size_t>(cells.size());
  else
    o.put(fmt::format("{}\n", cells.size()));
  for (auto& [tag, v] : cells) {
    if (bin) {
      o.bin<size_t>(tag);
      o.bin<int>(v[0]);
      o.bin<size_t>(v.size() - 1);
      o.raw(v.data() + 1, (v.size() - 1) * sizeof(int));
      continue;
    }
    o.put(fmt::format("{} {} {}", tag, v[0], v.size() - 1));
    for (size_t i = 1; i < v.size(); i++) o.put(fmt::format(" {}", v[i]));
    o.put('\n');
    o.check();
  }
  if (bin) o.put('\n');
  o.put("$EndGhostElements\n");
}

int paramDim(const MeshEntity& e, const WriteSettings& s) {
  return (s.saveParametric && e.hasParams && (e.dim == 1 || e.dim == 2)) ? e.dim : 0;
}

// One entity's block of the ASCII $Nodes section: its saved nodes' tags, then their
// coordinates (scaled) and `pd` parametric coordinates.
void nodeBlock4(Out& o, const MeshEntity& e, const WriteSettings& s, const SaveSet& set, int pd) {
  const double f = s.scalingFactor;
  size_t count = 0;
  for (Tag t : e.nodeTags) count += set.saved(t);
  const bool v40 = msh40(s);
  o.num(v40 ? e.tag : e.dim);
  o.put(' ');
  o.num(v40 ? e.dim : e.tag);
  o.put(pd ? " 1 " : " 0 ");
  o.num(count);
  o.put('\n');
  for (Tag t : e.nodeTags) {
    if (!set.saved(t) || v40) continue;
    o.num(t);
    o.put('\n');
  }
  o.check();
  for (size_t k = 0; k < e.numNodes(); k++) {
    if (!set.saved(e.nodeTags[k])) continue;
    if (v40) o.num(e.nodeTags[k]), o.put(' ');
    for (int c = 0; c < 3; c++) {
      if (c) o.put(' ');
      o.real(e.xyz[3 * k + c] * f);
    }
    for (int c = 0; c < pd; c++) {
      o.put(' ');
      o.real(e.params[size_t(e.dim) * k + c]);
    }
    o.put('\n');
    o.check();
  }
}

void nodes4(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set) {
  const auto& ents = mesh.entities();
  size_t blocks = 0;
  Tag minTag = 0, maxTag = 0;
  bool first = true;
  for (size_t i = 0; i < ents.size(); i++) {
    if (!set.nodes[i] && set.filter) continue;
    blocks++;
    for (Tag t : ents[i].nodeTags) {
      if (!set.saved(t)) continue;
      Tag w = t;
      if (first || w < minTag) minTag = w;
      if (first || w > maxTag) maxTag = w;
      first = false;
    }
  }
  const bool bin = s.binary;
  const double f = s.scalingFactor;
  o.put("$Nodes\n");
  size_t head[4] = {blocks, set.numNodes, minTag, maxTag};
  if (bin)
    o.raw(head, sizeof head);
  else if (msh40(s))
    o.put(fmt::format("{} {}\n", head[0], head[1]));
  else
    o.put(fmt::format("{} {} {} {}\n", head[0], head[1], head[2], head[3]));
  std::vector<Tag> tags;
  std::vector<double> coords;
  for (size_t i = 0; i < ents.size(); i++) {
    if (!set.nodes[i] && set.filter) continue;
    const MeshEntity& e = ents[i];
    int pd = paramDim(e, s);
    if (bin && !pd && f == 1.0 && (!set.filter || set.numNodes == mesh.numNodes())) {
      int h[3] = {e.dim, e.tag, 0};  // every node saved as it is: write the arrays directly
      o.raw(h, sizeof h);
      o.bin<size_t>(e.numNodes());
      o.raw(e.nodeTags.data(), e.nodeTags.size() * sizeof(Tag));
      o.raw(e.xyz.data(), e.xyz.size() * sizeof(double));
      continue;
    }
    if (!bin) {  // ASCII: straight from the entity's arrays
      nodeBlock4(o, e, s, set, pd);
      continue;
    }
    tags.clear();
    coords.clear();
    for (size_t k = 0; k < e.numNodes(); k++) {
      Tag t = e.nodeTags[k];
      if (!set.saved(t)) continue;
      tags.push_back(t);
      for (int c = 0; c < 3; c++) coords.push_back(e.xyz[3 * k + c] * f);
      for (int c = 0; c < pd; c++) coords.push_back(e.params[size_t(e.dim) * k + c]);
    }
    int h[3] = {e.dim, e.tag, pd ? 1 : 0};
    o.raw(h, sizeof h);
    o.bin<size_t>(tags.size());
    o.raw(tags.data(), tags.size() * sizeof(Tag));
    o.raw(coords.data(), coords.size() * sizeof(double));
  }
  if (bin) o.put('\n');
  o.put("$EndNodes\n");
}

void elements4(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set) {
  const auto& ents = mesh.entities();
  size_t blocks = 0;
  Tag minTag = 0, maxTag = 0;
  bool first = true;
  for (size_t i = 0; i < ents.size(); i++) {
    if (!set.elems[i]) continue;
    for (const ElementBlock& b : ents[i].blocks) {
      if (!b.size()) continue;
      blocks++;
      for (Tag t : b.tags) {
        if (first || t < minTag) minTag = t;
        if (first || t > maxTag) maxTag = t;
        first = false;
      }
    }
  }
  const bool bin = s.binary;
  o.put("$Elements\n");
  size_t head[4] = {blocks, set.numElements, minTag, maxTag};
  const bool v40 = msh40(s);
  if (bin)
    o.raw(head, sizeof head);
  else if (v40)
    o.put(fmt::format("{} {}\n", head[0], head[1]));
  else
    o.put(fmt::format("{} {} {} {}\n", head[0], head[1], head[2], head[3]));
  std::vector<size_t> chunk;
  for (size_t i = 0; i < ents.size(); i++) {
    if (!set.elems[i]) continue;
    const MeshEntity& e = ents[i];
    for (Family fam : kGmshFamilyOrder)  // the blocks of an entity in Gmsh's order
      for (const ElementBlock& b : e.blocks) {
        if (!b.size() || elementType(b.type).family != fam) continue;
        const size_t n = size_t(b.nodesPerElement());
        if (bin) {
          int h[3] = {e.dim, e.tag, b.type};
          o.raw(h, sizeof h);
          o.bin<size_t>(b.size());
        } else {
          o.put(fmt::format("{} {} {} {}\n", v40 ? e.tag : e.dim, v40 ? e.dim : e.tag, b.type,
                            b.size()));
        }
        for (size_t k = 0; k < b.size(); k++) {
          Tag tag = b.tags[k];
          const Tag* nodes = &b.nodes[k * n];
          if (bin) {
            chunk.push_back(tag);
            chunk.insert(chunk.end(), nodes, nodes + n);
            if (chunk.size() > 65536) {
              o.raw(chunk.data(), chunk.size() * sizeof(size_t));
              chunk.clear();
            }
            continue;
          }
          o.num(tag);
          o.put(' ');
          for (size_t c = 0; c < n; c++) {
            o.num(nodes[c]);
            o.put(' ');
          }
          o.put('\n');
          o.check();
        }
        if (bin) {
          o.raw(chunk.data(), chunk.size() * sizeof(size_t));
          chunk.clear();
        }
      }
  }
  if (bin) o.put('\n');
  o.put("$EndElements\n");
}

// The periodic links, in the 4.1 layout or (msh2, MSH 4.0) the 2.2 one. MSH2 files keep
// only the links of saved entities (as Gmsh does), MSH 4 files all of them.
void periodic(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set,
              const std::vector<Tag>* msh2) {
  std::vector<const PeriodicLink*> links;
  for (const PeriodicLink& p : mesh.periodic()) {
    const MeshEntity* e = mesh.find(p.dim, p.tag);
    if (!msh2 || !set.filter || (e && !e->physicals.empty())) links.push_back(&p);
  }
  if (links.empty()) return;
  const bool bin = s.binary && !msh2;
  auto tagOf = [&](Tag t) { return msh2 ? (*msh2)[t] : t; };
  const bool legacy = msh2 || msh40(s);
  o.put("$Periodic\n");
  if (bin)
    o.bin<size_t>(links.size());
  else
    o.put(fmt::format("{}\n", links.size()));
  for (const PeriodicLink* link : links) {
    const PeriodicLink& p = *link;
    std::vector<std::pair<Tag, Tag>> pairs;
    for (auto [a, b] : p.nodes)
      if (set.saved(a) && set.saved(b)) pairs.emplace_back(tagOf(a), tagOf(b));
    if (bin) {
      int h[3] = {p.dim, p.tag, p.masterTag};
      o.raw(h, sizeof h);
      o.bin<size_t>(p.affine.size());
      o.raw(p.affine.data(), p.affine.size() * sizeof(double));
      o.bin<size_t>(pairs.size());
      o.raw(pairs.data(), pairs.size() * 2 * sizeof(Tag));
      continue;
    }
    o.put(fmt::format("{} {} {}\n", p.dim, p.tag, p.masterTag));
    if (!legacy || !p.affine.empty()) {
      if (legacy)
        o.put("Affine");
      else
        o.num(p.affine.size());
      for (double v : p.affine) {
        o.put(' ');
        o.real(v);
      }
      o.put('\n');
    }
    o.put(fmt::format("{}\n", pairs.size()));
    for (auto [a, b] : pairs) {
      o.num(a);
      o.put(' ');
      o.num(b);
      o.put('\n');
    }
    o.check();
  }
  if (bin) o.put('\n');
  o.put("$EndPeriodic\n");
}

// MSH2 node numbers: the saved nodes numbered 1, 2, ... in increasing tag order (the
// entity order for meshes numbered as Gmsh numbers them, and the identity for a file read
// back, so that write -> read -> write is stable).
std::vector<Tag> msh2Numbers(const SaveSet& set) {
  std::vector<Tag> num(set.dense.size(), 0);
  Tag n = 0;
  for (Tag t = 0; t < num.size(); t++)
    if (set.saved(t)) num[t] = ++n;
  return num;
}

void nodes2(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set,
            const std::vector<Tag>& num) {
  o.put(msh1(s) ? "$NOD\n" : "$Nodes\n");
  o.num(set.numNodes);
  o.put('\n');
  const double f = s.scalingFactor;
  NodeIndex index(mesh);
  // a partitioned mesh's nodes go in entity order (their numbers), others by tag
  std::vector<Tag> order;
  for (const MeshEntity& e : mesh.entities())
    for (Tag t : e.nodeTags)
      if (mesh.numPartitions() > 0 && t < num.size() && num[t]) order.push_back(t);
  if (mesh.numPartitions() == 0)
    for (Tag t = 0; t < num.size(); t++)
      if (num[t]) order.push_back(t);
  for (Tag t : order) {
    const double* x = index.xyz(t);
    if (s.binary) {
      o.bin<int>(int(num[t]));
      double c[3] = {x[0] * f, x[1] * f, x[2] * f};
      o.raw(c, sizeof c);
      continue;
    }
    o.num(num[t]);
    for (int c = 0; c < 3; c++) {
      o.put(' ');
      o.real(x[c] * f);
    }
    o.put('\n');
    o.check();
  }
  if (s.binary) o.put('\n');
  o.put(msh1(s) ? "$ENDNOD\n" : "$EndNodes\n");
}

// MSH2 elements: once per physical group of the entity (reversed for a negative
// group), or once with physical 0 when everything is saved.
void elements2(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set,
               const std::vector<Tag>& num) {
  const auto& ents = mesh.entities();
  const bool parted = mesh.numPartitions() > 0;
  const bool perGroup = parted ? !s.saveAll && mesh.hasPhysicals() : set.filter;
  // Gmsh's partitioned MSH2 (Mesh.PartitionOldStyleMsh2): no boundaries between parts, no
  // ghost entities, the parent's tag as elementary tag, the partition (and the ghosts'
  // partitions, negative) in the element tags
  auto skip = [&](const MeshEntity& e) {
    return !set.elems[size_t(&e - ents.data())] ||
           (parted && s.partOldStyleMsh2 && e.parentDim > e.dim);
  };
  std::map<Tag, std::vector<int>> ghosts;
  for (const MeshEntity& e : ents)
    for (auto [tag, owner] : e.ghostCells) ghosts[tag].push_back(-e.ghostPartition);
  size_t total = 0;
  for (const MeshEntity& e : ents)
    if (!skip(e)) total += e.numElements() * (perGroup ? e.physicals.size() : 1);
  o.put(msh1(s) ? "$ELM\n" : "$Elements\n");
  o.num(total);
  o.put('\n');
  Tag counter = 0;
  std::vector<int> rec;
  std::vector<Tag> nodes;
  // Gmsh's MSH2 order: by dimension, then by element family, then by entity
  for (Family fam : kGmshFamilyOrder)
    for (const MeshEntity& e : ents) {
      if (skip(e)) continue;
      const int elementary =
          parted && s.partOldStyleMsh2 && e.parentDim == e.dim ? e.parentTag : e.tag;
      std::vector<int> groups = perGroup ? e.physicals : std::vector<int>{0};
      for (const ElementBlock& b : e.blocks) {
        if (elementType(b.type).family != fam) continue;
        const size_t n = size_t(b.nodesPerElement());
        for (size_t k = 0; k < b.size(); k++) {
          for (int g : groups) {
            std::span<const int> perm;
            if (g < 0) {
              perm = reversePermutation(b.type);
              if (perm.empty())
                throw ScriptError(
                    fmt::format("cannot reverse elements of type {} ({}) for physical group {}",
                                b.type, elementType(b.type).name, g));
            }
            nodes.clear();
            for (size_t c = 0; c < n; c++) {
              Tag t = b.nodes[k * n + (perm.empty() ? c : size_t(perm[c]))];
              nodes.push_back(num[t]);
            }
            // MSH2 numbers the saved element copies 1, 2, ... unless told to keep the tags
            Tag tag = s.preserveNumberingMsh2 ? b.tags[k] : ++counter;
            std::vector<int> tags{std::abs(g), elementary};
            if (parted && !e.partitions.empty()) {
              auto gh = ghosts.find(b.tags[k]);
              size_t ng = gh == ghosts.end() ? 0 : gh->second.size();
              tags.insert(tags.end(), {int(1 + ng), e.partitions[0]});
              if (ng) tags.insert(tags.end(), gh->second.begin(), gh->second.end());
            }
            if (s.binary) {
              int h[3] = {b.type, 1, int(tags.size())};
              o.raw(h, sizeof h);
              rec.assign({int(tag)});
              rec.insert(rec.end(), tags.begin(), tags.end());
              for (Tag t : nodes) rec.push_back(int(t));
              o.raw(rec.data(), rec.size() * sizeof(int));
              continue;
            }
            o.num(tag);
            o.put(' ');
            o.num(b.type);
            if (msh1(s)) {  // MSH 1: physical, elementary, then the node count
              o.put(' ');
              o.num(std::abs(g));
              o.put(' ');
              o.num(elementary);
              o.put(' ');
              o.num(n);
            } else {
              o.put(' ');
              o.num(tags.size());
              for (int t : tags) {
                o.put(' ');
                o.num(t);
              }
            }
            for (Tag t : nodes) {
              o.put(' ');
              o.num(t);
            }
            o.put('\n');
            o.check();
          }
        }
      }
    }
  if (s.binary) o.put('\n');
  o.put(msh1(s) ? "$ENDELM\n" : "$EndElements\n");
}

// The mesh of partition `p` alone (Mesh.PartitionSplitMeshFiles): the model entities,
// the partitioned entities of p, and p's ghost entity with its cells' elements; every
// node goes to the first entity (by dimension, then tag) whose elements use it.
Mesh partitionOf(const Mesh& mesh, int p) {
  Mesh sub;
  sub.physicalNames() = mesh.physicalNames();
  sub.setNumPartitions(mesh.numPartitions());
  NodeIndex nodes(mesh);
  std::map<Tag, std::pair<const ElementBlock*, size_t>> byTag;
  for (const MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks)
      for (size_t k = 0; k < b.size(); k++) byTag[b.tags[k]] = {&b, k};
  for (const MeshEntity& e : mesh.entities()) {
    if (e.isGhost() ? e.ghostPartition != p
                    : e.isPartitioned() && std::find(e.partitions.begin(), e.partitions.end(), p) ==
                                               e.partitions.end())
      continue;
    MeshEntity& c = sub.entity(e.dim, e.tag);
    c = e;
    c.nodeTags.clear(), c.xyz.clear(), c.params.clear(), c.hasParams = false;
    for (auto [tag, owner] : e.ghostCells) {
      auto it = byTag.find(tag);
      if (it == byTag.end()) continue;
      const auto [b, k] = it->second;
      const size_t n = size_t(b->nodesPerElement());
      ElementBlock& to = c.block(b->type);
      to.tags.push_back(tag);
      to.nodes.insert(to.nodes.end(), &b->nodes[k * n], &b->nodes[k * n] + n);
    }
  }
  std::vector<char> done(mesh.maxNodeTag() + 1, 0);
  for (MeshEntity& e : sub.entities())
    for (const ElementBlock& b : e.blocks)
      for (Tag t : b.nodes)
        if (t < done.size() && !done[t] && nodes.has(t)) {
          done[t] = 1;
          const double* x = nodes.xyz(t);
          e.addNode(t, x[0], x[1], x[2]);
        }
  return sub;
}

// MSH 3 (Mesh.MshFileVersion 3), as Gmsh 4.8.4's writer: 2.2's sections plus an
// $Entities section with the topology (curves' end points, surfaces' and volumes'
// signed boundaries, physical tags), nodes keeping their tags with a trailing entity
// field (0: no parametric data), elements with their entity and node count, grouped by
// family across the entities (volumes, then surfaces, curves and points).
void entities3(Out& o, const Mesh& mesh) {
  o.put("$Entities\n");
  for (int d = 0; d < 4; d++) {
    o.num(mesh.numEntities(d));
    o.put(d < 3 ? ' ' : '\n');
  }
  for (int d = 0; d < 4; d++)
    for (const MeshEntity& e : mesh.entities()) {
      if (e.dim != d) continue;
      o.put(fmt::format("{} ", e.tag));
      if (d > 0) {
        o.put(fmt::format("{} ", e.boundary.size()));
        for (int b : e.boundary) o.put(fmt::format("{} ", d == 1 ? std::abs(b) : b));
      }
      intList(o, e.physicals, false);
      o.put('\n');
    }
  o.put("$EndEntities\n");
}

void nodes3(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set) {
  o.put(fmt::format("$Nodes\n{}\n", set.numNodes));
  const double f = s.scalingFactor;
  io::forSavedNodes(mesh, set, [&](Tag t, const double* x) {
    if (s.binary) {
      o.bin<int>(int(t));
      const double v[3] = {x[0] * f, x[1] * f, x[2] * f};
      o.raw(v, sizeof v);
      o.bin<int>(0);
      return;
    }
    o.num(t);
    for (int k = 0; k < 3; k++) o.put(' '), o.real(x[k] * f);
    o.put(" 0\n");
  });
  if (s.binary) o.put('\n');
  o.put("$EndNodes\n");
}

void elements3(Out& o, const Mesh& mesh, const WriteSettings& s, const SaveSet& set) {
  o.put(fmt::format("$Elements\n{}\n", set.numElements));
  const Family order[] = {Family::Tetrahedron, Family::Hexahedron, Family::Prism, Family::Pyramid,
                          Family::Triangle,    Family::Quadrangle, Family::Line,  Family::Point};
  const auto& ents = mesh.entities();
  for (Family fam : order)
    for (size_t i = 0; i < ents.size(); i++) {
      if (!set.elems[i]) continue;
      for (const ElementBlock& b : ents[i].blocks) {
        if (elementType(b.type).family != fam) continue;
        const int m = b.nodesPerElement();
        for (size_t j = 0; j < b.size(); j++) {
          const Tag* nodes = &b.nodes[size_t(m) * j];
          if (s.binary) {
            const int head[4] = {int(b.tags[j]), b.type, ents[i].tag, m};
            o.raw(head, sizeof head);
            for (int k = 0; k < m; k++) o.bin<int>(int(nodes[k]));
            continue;
          }
          o.put(fmt::format("{} {} {} {}", b.tags[j], b.type, ents[i].tag, m));
          for (int k = 0; k < m; k++) o.put(' '), o.num(nodes[k]);
          o.put('\n');
        }
        o.check();
      }
    }
  if (s.binary) o.put('\n');
  o.put("$EndElements\n");
}

}  // namespace

void writeMsh3(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (mesh.numPartitions() > 0)
    throw ScriptError(
        fmt::format("writing '{}': partitioned meshes are written in MSH 4.1 or 2.2, not 3", path));
  if (s.saveParametric)
    throw ScriptError(fmt::format(
        "writing '{}': parametric coordinates (Mesh.SaveParametric) are not written in MSH 3 yet",
        path));
  const SaveSet set = io::selectForSave(mesh, s.saveAll, true);
  std::vector<Tag> same(set.dense.size());
  for (Tag t = 0; t < same.size(); t++) same[t] = t;
  io::writeFile(path, [&](Out& o) {
    formatHeader(o, "3", s.binary);
    physicalNames(o, mesh);
    entities3(o, mesh);
    nodes3(o, mesh, s, set);
    elements3(o, mesh, s, set);
    periodic(o, mesh, s, set, &same);
  });
}

void writeMsh4(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (msh40(s) && s.binary)
    throw ScriptError(
        fmt::format("writing '{}': MSH 4.0 is written in ASCII only (as Gmsh)", path));
  const bool partitioned = mesh.numPartitions() > 0;
  if (partitioned && msh40(s))
    throw ScriptError(fmt::format(
        "writing '{}': partitioned meshes are written in MSH 4.1 or 2.2, not 4.0", path));
  if (partitioned && s.partSplitFiles) {  // name_1.msh, name_2.msh, ...
    WriteSettings one = s;
    one.partSplitFiles = false;
    std::string base = path.size() > 4 && path.substr(path.size() - 4) == ".msh"
                           ? path.substr(0, path.size() - 4)
                           : path;
    for (int p = 1; p <= mesh.numPartitions(); p++)
      writeMsh4(partitionOf(mesh, p), fmt::format("{}_{}.msh", base, p), one);
    return;
  }
  SaveSet set =
      partitioned ? partitionedSaveSet(mesh, s.saveAll, true) : io::selectForSave(mesh, s.saveAll);
  io::writeFile(path, [&](Out& o) {
    formatHeader(o, msh40(s) ? "4" : "4.1", s.binary);
    physicalNames(o, mesh);
    entities4(o, mesh, s);
    if (partitioned) entities4(o, mesh, s, true);
    if (mesh.numNodes() || mesh.numElements()) {  // none for an entity-only model (gmsh -0)
      nodes4(o, mesh, s, set);
      elements4(o, mesh, s, set);
    }
    periodic(o, mesh, s, set, nullptr);
    ghostElements(o, mesh, s.binary);
  });
}

void writeMsh2(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const bool partitioned = mesh.numPartitions() > 0;
  SaveSet set =
      partitioned ? partitionedSaveSet(mesh, s.saveAll, false) : io::selectForSave(mesh, s.saveAll);
  io::writeFile(path, [&](Out& o) {
    if (!msh1(s)) {
      formatHeader(o, "2.2", s.binary);
      physicalNames(o, mesh);
    }
    std::vector<Tag> num = partitioned ? set.dense : msh2Numbers(set);
    nodes2(o, mesh, s, set, num);
    elements2(o, mesh, s, set, num);
    periodic(o, mesh, s, set, &num);
  });
}

}  // namespace geovm::mesh
