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
#include "mesh/quality.h"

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

namespace geovm::mesh {
namespace {

// Gmsh's .pos name of an element: S + the family's letter, "2" for the complete
// second-order types Gmsh names so (the others keep their family's first-order name, as
// Gmsh's classes inherit it), prisms of higher order by their order.
std::string posName(const ElementType& t) {
  static const char* const kLetters[] = {"P", "L", "T", "Q", "S", "Y", "I", "H"};
  std::string name = std::string("S") + kLetters[int(t.family)];
  const bool second = t.order == 2 && !t.serendipity && t.family != Family::Pyramid;
  if (second) name += "2";
  if (t.family == Family::Prism && t.order >= 3) name += std::to_string(t.order);
  return name;
}

// C's "%g".
std::string g6(double v) { return fmt::format("{:g}", v); }

// One element of the mesh as a .pos record: its nodes' coordinates ("%g"), then each
// value asked for (Print.Post*), once per node.
void posElement(Out& o, const NodeIndex& nodes, const MeshEntity& e, const ElementBlock& b,
                size_t i, const WriteSettings& s) {
  const ElementType& t = elementType(b.type);
  const size_t m = size_t(t.numNodes);
  std::vector<double> corners;
  o.put(posName(t)), o.put('(');
  for (size_t k = 0; k < m; k++) {
    const double* x = nodes.xyz(b.nodes[m * i + k]);
    if (k < size_t(t.numCorners)) corners.insert(corners.end(), x, x + 3);
    print(o, "{}{},{},{}", k ? "," : "", g6(x[0] * s.scalingFactor), g6(x[1] * s.scalingFactor),
          g6(x[2] * s.scalingFactor));
  }
  o.put("){");
  bool first = true;
  auto each = [&](const std::string& v) {
    for (size_t k = 0; k < m; k++) o.put(first ? "" : ","), o.put(v), first = false;
  };
  if (s.posElementary) each(std::to_string(e.tag));
  if (s.posElement) each(std::to_string(b.tags[i]));
  if (s.posSICN) each(g6(elementSICN(t.family, corners.data())));
  if (s.posGamma) each(g6(elementGamma(t.family, corners.data())));
  o.put("};\n");
}

}  // namespace

// The mesh as a post-processing view (`pos`), as Gmsh's writePOS: a list-based view
// "Statistics" whose values per element are the ones Print.Post* ask for, in Gmsh's
// order (elementary tag, element tag, SICN, SIGE, gamma, disto), for the saved
// entities' elements. Gmsh writes an empty file when no value is asked for.
void writePos(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (s.posSIGE || s.posDisto)
    throw ScriptError(
        fmt::format("writing '{}': the {} quality measure is not implemented yet "
                    "(Print.Post{})",
                    path, s.posSIGE ? "SIGE" : "Disto", s.posSIGE ? "SIGE" : "Disto"));
  std::string names;
  auto add = [&](bool on, const char* name) {
    if (on) names += (names.empty() ? "\"" : ",\"") + std::string(name) + "\"";
  };
  add(s.posElementary, "Elementary Entity"), add(s.posElement, "Element Number");
  add(s.posSICN, "SICN"), add(s.posGamma, "Gamma");
  const SaveSet set = io::selectForSave(mesh, s.saveAll);
  const NodeIndex nodes(mesh);
  io::writeFile(path, [&](Out& o) {
    if (names.empty()) return;
    print(o, "View \"Statistics\" {{\nT2(1.e5,30,{}){{{}}};\n", (1 << 16) | (4 << 8), names);
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      for (size_t i = 0; i < b.size(); i++) posElement(o, nodes, e, b, i, s);
    });
    o.put("};\n");
  });
}

