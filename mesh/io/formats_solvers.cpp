// Writers for four more solver formats, byte for byte as Gmsh 4.8.4 writes them:
// LS-DYNA keyword files (`key`), Tochnog input files (`dat`), DIFF/GridFE files
// (`diff`) and Gambit neutral files (`neu`). All three keep the node tags (Gmsh indexes the nodes
// without renumbering) and the element tags, and follow Gmsh's own quirks, each said where it is
// written.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <unordered_map>
#include <utility>

#include "mesh/element_types.h"
#include "mesh/io/io_common.h"

namespace geovm::mesh {
namespace {

using io::forSavedBlocks;
using io::Out;
using io::SaveSet;

// Formats into the buffer (short pieces only).
template <class... Args>
void print(Out& o, fmt::format_string<Args...> f, Args&&... args) {
  char tmp[512];
  const auto r = fmt::format_to_n(tmp, sizeof tmp, f, std::forward<Args>(args)...);
  o.raw(tmp, std::min(r.size, sizeof tmp));
}

// C's "%.<prec>g" (fmt's {:g} keeps a trailing ".0" off but formats exponents as C does).
std::string gfmt(double v, int prec) { return fmt::format("{:.{}g}", v, prec); }

// The largest dimension among the mesh's entities (Gmsh's GModel::getDim()).
int modelDim(const Mesh& mesh) {
  int d = -1;
  for (const MeshEntity& e : mesh.entities()) d = std::max(d, e.dim);
  return d;
}

// Calls fn(entity, block) for the blocks of `family` of entity e, in block order.
template <class Fn>
void forFamily(const MeshEntity& e, Family fam, Fn&& fn) {
  for (const ElementBlock& b : e.blocks)
    if (b.size() && elementType(b.type).family == fam) fn(b);
}

// The physical groups per dimension as Gmsh's getPhysicalGroups lists them: group tag ->
// the indices of its entities, in entity order.
std::map<int, std::vector<size_t>> groupsOf(const Mesh& mesh, int dim) {
  std::map<int, std::vector<size_t>> g;
  const auto& ents = mesh.entities();
  for (size_t i = 0; i < ents.size(); i++)
    if (ents[i].dim == dim)
      for (int p : ents[i].physicals) {
        std::vector<size_t>& v = g[std::abs(p)];
        if (v.empty() || v.back() != i) v.push_back(i);
      }
  return g;
}

// ----------------------------------------------------------------------- LS-DYNA KEY

// Gmsh's KEY card suffix for an element type, or nullptr (points and pyramids are not
// written). Higher-order elements take their family's first-order card, as Gmsh's
// classes inherit it.
const char* keyCard(const ElementType& t) {
  switch (t.family) {
    case Family::Line: return t.numNodes == 3 ? "_BEAM_ELBOW" : "_BEAM";
    case Family::Triangle:
    case Family::Quadrangle: return "_SHELL";
    case Family::Tetrahedron: return "_SOLID";
    case Family::Hexahedron:
      return t.numNodes == 20 ? "_SOLID_H20" : t.numNodes == 27 ? "_SOLID_H27" : "_SOLID";
    case Family::Prism: return t.numNodes == 15 ? "_SOLID_P15" : "_SOLID";
    default: return nullptr;
  }
}

// Gmsh's KEY node order (KEY node i is MSH node perm[i]; empty: the same order).
std::vector<int> keyOrder(int type) {
  switch (type) {
    case 8: return {0, 2, 1};                                            // 3-node line (UNV's)
    case 11: return {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};                      // 10-node tet (BDF's)
    case 18: return {0, 1, 2, 3, 4, 5, 6, 9, 7, 8, 10, 11, 12, 14, 13};  // 15-node prism
    case 17: return {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 16, 18, 19, 17, 10, 12, 14, 15};
    case 12:
      return {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
              19, 17, 10, 12, 14, 15, 26, 20, 25, 21, 23, 24, 22};
    default: return {};
  }
}

// One KEY element line: "num, pid, n1, n2, ..." padded as Gmsh pads each kind (a
// 4-node tetrahedron repeats its last node to 8, a triangle its third to 4, a 3-node
// beam puts its third node ninth), 10 values a line.
void keyElement(Out& o, const ElementBlock& b, size_t i, int pid) {
  const ElementType& t = elementType(b.type);
  const size_t m = size_t(t.numNodes);
  const std::vector<int> perm = keyOrder(b.type);
  std::vector<long> nid(std::max<size_t>(m, 9) + 1, 0);
  for (size_t k = 0; k < m; k++)
    nid[k] = long(b.nodes[m * i + (perm.empty() ? k : size_t(perm[k]))]);
  size_t n = m;
  if (t.dim == 3) {
    if (n == 4) nid[7] = nid[6] = nid[5] = nid[4] = nid[3];
    if (n == 6) nid[7] = nid[6] = nid[5], nid[5] = nid[4];
    n = std::max<size_t>(n, 8);
  } else if (t.dim == 2 && n == 3) {
    nid[3] = nid[2], n = 4;
  } else if (t.dim == 2 && n == 6) {
    nid[7] = nid[6] = nid[5], nid[5] = nid[4], nid[4] = nid[3], nid[3] = nid[2], n = 8;
  } else if (t.dim == 1 && n == 3) {
    nid[8] = nid[2];
    std::fill(nid.begin() + 2, nid.begin() + 8, 0);
    n = 9;
  }
  print(o, "{}, {}, ", b.tags[i], pid);
  for (size_t k = 0; k < n; k++) {
    o.num(nid[k]);
    if (k + 1 == n) break;
    o.put(", ");
    if ((k + 2) % 10 == 0) o.put('\n');
  }
  o.put('\n');
}

}  // namespace

// LS-DYNA keyword file as Gmsh's writeKEY: every saved node ("tag, x, y, z" in %.12g),
// then per entity and element family an *ELEMENT card. Gmsh's Mesh.SaveAll bits are
// replicated: without physical groups points, surfaces and volumes are saved but not
// curves; with -save_all and groups every node but only the grouped entities' elements.
// The set name is Gmsh's: the physical name looked up by the entity's tag, followed by
// the tag again.
void writeKey(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const int saveAll = mesh.hasPhysicals() ? (s.saveAll ? 1 : 0) : 0x51;
  const SaveSet nodes = io::selectForSave(mesh, saveAll != 0, true);
  static constexpr const char* kKinds[4] = {"Line", "Line", "Surface", "Volume"};
  io::writeFile(path, [&](Out& o) {
    print(o, "$# LS-DYNA Keyword file created by Gmsh\n*KEYWORD\n*TITLE\n {}\n*NODE\n", path);
    io::forSavedNodes(mesh, nodes, [&](Tag t, const double* x) {
      const double f = s.scalingFactor;
      print(o, "{}, {}, {}, {}\n", t, gfmt(x[0] * f, 12), gfmt(x[1] * f, 12), gfmt(x[2] * f, 12));
    });
    for (int dim = 1; dim <= 3; dim++)
      for (const MeshEntity& e : mesh.entities()) {
        if (e.dim != dim || !((saveAll & (1 << (2 * dim))) || !e.physicals.empty())) continue;
        for (Family fam : kGmshFamilyOrder) {
          const ElementBlock* first = nullptr;
          forFamily(e, fam, [&](const ElementBlock& b) { first = first ? first : &b; });
          const char* card = first ? keyCard(elementType(first->type)) : nullptr;
          if (!card) continue;
          const std::string set = io::solverGroupName(mesh, dim, e.tag, kKinds);
          print(o, "*ELEMENT{}\n$#SET_ELEMENT={}{}\n", card, set, e.tag);
          forFamily(e, fam, [&](const ElementBlock& b) {
            for (size_t i = 0; i < b.size(); i++) keyElement(o, b, i, dim * 1000000 + e.tag);
          });
        }
      }
    if (s.saveGroupsOfNodes)
      throw ScriptError(fmt::format(
          "writing '{}': node sets (Mesh.SaveGroupsOfNodes) are not written in KEY files yet",
          path));
    o.put("*END\n");
  });
}

// ------------------------------------------------------------------------- Tochnog

namespace {

// Gmsh's Tochnog element name, or nullptr; higher orders take the first-order name of
// their family (Gmsh's classes inherit it) but for the ones Gmsh names.
const char* tochnogName(const ElementType& t) {
  switch (t.family) {
    case Family::Line: return t.numNodes == 3 ? "-bar3" : "-bar2";
    case Family::Triangle: return t.numNodes == 6 ? "-tria6" : "-tria3";
    case Family::Quadrangle: return t.numNodes == 9 ? "-quad9" : "-quad4";
    case Family::Tetrahedron: return t.numNodes == 10 ? "-tet10" : "-tet4";
    case Family::Hexahedron: return t.numNodes == 27 ? "-hex27" : "-hex8";
    default: return nullptr;
  }
}

constexpr const char* kTochnogHeader =
    "(----Tochnog Input File Created by Gmsh Version 2.13.1 ----)\n \n"
    "(**EDIT OR MODIFY THE ENTRIES BELOW AS REQUIRED**)\necho  -yes \n"
    "number of space dimensions (add number here) \nderivatives \nmateri_velocity \n"
    "materi_displacement \nmateri_strain_total  \nmateri_stress  \ncondif_temperature \n"
    "number_of_integration_points (add number here) \nend_initia \n"
    "options_element_dof -yes  \n\n(----------------Nodes----------------)\n\n";

constexpr const char* kTochnogGroups =
    "( +------------+---------Physical Groups Section----------+------------+\n\n"
    "- In Tochnog use Physical Groups to define 'element_group' entities to  -\n"
    "- identify materials, and groups of nodes to apply boundary conditions -)\n\n"
    "(- For example, groups of ELEMENTS chosen using gmsh 'physical groups' can be used as "
    "follows)\n"
    "(- element_group  -ra INSERT HERE GROUP OF ELEMENTS SAVED WITH GMSH -ra  Material "
    "number)\n\n"
    "(- For example, groups of nodes chosen using gmsh 'physical groups' can be used as "
    "follows)\n"
    "(- bounda_unknown 0  -ra INSERT HERE GROUP OF NODES SAVED WITH GMSH -ra   -velx -vely )\n"
    "(- bounda_time 0      0.000      0.000 1000000.000      0.000 )\n\n"
    "( +------------+---------Physical Groups Section----------+------------+\n";

// Numbers ten a line, each followed by a space (Tochnog's sets).
template <class List>
void tenPerLine(Out& o, const List& values) {
  size_t n = 0;
  for (auto v : values) {
    if (n && n % 10 == 0) o.put('\n');
    o.num(v), o.put(' ');
    n++;
  }
  o.put('\n');
}

// Tochnog's element and node sets, one per physical group (Gmsh writes the node sets
// whenever Mesh.ScalingFactor is non-zero: it passes the factor as their flag).
void tochnogSets(Out& o, const Mesh& mesh, const WriteSettings& s) {
  static constexpr const char* kKinds[4] = {"Point", "Line", "Surface", "Volume"};
  const auto& ents = mesh.entities();
  for (int dim = 1; dim <= 3; dim++)
    for (const auto& [tag, members] : groupsOf(mesh, dim)) {
      print(o, "\n(Element sets ===> 'element_group' to identify DIFFERENT MATERIALS ={})\n",
            io::solverGroupName(mesh, dim, tag, kKinds));
      std::vector<Tag> elems;
      for (size_t i : members)
        for (Family fam : kGmshFamilyOrder)
          forFamily(ents[i], fam, [&](const ElementBlock& b) {
            elems.insert(elems.end(), b.tags.begin(), b.tags.end());
          });
      tenPerLine(o, elems);
    }
  if (s.scalingFactor == 0) return;
  for (int dim = 0; dim <= 3; dim++)
    for (const auto& [tag, members] : groupsOf(mesh, dim)) {
      std::set<Tag> nodes;
      for (size_t i : members)
        for (const ElementBlock& b : ents[i].blocks) nodes.insert(b.nodes.begin(), b.nodes.end());
      print(o, "\n(Node sets ===> Used to set BOUNDARY CONDITIONS in Tochnog ={})\n\n",
            io::solverGroupName(mesh, dim, tag, kKinds));
      tenPerLine(o, nodes);
    }
}

}  // namespace

// Tochnog input file as Gmsh's writeTOCHNOG: the saved nodes with as many coordinates
// as the model has dimensions (unscaled: Gmsh's scaling argument lands on the node-set
// flag), the elements of the model's dimension only (tetrahedra and hexahedra in 3D,
// triangles and quadrangles in 2D, lines in 1D), then the groups.
void writeTochnog(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const bool all = s.saveAll || !mesh.hasPhysicals();
  const SaveSet set = io::selectForSave(mesh, all, true);
  const int dim = modelDim(mesh);
  io::writeFile(path, [&](Out& o) {
    o.put(kTochnogHeader);
    io::forSavedNodes(mesh, set, [&](Tag t, const double* x) {
      print(o, "node {}", t);
      for (int k = 0; k < std::max(dim, 0) && k < 3; k++) o.put(' '), o.real(x[k]);
      if (dim <= 0) o.put("ERROR -- unsupported dimension: " + std::to_string(dim));
      o.put('\n');
    });
    o.put("\n(++++++++++++++ E L E M E N T S ++++++++++++++)\n\n");
    const Family fams[3][2] = {{Family::Line, Family::Line},
                               {Family::Triangle, Family::Quadrangle},
                               {Family::Tetrahedron, Family::Hexahedron}};
    for (const MeshEntity& e : mesh.entities()) {
      if (dim < 1 || e.dim != dim || !(all || !e.physicals.empty())) continue;
      for (int f = 0; f < (dim == 1 ? 1 : 2); f++) {
        const ElementBlock* first = nullptr;
        forFamily(e, fams[dim - 1][f], [&](const ElementBlock& b) { first = first ? first : &b; });
        const char* name = first ? tochnogName(elementType(first->type)) : nullptr;
        if (!name) continue;
        forFamily(e, fams[dim - 1][f], [&](const ElementBlock& b) {
          const size_t m = size_t(b.nodesPerElement());
          for (size_t i = 0; i < b.size(); i++) {
            print(o, "element {} {} ", b.tags[i], name);
            for (size_t k = 0; k < m; k++) o.put(' '), o.num(b.nodes[m * i + k]);
            o.put('\n');
          }
        });
      }
    }
    o.put('\n');
    o.put(kTochnogGroups);
    tochnogSets(o, mesh, s);
  });
}

// ---------------------------------------------------------------------------- DIFF

namespace {

// Gmsh's DIFF element name and node order (DIFF node i is MSH node perm[i]; empty: the
// same), or a null name for the types Gmsh does not write (lines, prisms, pyramids).
struct DiffType {
  const char* name = nullptr;
  std::vector<int> perm;
};

DiffType diffType(const ElementType& t, const std::string& path) {
  const int n = t.numNodes;
  switch (t.family) {
    case Family::Triangle: return {n == 6 ? "ElmT6n2D" : "ElmT3n2D", {}};
    case Family::Tetrahedron:
      return {n == 10 ? "ElmT10n3D" : "ElmT4n3D",
              n == 10 ? std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 9, 8} : std::vector<int>{}};
    case Family::Quadrangle:
      if (n == 4) return {"ElmB4n2D", {0, 1, 3, 2}};
      if (n == 8) return {"ElmB8n2D", {0, 1, 3, 2, 4, 7, 5, 6}};
      if (n == 9) return {"ElmB9n2D", {0, 2, 8, 6, 1, 5, 7, 3, 4}};
      break;
    case Family::Hexahedron:
      if (n == 8) return {"ElmB8n3D", {2, 3, 7, 6, 0, 1, 5, 4}};
      if (n == 20)
        return {"ElmB20n3D",
                {2, 3, 7, 6, 0, 1, 5, 4, 9, 18, 12, 19, 14, 11, 15, 13, 8, 16, 17, 10}};
      if (n == 27)
        return {"ElmB27n3D", {6,  8,  26, 24, 0,  2,  20, 18, 7,  15, 3,  17, 5, 25,
                              23, 21, 1,  9,  11, 19, 16, 4,  12, 14, 22, 10, 13}};
      break;
    default: return {};
  }
  // Gmsh reads past its first-order node map for these (higher-order quadrangles and
  // hexahedra): there is no file of theirs to match.
  throw ScriptError(
      fmt::format("writing '{}': elements of type {} ({}) cannot be saved in DIFF "
                  "format",
                  path, t.id, t.name));
}

}  // namespace

