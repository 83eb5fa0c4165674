// Writers for the simple surface and volume formats Gmsh writes, byte for byte as
// Gmsh 4.8.4 writes them: PLY2 (triangles), VRML 1.0 (`wrl`: lines, triangles and
// quadrangles), Castem's MAIL (triangles), IR3 (surface and volume elements) and Matlab
// (`m`, every element type). Nodes
// are numbered densely in entity order among the saved ones (io_common.h), and elements
// are saved by Gmsh's physical-group rule (PLY2: every element).
#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <utility>

#include "mesh/element_types.h"
#include "mesh/io/io_common.h"

namespace geovm::mesh {
namespace {

using io::forSavedBlocks;
using io::Out;
using io::SaveSet;

constexpr int kLine = 1, kTriangle = 2, kQuadrangle = 3;

// Formats into the buffer (short lines only).
template <class... Args>
void print(Out& o, fmt::format_string<Args...> f, Args&&... args) {
  char tmp[512];
  const auto r = fmt::format_to_n(tmp, sizeof tmp, f, std::forward<Args>(args)...);
  o.raw(tmp, std::min(r.size, sizeof tmp));
}

// x, y and z as "%.16g" separated by spaces, scaled.
void xyz(Out& o, const double* x, double scale) {
  o.real(x[0] * scale), o.put(' '), o.real(x[1] * scale), o.put(' '), o.real(x[2] * scale);
}

// Calls fn(entity, block) for every saved block of `type`.
template <class Fn>
void forSavedType(const Mesh& mesh, const SaveSet& set, int type, Fn&& fn) {
  forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
    if (b.type == type) fn(e, b);
  });
}

size_t countOf(const Mesh& mesh, const SaveSet& set, int type) {
  size_t n = 0;
  forSavedType(mesh, set, type, [&](const MeshEntity&, const ElementBlock& b) { n += b.size(); });
  return n;
}

}  // namespace

void writePly2(const Mesh& mesh, const std::string& path, const WriteSettings&) {
  // Gmsh saves every node and every surface triangle, physical groups or not, unscaled.
  const SaveSet set = io::selectForSave(mesh, true, true);
  io::writeFile(path, [&](Out& o) {
    print(o, "{}\n{}\n", set.numNodes, countOf(mesh, set, kTriangle));
    io::forSavedNodes(mesh, set, [&](Tag, const double* x) { xyz(o, x, 1.0), o.put('\n'); });
    forSavedType(mesh, set, kTriangle, [&](const MeshEntity&, const ElementBlock& b) {
      for (size_t i = 0; i < b.size(); ++i) {
        o.put("3 ");
        for (int k = 0; k < 3; ++k) o.put(' '), o.num(set.dense[b.nodes[3 * i + size_t(k)]] - 1);
        o.put('\n');
      }
    });
  });
}

void writeVrml(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const SaveSet set = io::selectForSave(mesh, s.saveAll, true);
  io::writeFile(path, [&](Out& o) {
    o.put("#VRML V1.0 ascii\n#created by Gmsh\nCoordinate3 {\n  point [\n");
    // The nodes of points, curves and surfaces (volume nodes are numbered, not written).
    for (const MeshEntity& e : mesh.entities())
      for (size_t k = 0; e.dim < 3 && k < e.numNodes(); k++)
        if (set.saved(e.nodeTags[k])) xyz(o, &e.xyz[3 * k], s.scalingFactor), o.put(",\n");
    o.put("  ]\n}\n");
    const auto& ents = mesh.entities();
    for (int dim : {1, 2})
      for (size_t i = 0; i < ents.size(); ++i) {
        const MeshEntity& e = ents[i];
        if (e.dim != dim || !set.elems[i]) continue;
        print(o, "DEF {}{} {} {{\n  coordIndex [\n", dim == 1 ? "Curve" : "Surface", e.tag,
              dim == 1 ? "IndexedLineSet" : "IndexedFaceSet");
        const int types[2] = {dim == 1 ? kLine : kTriangle, dim == 1 ? kLine : kQuadrangle};
        for (int type : std::span<const int>(types, dim == 1 ? 1 : 2))
          for (const ElementBlock& b : e.blocks) {
            if (b.type != type) continue;
            const size_t m = size_t(b.nodesPerElement());
            for (size_t j = 0; j < b.size(); ++j) {
              for (size_t k = 0; k < m; ++k) o.num(set.dense[b.nodes[m * j + k]] - 1), o.put(',');
              o.put("-1,\n");
            }
          }
        o.put("  ]\n}\n");
      }
  });
}