namespace {

// The surfaces' triangles and quadrangles (4-node ones as two triangles, corners 0 1 2
// and 0 2 3; higher-order ones, as Gmsh, as the first only) as one X3D shape, as Gmsh's
// writeX3dFaces with a mesh.
void x3dShape(Out& o, const NodeIndex& nodes, const std::vector<const MeshEntity*>& faces,
              const std::string& name, double f, const std::string& path) {
  size_t facets = 0;
  for (const MeshEntity* e : faces)
    for (const ElementBlock& b : e->blocks) {
      const Family fam = elementType(b.type).family;
      facets += fam == Family::Triangle ? b.size() : fam == Family::Quadrangle ? 2 * b.size() : 0;
    }
  print(o,
        "    <Shape DEF=\"{}\">\n     <Appearance><Material DEF=\"mat{}\"></Material>"
        "</Appearance>\n",
        name, name);
  if (!facets && !faces.empty())  // Gmsh triangulates the CAD surfaces then
    throw ScriptError(fmt::format(
        "writing '{}': X3D of surfaces without a mesh is not implemented (mesh them first)", path));
  const bool stl = faces.empty();  // Gmsh's CAD branch, empty
  print(o, "     <TriangleSet DEF=\"set{}\">\n      <Coordinate point=\"\n", name);
  for (const MeshEntity* e : faces)
    for (Family fam : {Family::Triangle, Family::Quadrangle})
      for (const ElementBlock& b : e->blocks) {
        if (elementType(b.type).family != fam) continue;
        const size_t m = size_t(b.nodesPerElement());
        for (size_t i = 0; i < b.size(); i++) {
          const int corners[2][3] = {{0, 1, 2}, {0, 2, 3}};
          for (int half = 0; half < (m == 4 ? 2 : 1); half++)  // Gmsh: 4-node quads only
            for (int c : corners[half]) {
              const double* x = nodes.xyz(b.nodes[m * i + size_t(c)]);
              print(o, "{} {} {}\n", g6(x[0] * f), g6(x[1] * f), g6(x[2] * f));
            }
        }
      }
  o.put("\"></Coordinate>\n");
  if (stl) o.put("      <Normal vector=\"\n\"></Normal>\n");
  o.put("     </TriangleSet>\n    </Shape>\n");
}

}  // namespace

// X3D as Gmsh's writeX3D from the mesh: the surfaces as one shape (Print.X3dSurfaces 1),
// one per surface (2) or one per physical surface (3), and the points as spheres
// (Print.X3dVertices). Curves (Print.X3dEdges) come from Gmsh's CAD triangulation, which
// the mesh writers do not have: refused when there is a curve to write.
void writeX3d(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (!s.x3dSurfaces && !s.x3dEdges && !s.x3dVertices)
    throw ScriptError(fmt::format("no surfaces, edges or vertices to write into '{}'", path));
  const bool all = s.saveAll || !mesh.hasPhysicals();
  std::vector<const MeshEntity*> saved[3];
  for (const MeshEntity& e : mesh.entities())
    if (e.dim < 3 && (all || !e.physicals.empty())) saved[e.dim].push_back(&e);
  if (s.x3dEdges && !saved[1].empty())
    throw ScriptError(
        fmt::format("writing '{}': X3D curves (Print.X3dEdges) are not implemented yet", path));
  const NodeIndex nodes(mesh);
  io::writeFile(path, [&](Out& o) {
    o.put(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD "
        "X3D 3.3//EN\" \"http://www.web3d.org/specifications/x3d-3.3.dtd\">\n<X3D "
        "profile='Interchange' version='3.3'  "
        "xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' >\n  <head>\n    <meta "
        "name='creator' content='gmsh'/> \n  </head>\n  <Scene>\n");
    if (s.x3dSurfaces) {
      o.put("   <Group DEF=\"faces\">\n");
      if (s.x3dSurfaces == 1) x3dShape(o, nodes, saved[2], "face", s.scalingFactor, path);
      if (s.x3dSurfaces == 2)
        for (const MeshEntity* e : saved[2])
          x3dShape(o, nodes, {e}, e->name.empty() ? fmt::format("face{}", e->tag) : e->name,
                   s.scalingFactor, path);
      if (s.x3dSurfaces == 3)
        for (const PhysicalGroup& g : mesh.physicalGroups()) {
          if (g.dim != 2) continue;
          std::vector<const MeshEntity*> faces;
          for (int t : g.entities)
            if (const MeshEntity* e = mesh.find(2, std::abs(t))) faces.push_back(e);
          x3dShape(o, nodes, faces,
                   g.name.empty() ? fmt::format("physicalsurface{}", g.tag) : g.name,
                   s.scalingFactor, path);
        }
      o.put("   </Group>\n");
    }
    if (s.x3dEdges) o.put("   <Group DEF=\"edges\">\n   </Group>\n");
    if (s.x3dVertices) {
      o.put("   <Group DEF=\"vertices\" render=\"false\">\n");
      for (const MeshEntity& e : mesh.entities()) {
        if (e.dim != 0) continue;
        if (e.xyz.empty())
          throw ScriptError(fmt::format("writing '{}': point {} has no mesh node", path, e.tag));
        print(o, "   <Transform DEF=\"vertex{}\" translation=\"{} {} {}\">\n    <Shape>\n", e.tag,
              g6(e.xyz[0]), g6(e.xyz[1]), g6(e.xyz[2]));
        print(o, "     <Appearance><Material DEF=\"matvertex{}\"></Material></Appearance>\n",
              e.tag);
        o.put("     <Sphere></Sphere>\n    </Shape>\n   </Transform>\n");
      }
      o.put("   </Group>\n");
    }
    o.put("  </Scene>\n</X3D>\n");
  });
}

}  // namespace geovm::mesh