// DIFF (Diffpack GridFE) as Gmsh's writeDIFF: each saved node with the sorted bounding
// surfaces of volumes it lies on (its "boundary indicators"), then the elements of the
// largest saved dimension with their entity as subdomain.
void writeDiff(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  if (s.binary)
    throw ScriptError(
        fmt::format("writing '{}': binary DIFF output is not implemented (as in Gmsh)", path));
  const bool all = s.saveAll || !mesh.hasPhysicals();
  const SaveSet set = io::selectForSave(mesh, all, true);
  std::map<Tag, std::set<int>> indicators;  // node -> surfaces
  std::set<int> surfaces;
  for (const MeshEntity& v : mesh.entities()) {
    if (v.dim != 3) continue;
    for (int f : v.boundary) {
      surfaces.insert(std::abs(f));
      if (const MeshEntity* face = mesh.find(2, std::abs(f)))
        for (const ElementBlock& b : face->blocks)
          for (Tag t : b.nodes)
            if (set.saved(t)) indicators[t].insert(std::abs(f));
    }
  }
  int dim = 0;
  size_t numElements = 0, maxNodes = 0;
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    dim = std::max(dim, elementType(b.type).dim);
  });
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    const ElementType& t = elementType(b.type);
    if (t.dim != dim || !diffType(t, path).name) return;
    numElements += b.size(), maxNodes = std::max(maxNodes, size_t(t.numNodes));
  });
  io::writeFile(path, [&](Out& o) {
    print(o, "\n\n Finite element mesh (GridFE):\n\n Number of space dim. =   3\n");
    print(o, " Number of elements   =  {}\n Number of nodes      =  {}\n\n", numElements,
          set.numNodes);
    print(o,
          " All elements are of the same type : dpTRUE\n Max number of nodes in an element: {} \n",
          maxNodes);
    o.put(
        " Only one subdomain               : dpFALSE\n Lattice data                     ? "
        "0\n\n\n\n");
    print(o, " {} Boundary indicators:  ", surfaces.size());
    for (int f : surfaces) print(o, " {}", f);
    o.put(
        "\n\n\n  Nodal coordinates and nodal boundary indicators,\n  the columns contain:\n"
        "   - node number\n   - coordinates\n   - no of boundary indicators that are set (ON)\n"
        "   - the boundary indicators that are set (ON) if any.\n#\n");
    io::forSavedNodes(mesh, set, [&](Tag t, const double* x) {
      const double f = s.scalingFactor;
      print(o, " {} ( {:25.16E} , {:25.16E} , {:25.16E} )", t, x[0] * f, x[1] * f, x[2] * f);
      auto it = indicators.find(t);
      print(o, " [{}] ", it == indicators.end() ? 0 : it->second.size());
      if (it != indicators.end())
        for (int f : it->second) print(o, " {} ", f);
      o.put('\n');
    });
    o.put(
        "\n\n  Element types and connectivity\n  the columns contain:\n   - element number\n"
        "   - element type\n   - subdomain number \n"
        "   - the global node numbers of the nodes in the element.\n#\n");
    int num = 0;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      const ElementType& t = elementType(b.type);
      const DiffType d = t.dim == dim ? diffType(t, path) : DiffType{};
      if (!d.name) return;
      const size_t m = size_t(t.numNodes);
      for (size_t i = 0; i < b.size(); i++) {
        print(o, "{} {} {} ", ++num, d.name, std::abs(e.tag));
        for (size_t k = 0; k < m; k++)
          o.put(' '), o.num(b.nodes[m * i + (d.perm.empty() ? k : size_t(d.perm[k]))]);
        o.put('\n');
      }
    });
    o.put('\n');
  });
}

}  // namespace geovm::mesh

