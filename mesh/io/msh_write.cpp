// The MSH writers: format 4.1 (entities with bounding boxes, physical tags and
// bounding entities, nodes in entity blocks with optional parametric coordinates,
// elements in entity/type blocks, periodic links) and the legacy format 2.2, both in
// ASCII and binary, following Gmsh's layout and physical-group saving rules.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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

void entities4(Out& o, const Mesh& mesh, const WriteSettings& s) {
  if (mesh.entities().empty()) return;
  const bool bin = s.binary;
  const double f = s.scalingFactor;
  o.put("$Entities\n");
  for (int d = 0; d < 4; d++) {
    if (bin)
      o.bin<size_t>(size_t(mesh.numEntities(d)));
    else {
      o.num(mesh.numEntities(d));
      o.put(d < 3 ? ' ' : '\n');
    }
  }
  for (const MeshEntity& e : mesh.entities()) {
    if (bin)
      o.bin<int>(e.tag);
    else {
      o.num(e.tag);
      o.put(' ');
    }
    int nb = e.dim == 0 && !msh40(s) ? 3 : 6;
    for (int i = 0; i < nb; i++) {
      double v = (i < 3 ? e.box.min[i] : e.box.max[i - 3]) * f;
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
  o.put("$EndEntities\n");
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
  for (Tag t = 0; t < num.size(); t++) {
    if (!num[t]) continue;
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
  const bool perGroup = set.filter;
  size_t total = 0;
  for (size_t i = 0; i < ents.size(); i++)
    if (set.elems[i]) total += ents[i].numElements() * (perGroup ? ents[i].physicals.size() : 1);
  o.put(msh1(s) ? "$ELM\n" : "$Elements\n");
  o.num(total);
  o.put('\n');
  Tag counter = 0;
  std::vector<int> rec;
  std::vector<Tag> nodes;
  // Gmsh's MSH2 order: by dimension, then by element family, then by entity
  for (Family fam : kGmshFamilyOrder)
    for (size_t i = 0; i < ents.size(); i++) {
      if (!set.elems[i]) continue;
      const MeshEntity& e = ents[i];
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
            if (s.binary) {
              int h[3] = {b.type, 1, 2};
              o.raw(h, sizeof h);
              rec.assign({int(tag), std::abs(g), e.tag});
              for (Tag t : nodes) rec.push_back(int(t));
              o.raw(rec.data(), rec.size() * sizeof(int));
              continue;
            }
            o.num(tag);
            o.put(' ');
            o.num(b.type);
            o.put(msh1(s) ? " " : " 2 ");
            o.num(std::abs(g));
            o.put(' ');
            o.num(e.tag);
            if (msh1(s)) o.put(' '), o.num(n);  // MSH 1: the node count instead of the tag count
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

}  // namespace

void writeMsh4(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (msh40(s) && s.binary)
    throw ScriptError(
        fmt::format("writing '{}': MSH 4.0 is written in ASCII only (as Gmsh)", path));
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  io::writeFile(path, [&](Out& o) {
    formatHeader(o, msh40(s) ? "4" : "4.1", s.binary);
    physicalNames(o, mesh);
    entities4(o, mesh, s);
    if (mesh.numNodes() || mesh.numElements()) {  // none for an entity-only model (gmsh -0)
      nodes4(o, mesh, s, set);
      elements4(o, mesh, s, set);
    }
    periodic(o, mesh, s, set, nullptr);
  });
}

void writeMsh2(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  io::writeFile(path, [&](Out& o) {
    if (!msh1(s)) {
      formatHeader(o, "2.2", s.binary);
      physicalNames(o, mesh);
    }
    std::vector<Tag> num = msh2Numbers(set);
    nodes2(o, mesh, s, set, num);
    elements2(o, mesh, s, set, num);
    periodic(o, mesh, s, set, &num);
  });
}

}  // namespace geovm::mesh