void writeMail(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const SaveSet set = io::selectForSave(mesh, s.saveAll, true);
  const size_t triangles = countOf(mesh, set, kTriangle);
  io::writeFile(path, [&](Out& o) {
    print(o, " {} {}\n", set.numNodes, triangles);
    // Gmsh writes every node here, saved or not.
    for (const MeshEntity& e : mesh.entities())
      for (size_t k = 0; k < e.numNodes(); ++k)
        print(o, " {:19.10E} {:19.10E} {:19.10E}\n", e.xyz[3 * k] * s.scalingFactor,
              e.xyz[3 * k + 1] * s.scalingFactor, e.xyz[3 * k + 2] * s.scalingFactor);
    forSavedType(mesh, set, kTriangle, [&](const MeshEntity&, const ElementBlock& b) {
      for (size_t i = 0; i < b.size(); ++i)
        print(o, " {} {} {}\n", set.dense[b.nodes[3 * i]], set.dense[b.nodes[3 * i + 1]],
              set.dense[b.nodes[3 * i + 2]]);
    });
    for (size_t i = 0; i < triangles; ++i) o.put(" 0 0 0\n");  // edges: Gmsh writes none
  });
}

void writeIr3(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const SaveSet set = io::selectForSave(mesh, s.saveAll, true);
  size_t count[4] = {0, 0, 0, 0};
  forSavedBlocks(mesh, set,
                 [&](const MeshEntity& e, const ElementBlock& b) { count[e.dim] += b.size(); });
  io::writeFile(path, [&](Out& o) {
    o.put("33\n");
    if (count[2] && count[3])
      print(o, "{} {} {}\n", set.numNodes, count[2], count[3]);
    else
      print(o, "{} {}\n", set.numNodes, count[2] ? count[2] : count[3]);
    io::forSavedNodes(mesh, set, [&](Tag t, const double* x) {
      o.num(set.dense[t]), o.put(' '), xyz(o, x, s.scalingFactor), o.put('\n');
    });
    for (int dim : {2, 3}) {
      size_t num = 1;
      forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
        if (e.dim != dim) return;
        const int physical = e.physicals.empty() ? 0 : e.physicals[0];
        const int ref = s.saveElementTagType == 2 ? std::abs(physical) : e.tag;
        const size_t m = size_t(b.nodesPerElement());
        const std::span<const int> perm =
            physical < 0 ? reversePermutation(b.type) : std::span<const int>{};
        if (physical < 0 && perm.empty())
          throw ScriptError(
              fmt::format("cannot reverse elements of type {} ({}) for physical group {}", b.type,
                          elementType(b.type).name, physical));
        for (size_t i = 0; i < b.size(); ++i) {
          print(o, "{} {} {}", num++, ref, m);
          for (size_t k = 0; k < m; ++k)
            o.put(' '), o.num(set.dense[b.nodes[m * i + (perm.empty() ? k : size_t(perm[k]))]]);
          o.put('\n');
        }
      });
    }
  });
}

}  // namespace geovm::mesh

namespace geovm::mesh {
namespace {

// Gmsh's Matlab name of an element type: the family's plural, the number of nodes past
// first order, "I" for the incomplete types that share their count with a complete one.
std::string matlabName(const ElementType& t) {
  static const char* const kFamilies[] = {"PNT",  "LINES",    "TRIANGLES", "QUADS",
                                          "TETS", "PYRAMIDS", "PRISMS",    "HEXAS"};
  if (t.family == Family::Point) return "PNT";
  std::string name = kFamilies[int(t.family)];
  if (t.numNodes != t.numCorners) name += std::to_string(t.numNodes);
  if (t.id == 24 || t.id == 40 || t.id == 53 || t.id == 60) name += "I";
  return name;
}

}  // namespace

// Matlab (`m`), as Gmsh's writeMATLAB in its load_gmsh2.m layout: the saved nodes, then
// one array per element type (in MSH type order) whose rows are the nodes' ranks and the
// physical group (once per group; 0 when every element is saved: Gmsh passes the group
// where the elementary tag is printed, and never reverses).
void writeMatlab(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const bool all = s.saveAll || !mesh.hasPhysicals();
  const SaveSet set = io::selectForSave(mesh, all, true);
  std::map<int, std::vector<std::pair<const ElementBlock*, int>>> byType;  // (block, group)
  for (const MeshEntity& e : mesh.entities()) {
    std::vector<int> groups = all ? std::vector<int>{0} : e.physicals;
    for (int g : groups)
      for (const ElementBlock& b : e.blocks)
        if (b.size()) byType[b.type].emplace_back(&b, g);
  }
  io::writeFile(path, [&](Out& o) {
    print(o, "%  Matlab mesh\n% {}, Created by Gmsh\n% ASCII\n", s.modelName);
    print(o, "clear msh;\nmsh.nbNod = {};\nmsh.POS = [\n", set.numNodes);
    io::forSavedNodes(mesh, set,
                      [&](Tag, const double* x) { xyz(o, x, s.scalingFactor), o.put(";\n"); });
    o.put("];\nmsh.MAX = max(msh.POS);\nmsh.MIN = min(msh.POS);\n");
    for (const auto& [type, blocks] : byType) {
      print(o, "msh.{} =[\n", matlabName(elementType(type)));
      for (const auto& [b, group] : blocks) {
        const size_t m = size_t(b->nodesPerElement());
        for (size_t i = 0; i < b->size(); ++i) {
          for (size_t k = 0; k < m; ++k) o.put(' '), o.num(set.dense[b->nodes[m * i + k]]);
          o.put(' '), o.num(group), o.put('\n');
        }
      }
      o.put("];\n");
    }
  });
}

}  // namespace geovm::mesh