// ------------------------------------------------------------------------ Gambit NEU

namespace geovm::mesh {
namespace {

// Gambit's element type and, per face of Gmsh's element (MSH face order), Gambit's face
// number, for the volume families Gmsh writes.
struct NeuType {
  unsigned type = 0;
  std::vector<std::vector<int>> faces;  // corner indices of each face
  std::vector<unsigned> gambitFace;
};

const NeuType* neuType(Family f) {
  static const NeuType tet{6, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 1, 2}}, {1, 2, 4, 3}};
  static const NeuType hex{
      4,
      {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}},
      {5, 1, 4, 2, 3, 6}};
  static const NeuType prism{
      5, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}}, {4, 5, 1, 3, 2}};
  static const NeuType pyramid{
      7, {{0, 1, 4}, {3, 0, 4}, {1, 2, 4}, {2, 3, 4}, {0, 3, 2, 1}}, {5, 2, 4, 3, 1}};
  switch (f) {
    case Family::Tetrahedron: return &tet;
    case Family::Hexahedron: return &hex;
    case Family::Prism: return &prism;
    case Family::Pyramid: return &pyramid;
    default: return nullptr;
  }
}

// Gambit's boundary condition code of a group name (upper-cased), 0 if none.
unsigned gambitBoundaryCode(std::string name) {
  static const char* const kCodes[] = {"UNSPECIFIED",
                                       "AXIS",
                                       "CONJUGATE",
                                       "CONVECTION",
                                       "CYCLIC",
                                       "DEAD",
                                       "ELEMENT_SID",
                                       "ESPECIES",
                                       "EXHAUST_FAN",
                                       "FAN",
                                       "FREE_SURFACE",
                                       "GAP",
                                       "INFLOW",
                                       "INLET",
                                       "INLET_VENT",
                                       "INTAKE_FAN",
                                       "INTERFACE",
                                       "INTERIOR",
                                       "INTERNAL",
                                       "LIVE",
                                       "MASS_FLOW_INLET",
                                       "MELT",
                                       "MELT_INTERFACE",
                                       "MOVING_BOUNDARY",
                                       "NODE",
                                       "OUTFLOW",
                                       "OUTLET",
                                       "OUTLET_VENT",
                                       "PERIODIC",
                                       "PLOT",
                                       "POROUS",
                                       "POROUS_JUMP",
                                       "PRESSURE",
                                       "PRESSURE_FAR_FIELD",
                                       "PRESSURE_INFLOW",
                                       "PRESSURE_INLET",
                                       "PRESSURE_OUTFLOW",
                                       "PRESSURE_OUTLET",
                                       "RADIATION",
                                       "RADIATOR",
                                       "RECIRCULATION_INLET",
                                       "RECIRCULATION_OUTLET",
                                       "SLIP",
                                       "SREACTION",
                                       "SURFACE",
                                       "SYMMETRY",
                                       "TRACTION",
                                       "TRAJECTORY",
                                       "VELOCITY",
                                       "VELOCITY_INLET",
                                       "VENT",
                                       "WALL",
                                       "SPRING"};
  for (char& c : name) c = char(std::toupper((unsigned char)c));
  for (unsigned i = 0; i < std::size(kCodes); i++)
    if (name == kCodes[i]) return i;
  return 0;
}

using FacePair = std::pair<unsigned, unsigned>;  // (volume element, Gambit face)

// The boundary faces of the saved volume elements, by surface element: for each
// element with 3 or more nodes on surface elements, each face whose corners all lie
// on exactly one common surface element (Gmsh's search, in its order).
std::unordered_map<unsigned, std::vector<FacePair>> neuFaces(const Mesh& mesh,
                                                             const std::vector<char>& saved) {
  std::unordered_map<unsigned, std::vector<unsigned>> byNode;  // node -> surface elements
  for (const MeshEntity& e : mesh.entities())
    if (e.dim == 2)
      for (Family fam : {Family::Triangle, Family::Quadrangle})
        forFamily(e, fam, [&](const ElementBlock& b) {
          const size_t m = size_t(b.nodesPerElement());
          for (size_t i = 0; i < b.size(); i++)
            for (size_t k = 0; k < m; k++)
              byNode[unsigned(b.nodes[m * i + k])].push_back(unsigned(b.tags[i]));
        });
  for (auto& [node, elems] : byNode) std::sort(elems.begin(), elems.end());
  std::unordered_map<unsigned, std::vector<FacePair>> faces;
  const auto& ents = mesh.entities();
  for (size_t i = 0; i < ents.size(); i++) {
    if (ents[i].dim != 3 || !saved[i]) continue;
    for (Family fam : kGmshFamilyOrder)
      forFamily(ents[i], fam, [&](const ElementBlock& b) {
        const NeuType* t = neuType(fam);
        if (!t) return;
        const size_t m = size_t(b.nodesPerElement());
        for (size_t j = 0; j < b.size(); j++) {
          const Tag* nodes = &b.nodes[m * j];
          size_t onSurface = 0;
          for (size_t k = 0; k < m; k++) onSurface += byNode.count(unsigned(nodes[k]));
          if (onSurface < 3) continue;
          for (size_t f = 0; f < t->faces.size(); f++) {
            std::vector<unsigned> common = byNode[unsigned(nodes[t->faces[f][0]])];
            for (size_t c = 1; c < t->faces[f].size() && !common.empty(); c++) {
              const std::vector<unsigned>& other = byNode[unsigned(nodes[t->faces[f][c]])];
              std::vector<unsigned> both;
              std::set_intersection(common.begin(), common.end(), other.begin(), other.end(),
                                    std::back_inserter(both));
              common = std::move(both);
            }
            if (common.size() == 1)
              faces[common[0]].emplace_back(unsigned(b.tags[j]), t->gambitFace[f]);
          }
        }
      });
  }
  return faces;
}

}  // namespace

// Gambit neutral file as Gmsh's writeNEU: the saved nodes, the volume elements numbered
// from the lowest grouped one, one element group per physical volume and one boundary
// condition set per physical surface (the volume elements' faces on it, with Gambit's
// face numbers). Gmsh's iteration orders (hash maps, std::sort of the faces) are
// reproduced with the same containers. The date line is the time of writing. Without
// physical volumes Gmsh warns and leaves the file empty: so does this writer.
void writeNeu(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const auto& ents = mesh.entities();
  std::vector<char> saved(ents.size(), 0);
  unsigned numElements = 0, lowest = unsigned(std::numeric_limits<int>::max());
  std::unordered_map<unsigned, std::vector<unsigned>> groups;
  std::unordered_map<Tag, unsigned> gambitType;
  for (size_t i = 0; i < ents.size(); i++) {
    const MeshEntity& e = ents[i];
    if (e.dim != 3 || !(s.saveAll || !e.physicals.empty())) continue;
    saved[i] = 1;
    for (Family fam : kGmshFamilyOrder)
      forFamily(e, fam, [&](const ElementBlock& b) {
        if (!neuType(fam)) return;
        numElements += unsigned(b.size());
        for (Tag t : b.tags) gambitType[t] = neuType(fam)->type;
      });
    for (int p : e.physicals)
      for (Family fam : kGmshFamilyOrder)
        forFamily(e, fam, [&](const ElementBlock& b) {
          for (Tag t : b.tags) {
            groups[unsigned(p)].push_back(unsigned(t));
            if (unsigned(t) < lowest) lowest = unsigned(t) - 1;
          }
        });
  }
  if (lowest == unsigned(std::numeric_limits<int>::max())) {  // "No 3d-physicals"
    io::writeFile(path, [](Out&) {});
    return;
  }
  const SaveSet set = io::selectForSave(mesh, s.saveAll, true);
  const std::unordered_map<unsigned, std::vector<FacePair>> faces = neuFaces(mesh, saved);
  std::unordered_map<unsigned, std::vector<FacePair>> conditions;
  int maxPhysical = 0;
  for (const MeshEntity& e : ents) {
    if (e.dim != 2) continue;
    for (int p : e.physicals) {
      maxPhysical = std::max(maxPhysical, p);
      for (Family fam : {Family::Triangle, Family::Quadrangle})
        forFamily(e, fam, [&](const ElementBlock& b) {
          for (Tag t : b.tags)
            if (auto it = faces.find(unsigned(t)); it != faces.end())
              for (const FacePair& f : it->second) conditions[unsigned(p)].push_back(f);
        });
    }
  }
  const int dim = modelDim(mesh);
  io::writeFile(path, [&](Out& o) {
    const std::time_t now = std::time(nullptr);
    print(o,
          "        CONTROL INFO 2.0.0\n** GAMBIT NEUTRAL FILE\nGmsh mesh in GAMBIT neutral file "
          "format\nPROGRAM:                Gambit     VERSION:  2.0.0\n");
    o.put(std::ctime(&now));
    print(o, "     NUMNP     NELEM     NGRPS    NBSETS     NDFCD     NDFVL\n");
    print(o, " {:9} {:9} {:9} {:9} {:9} {:9}\nENDOFSECTION\n   NODAL COORDINATES 2.0.0\n",
          set.numNodes, numElements, groups.size(), conditions.size(), dim, dim);
    io::forSavedNodes(mesh, set, [&](Tag t, const double* x) {
      const double f = s.scalingFactor;
      print(o, "{:10}{:20.11e}{:20.11e}{:20.11e}\n", t, x[0] * f, x[1] * f, x[2] * f);
    });
    o.put("ENDOFSECTION\n      ELEMENTS/CELLS 2.0.0\n");
    for (size_t i = 0; i < ents.size(); i++) {
      if (!saved[i]) continue;
      const int physical = ents[i].physicals.empty() ? 0 : ents[i].physicals[0];
      for (Family fam : kGmshFamilyOrder)
        forFamily(ents[i], fam, [&](const ElementBlock& b) {
          if (!neuType(fam)) return;
          const size_t m = size_t(b.nodesPerElement());
          const std::span<const int> perm =
              physical < 0 ? reversePermutation(b.type) : std::span<const int>{};
          for (size_t j = 0; j < b.size(); j++) {
            print(o, "{:8} {:2} {:2} ", unsigned(b.tags[j]) - lowest, neuType(fam)->type, m);
            for (size_t k = 0; k < m; k++)
              print(o, "{:8}", b.nodes[m * j + (perm.empty() ? k : size_t(perm[k]))]);
            o.put('\n');
          }
        });
    }
    o.put("ENDOFSECTION\n");
    for (const auto& [tag, elems] : groups) {
      print(o,
            "       ELEMENT GROUP 2.0.0\nGROUP: {:10} ELEMENTS: {:10} MATERIAL:          0 "
            "NFLAGS: {:10}\n",
            int(tag), elems.size(), 1);
      auto name = mesh.physicalNames().find({3, int(tag)});
      print(o, "{:>32}\n       0",
            name != mesh.physicalNames().end() ? name->second
                                               : fmt::format("Material group {}", int(tag)));
      for (size_t i = 0; i < elems.size(); i++) {
        if (i % 10 == 0) o.put('\n');
        print(o, "{:8}", int(elems[i] - lowest));
      }
      o.put("\nENDOFSECTION\n");
    }
    for (int p = 1; p <= maxPhysical; p++) {
      auto it = conditions.find(unsigned(p));
      if (it != conditions.end()) {
        auto name = mesh.physicalNames().find({2, p});
        const std::string region =
            name != mesh.physicalNames().end() ? name->second : fmt::format("PhysicalSurface{}", p);
        print(o, "       BOUNDARY CONDITIONS 2.0.0\n{:>32}{:8}{:8}{:8}{:8}\n", region, 1,
              it->second.size(), 0, gambitBoundaryCode(region));
        std::vector<FacePair> list = it->second;
        std::sort(list.begin(), list.end(),
                  [](const FacePair& a, const FacePair& b) { return a.first < b.first; });
        for (const FacePair& f : list)
          print(o, "{:10} {:5} {:5}\n", int(f.first - lowest),
                gambitType.count(f.first) ? gambitType.at(f.first) : 0u, f.second);
      }
      o.put("ENDOFSECTION\n");
    }
  });
}

}  // namespace geovm::mesh
