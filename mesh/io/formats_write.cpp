// Writers for the formats solvers read: VTK legacy (ASCII and binary), STL (ASCII and
// binary), Medit .mesh, Abaqus .inp, Nastran .bdf, SU2 and I-DEAS UNV. They follow
// Gmsh's rule for physical groups (see io_common.h) and number nodes densely.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>

#include "mesh/element_types.h"
#include "mesh/io/io_common.h"

namespace geovm::mesh {
namespace {

using io::forSavedBlocks;
using io::forSavedNodes;
using io::Out;
using io::SaveSet;
using io::solverGroupName;

// INP: PhysicalPoint, PhysicalLine, ...; UNV and SU2 call points' groups PhysicalLine too.
constexpr const char* kInpKinds[4] = {"Point", "Line", "Surface", "Volume"};
constexpr const char* kUnvKinds[4] = {"Line", "Line", "Surface", "Volume"};

[[noreturn]] void unsupported(const char* format, int type) {
  throw ScriptError(fmt::format("elements of type {} ({}) cannot be saved in {} format", type,
                                elementType(type).name, format));
}

// The reference written with an element (Mesh.SaveElementTagType): its entity's tag, or
// its first physical group (0 if none).
int elementRef(const MeshEntity& e, const WriteSettings& s) {
  if (s.saveElementTagType == 2) return e.physicals.empty() ? 0 : std::abs(e.physicals[0]);
  return e.tag;
}

// A node's entity tag (Medit's vertex reference), by node tag.
std::vector<int> nodeEntityTags(const Mesh& mesh) {
  std::vector<int> ref(mesh.maxNodeTag() + 1, 0);
  for (const MeshEntity& e : mesh.entities())
    for (Tag t : e.nodeTags) ref[t] = e.tag;
  return ref;
}

// "%<width>.<prec>g"
void padded(Out& o, double v, int width, int prec) {
  char tmp[40];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, prec);
  for (int i = int(r.ptr - tmp); i < width; i++) o.put(' ');
  o.raw(tmp, size_t(r.ptr - tmp));
}

std::string baseName(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  return b.substr(0, b.find_last_of('.'));
}

// ---------------------------------------------------------------------------- VTK

struct VtkType {
  int gmsh, vtk;
  std::vector<int> perm;  // vtk node i = gmsh node perm[i] (empty: same order)
};

const VtkType* vtkType(int gmshType) {
  static const std::vector<VtkType> table = {
      {15, 1, {}},
      {1, 3, {}},
      {2, 5, {}},
      {3, 9, {}},
      {4, 10, {}},
      {5, 12, {}},
      {6, 13, {0, 2, 1, 3, 5, 4}},  // VTK's first triangle faces away from the second
      {7, 14, {}},
      {8, 21, {}},
      {9, 22, {}},
      {16, 23, {}},
      {10, 28, {}},
      {11, 24, {0, 1, 2, 3, 4, 5, 6, 7, 9, 8}},
      {17, 25, {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 16, 18, 19, 17, 10, 12, 14, 15}},
      {12, 29, {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
                19, 17, 10, 12, 14, 15, 22, 23, 21, 24, 20, 25, 26}},
      // quadratic prisms keep Gmsh's corner order (as Gmsh and meshio write them): VTK
      // 9.1's vtkCellValidator wants it (its vtkIntegrateAttributes the linear one's)
      {18, 26, {0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11}},
      {13, 32, {0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11, 15, 17, 16}},
      {19, 27, {0, 1, 2, 3, 4, 5, 8, 10, 6, 7, 9, 11, 12}},
  };
  for (const VtkType& t : table)
    if (t.gmsh == gmshType) return &t;
  return nullptr;
}

template <class T>
T bigEndian(T v) {
  if constexpr (std::endian::native == std::endian::little) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof v);
  }
  return v;
}

}  // namespace

void writeVtk(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  size_t cells = 0, size = 0;
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    if (!vtkType(b.type)) unsupported("VTK", b.type);
    cells += b.size();
    size += b.size() * size_t(1 + b.nodesPerElement());
  });
  io::writeFile(path, [&](Out& o) {
    o.put("# vtk DataFile Version 2.0\n");
    o.put((s.modelName.empty() ? baseName(path) : s.modelName) + ", Created by geovm\n");
    o.put(s.binary ? "BINARY\n" : "ASCII\n");
    o.put("DATASET UNSTRUCTURED_GRID\n");
    o.put(fmt::format("POINTS {} double\n", set.numNodes));
    forSavedNodes(mesh, set, [&](size_t, const double* x) {
      for (int c = 0; c < 3; c++) {
        if (s.binary)
          o.bin(bigEndian(x[c] * s.scalingFactor));
        else {
          if (c) o.put(' ');
          o.real(x[c] * s.scalingFactor);
        }
      }
      if (!s.binary) o.put('\n');
      o.check();
    });
    o.put(fmt::format("{}CELLS {} {}\n", s.binary ? "\n" : "\n", cells, size));
    forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
      const VtkType* vt = vtkType(b.type);
      const int n = b.nodesPerElement();
      for (size_t k = 0; k < b.size(); k++) {
        if (s.binary)
          o.bin(bigEndian(int32_t(n)));
        else
          o.num(n);
        for (int c = 0; c < n; c++) {
          Tag t = b.nodes[k * size_t(n) + size_t(vt->perm.empty() ? c : vt->perm[size_t(c)])];
          int32_t idx = int32_t(set.dense[t] - 1);
          if (s.binary)
            o.bin(bigEndian(idx));
          else {
            o.put(' ');
            o.num(idx);
          }
        }
        if (!s.binary) o.put('\n');
        o.check();
      }
    });
    // cell types, then (as Gmsh, when some saved entity is in a physical group) each
    // cell's first physical group, signed, or -1, as CELL_DATA CellEntityIds
    bool groups = false;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock&) {
      groups |= !e.physicals.empty();
    });
    for (int pass = 0; pass < (groups ? 2 : 1); pass++) {
      if (pass == 0)
        o.put(fmt::format("\nCELL_TYPES {}\n", cells));
      else
        o.put(fmt::format("\nCELL_DATA {}\nSCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n",
                          cells));
      forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
        int ref = e.physicals.empty() ? -1 : e.physicals[0];
        int32_t v = pass == 0 ? vtkType(b.type)->vtk : int32_t(ref);
        for (size_t k = 0; k < b.size(); k++) {
          if (s.binary)
            o.bin(bigEndian(v));
          else {
            o.num(v);
            o.put('\n');
          }
        }
        o.check();
      });
    }
    // Gmsh ends binary files right after the data, which meshio refuses: end with a newline.
    if (s.binary) o.put('\n');
  });
}

// ---------------------------------------------------------------------------- STL

namespace {

// The triangles (corner nodes) of a surface block: quadrangles are split in two.
template <class Fn>
void stlTriangles(const ElementBlock& b, Fn&& fn) {
  const ElementType& et = elementType(b.type);
  const size_t n = size_t(et.numNodes);
  for (size_t k = 0; k < b.size(); k++) {
    const Tag* v = &b.nodes[k * n];
    if (et.family == Family::Triangle)
      fn(v[0], v[1], v[2]);
    else if (et.family == Family::Quadrangle) {
      fn(v[0], v[1], v[2]);
      fn(v[0], v[2], v[3]);
    }
  }
}

void normalOf(const double* a, const double* b, const double* c, double n[3]) {
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
    for (int i = 0; i < 3; i++) n[i] /= l;
}

}  // namespace

void writeStl(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  NodeIndex idx(mesh);
  const double f = s.scalingFactor;
  // solids: one per surface entity, or a single one
  std::vector<std::vector<const ElementBlock*>> solids;
  std::vector<std::string> names;
  int last = -1;
  forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
    if (e.dim != 2) return;
    if (solids.empty() || (s.stlOneSolidPerSurface && e.tag != last)) {
      solids.emplace_back();
      std::string name = "Created by geovm";
      if (s.stlOneSolidPerSurface) {
        name = fmt::format("Surface {}", e.tag);
        for (int p : e.physicals) {
          auto it = mesh.physicalNames().find({2, std::abs(p)});
          if (it != mesh.physicalNames().end()) {
            name = it->second;
            break;
          }
        }
      }
      names.push_back(name);
    }
    solids.back().push_back(&b);
    last = e.tag;
  });
  io::writeFile(path, [&](Out& o) {
    if (s.binary) {
      char header[80] = {};
      std::snprintf(header, sizeof header, "Created by geovm");
      o.raw(header, 80);
      uint32_t n = 0;
      for (auto& sol : solids)
        for (auto* b : sol) stlTriangles(*b, [&](Tag, Tag, Tag) { n++; });
      o.bin(n);
    }
    for (size_t i = 0; i < solids.size(); i++) {
      if (!s.binary) o.put(fmt::format("solid {}\n", names[i]));
      for (const ElementBlock* b : solids[i])
        stlTriangles(*b, [&](Tag a, Tag bb, Tag c) {
          const double* p[3] = {idx.xyz(a), idx.xyz(bb), idx.xyz(c)};
          double n[3];
          normalOf(p[0], p[1], p[2], n);
          if (s.binary) {
            float rec[12] = {float(n[0]), float(n[1]), float(n[2])};
            for (int v = 0; v < 3; v++)
              for (int d = 0; d < 3; d++) rec[3 + 3 * v + d] = float(p[v][d] * f);
            o.raw(rec, sizeof rec);
            o.bin<uint16_t>(0);
            return;
          }
          o.put("facet normal ");
          for (int d = 0; d < 3; d++) {
            if (d) o.put(' ');
            o.real(n[d]);
          }
          o.put("\n  outer loop\n");
          for (int v = 0; v < 3; v++) {
            o.put("    vertex");
            for (int d = 0; d < 3; d++) {
              o.put(' ');
              o.real(p[v][d] * f);
            }
            o.put('\n');
          }
          o.put("  endloop\nendfacet\n");
          o.check();
        });
      if (!s.binary) o.put(fmt::format("endsolid {}\n", names[i]));
    }
  });
}

// -------------------------------------------------------------------------- Medit

namespace {

// Medit's sections, in file order, with the element type each holds and its node order
// (second order elements with all their nodes, as Gmsh writes them: P2 sections; the
// 10-node tetrahedron's last two edges swapped).
struct MeditSection {
  int type;
  const char* name;
  std::vector<int> perm;  // Medit node i = Gmsh node perm[i] (empty: same order)
};
const std::vector<MeditSection>& meditSections() {
  static const std::vector<MeditSection> table = {
      {1, "Edges", {}},          {8, "EdgesP2", {}},
      {2, "Triangles", {}},      {9, "TrianglesP2", {}},
      {3, "Quadrilaterals", {}}, {10, "QuadrilateralsQ2", {}},
      {4, "Tetrahedra", {}},     {11, "TetrahedraP2", {0, 1, 2, 3, 4, 5, 6, 7, 9, 8}},
      {5, "Hexahedra", {}},      {6, "Prisms", {}},
      {7, "Pyramids", {}}};
  return table;
}

}  // namespace

void writeMedit(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    const auto& t = meditSections();
    if (b.type != 15 &&
        std::none_of(t.begin(), t.end(), [&](const MeditSection& m) { return m.type == b.type; }))
      unsupported("Medit", b.type);
  });
  io::writeFile(path, [&](Out& o) {
    o.put(" MeshVersionFormatted 2\n Dimension\n 3\n");
    o.put(fmt::format(" Vertices\n {}\n", set.numNodes));
    std::vector<int> ref = nodeEntityTags(mesh);
    for (const MeshEntity& e : mesh.entities())
      for (size_t k = 0; k < e.numNodes(); k++) {
        if (!set.saved(e.nodeTags[k])) continue;
        for (int c = 0; c < 3; c++) {
          o.put(' ');
          padded(o, e.xyz[3 * k + c] * s.scalingFactor, c ? 25 : 20, 14);
        }
        o.put(fmt::format(" {:6}\n", ref[e.nodeTags[k]]));
        o.check();
      }
    for (const MeditSection& sec : meditSections()) {
      size_t n = 0;
      forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
        n += b.type == sec.type ? b.size() : 0;
      });
      if (!n) continue;
      o.put(fmt::format(" {}\n {}\n", sec.name, n));
      forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
        if (b.type != sec.type) return;
        const size_t nn = size_t(b.nodesPerElement());
        for (size_t k = 0; k < b.size(); k++) {
          for (size_t c = 0; c < nn; c++) {
            o.put(' ');
            o.num(set.dense[b.nodes[k * nn + (sec.perm.empty() ? c : size_t(sec.perm[c]))]]);
          }
          o.put(' ');
          o.num(elementRef(e, s));
          o.put('\n');
          o.check();
        }
      });
    }
    o.put(" End\n");
  });
}

// -------------------------------------------------------------------------- Abaqus

namespace {

// Abaqus element types and node orders (Gmsh's): a 3-node line has its middle node
// second, quadratic solids number their edge nodes Abaqus's way (as VTK's, except the
// face nodes of C3D27); linear prisms keep Gmsh's order.
struct InpType {
  int gmsh;
  const char* name;
  std::vector<int> perm;  // Abaqus node i = Gmsh node perm[i] (empty: same order)
};

const InpType* inpType(int type) {
  static const std::vector<InpType> table = {
      {1, "T3D2", {}},
      {8, "T3D3", {0, 2, 1}},
      {2, "CPS3", {}},
      {9, "CPS6", {}},
      {3, "CPS4", {}},
      {16, "CPS8", {}},
      {10, "M3D9", {}},
      {4, "C3D4", {}},
      {11, "C3D10", {0, 1, 2, 3, 4, 5, 6, 7, 9, 8}},
      {5, "C3D8", {}},
      {17, "C3D20", {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 16, 18, 19, 17, 10, 12, 14, 15}},
      {12, "C3D27", {0,  1,  2,  3,  4,  5,  6,  7,  8,  11, 13, 9,  16, 18,
                     19, 17, 10, 12, 14, 15, 26, 20, 25, 21, 23, 24, 22}},
      {6, "C3D6", {}},
      {18, "C3D15", {0, 1, 2, 3, 4, 5, 6, 9, 7, 12, 14, 13, 8, 10, 11}},
      {7, "C3D5", {}},
  };
  for (const InpType& t : table)
    if (t.gmsh == type) return &t;
  return nullptr;
}

const char* dimName(int dim) {
  static const char* n[] = {"Point", "Line", "Surface", "Volume"};
  return n[dim];
}

// Writes ids as lines of at most 10, each id followed by ", ".
void idLines(Out& o, const std::vector<size_t>& ids) {
  for (size_t i = 0; i < ids.size(); i++) {
    o.num(ids[i]);
    o.put(", ");
    if ((i + 1) % 10 == 0 || i + 1 == ids.size()) o.put('\n');
  }
}

}  // namespace

void writeInp(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    if (b.type != 15 && !inpType(b.type)) unsupported("INP", b.type);
  });
  io::writeFile(path, [&](Out& o) {
    o.put(fmt::format("*Heading\n {}\n*NODE\n", path));
    forSavedNodes(mesh, set, [&](size_t r, const double* x) {
      o.num(r);
      for (int c = 0; c < 3; c++) {
        o.put(", ");
        o.real(x[c] * s.scalingFactor, 14);
      }
      o.put('\n');
      o.check();
    });
    o.put("******* E L E M E N T S *************\n");
    std::map<std::pair<int, int>, std::vector<size_t>> groups;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      if (b.type == 15) return;  // point elements have no Abaqus type
      const InpType* it = inpType(b.type);
      const int n = b.nodesPerElement();
      o.put(fmt::format("*ELEMENT, type={}, ELSET={}{}\n", it->name, dimName(e.dim), e.tag));
      for (size_t k = 0; k < b.size(); k++) {
        size_t id = b.tags[k];
        for (int p : e.physicals) groups[{e.dim, std::abs(p)}].push_back(id);
        o.num(id);
        o.put(", ");
        for (int c = 0; c < n; c++) {
          size_t src = size_t(it->perm.empty() ? c : it->perm[size_t(c)]);
          o.num(b.nodes[k * size_t(n) + src]);
          if (c == n - 1) break;
          o.put(", ");
          if (c && (c + 2) % 16 == 0) o.put('\n');  // Abaqus reads at most 16 entries a line
        }
        o.put('\n');
        o.check();
      }
    });
    for (auto& [key, ids] : groups) {
      o.put(fmt::format("*ELSET,ELSET={}\n",
                        solverGroupName(mesh, key.first, key.second, kInpKinds)));
      idLines(o, ids);
    }
    if (s.saveGroupsOfNodes) {
      for (const PhysicalGroup& g : mesh.physicalGroups()) {
        std::vector<size_t> ids;
        for (int t : g.entities)
          if (const MeshEntity* e = mesh.find(g.dim, std::abs(t)))
            for (const ElementBlock& b : e->blocks)
              for (Tag n : b.nodes)
                if (set.saved(n)) ids.push_back(n);
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        o.put(fmt::format("*NSET,NSET={}\n", solverGroupName(mesh, g.dim, g.tag, kInpKinds)));
        idLines(o, ids);
      }
    }
  });
}

// ------------------------------------------------------------------------- Nastran

namespace {

struct BdfType {
  int gmsh;
  const char* card;
  std::vector<int> perm;  // Nastran node i = Gmsh node perm[i] (empty: same order)
};

const BdfType* bdfType(int type) {
  static const std::vector<BdfType> table = {
      {1, "CBAR", {}},
      {2, "CTRIA3", {}},
      {9, "CTRIA6", {}},
      {3, "CQUAD4", {}},
      {16, "CQUAD8", {}},
      {10, "CQUAD9", {}},
      {4, "CTETRA", {}},
      {11, "CTETRA", {0, 1, 2, 3, 4, 5, 6, 7, 9, 8}},
      {5, "CHEXA", {}},
      {17, "CHEXA", {0, 1, 2, 3, 4, 5, 6, 7, 8, 11, 13, 9, 10, 12, 14, 15, 16, 18, 19, 17}},
      {6, "CPENTA", {}},
      {18, "CPENTA", {0, 1, 2, 3, 4, 5, 6, 9, 7, 8, 10, 11, 12, 14, 13}},
      {7, "CPYRAM", {}}};
  for (const BdfType& t : table)
    if (t.gmsh == type) return &t;
  return nullptr;
}

// A real in 8 characters, Gmsh's way: "%f" or "%.2E" / "%.1E" by magnitude, cut to 8.
std::string bdfReal(double v) {
  std::string s;
  if (v >= 1e6 || (v >= 0 && v < 1e-3))
    s = fmt::format("{:.2E}", v);
  else if (v >= 1e-3 || v >= -1e6)
    s = (v < 0 && v >= -1e-3) ? fmt::format("{:.1E}", v) : fmt::format("{:f}", v);
  else
    s = fmt::format("{:.1E}", v);
  return s.substr(0, 8);
}

// A card: the name and fields, 8 data fields per line; continuation lines are marked
// "+E<id>" in the small and free field formats and left blank in the large one.
void bdfCard(Out& o, const char* name, const std::vector<std::string>& fields, int format,
             size_t id) {
  const bool free = format == 0;
  auto field = [&](const std::string& f) {
    if (free) {
      o.put(',');
      o.put(f);
      return;
    }
    o.put(f);
    for (size_t i = f.size(); i < 8; i++) o.put(' ');
  };
  const std::string mark = fmt::format("+E{}", id);
  if (free)
    o.put(name);
  else
    field(name);
  for (size_t i = 0; i < fields.size(); i++) {
    if (i > 0 && i % 8 == 0) {
      if (format != 2) field(mark);
      o.put('\n');
      if (free)
        o.put(mark);
      else
        field(format == 2 ? "" : mark);
    }
    field(fields[i]);
  }
  o.put('\n');
}

}  // namespace

void writeBdf(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  const int format = s.bdfFieldFormat;
  if (format < 0 || format > 2)
    throw ScriptError(fmt::format("wrong Mesh.BdfFieldFormat {}", format));
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    if (b.type != 15 && !bdfType(b.type)) unsupported("BDF", b.type);
  });
  io::writeFile(path, [&](Out& o) {
    o.put("$ Created by geovm\n");
    const double f = s.scalingFactor;
    forSavedNodes(mesh, set, [&](size_t r, const double* x) {
      if (format == 0)
        o.put(fmt::format("GRID,{},0,{},{},{}\n", r, bdfReal(x[0] * f), bdfReal(x[1] * f),
                          bdfReal(x[2] * f)));
      else if (format == 1)
        o.put(fmt::format("GRID    {:<8}{:<8}{:<8}{:<8}{:<8}\n", r, 0, bdfReal(x[0] * f),
                          bdfReal(x[1] * f), bdfReal(x[2] * f)));
      else
        o.put(fmt::format("GRID*   {:<16}{:<16}{:<16}{:<16}\n*       {:<16}\n", r, 0,
                          fmt::format("{:.9G}", x[0] * f), fmt::format("{:.9G}", x[1] * f),
                          fmt::format("{:.9G}", x[2] * f)));
      o.check();
    });
    std::vector<std::string> fl;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      if (b.type == 15) return;
      const BdfType* bt = bdfType(b.type);
      const int n = b.nodesPerElement();
      for (size_t k = 0; k < b.size(); k++) {
        size_t id = b.tags[k];
        fl = {fmt::format("{}", id), fmt::format("{}", elementRef(e, s))};
        for (int c = 0; c < n; c++) {
          size_t src = size_t(bt->perm.empty() ? c : bt->perm[size_t(c)]);
          fl.push_back(fmt::format("{}", b.nodes[k * size_t(n) + src]));
        }
        if (b.type == 1) fl.insert(fl.end(), {"0.", "0.", "0."});  // CBAR orientation, as Gmsh
        bdfCard(o, bt->card, fl, format, id);
        o.check();
      }
    });
    o.put("ENDDATA\n");
  });
}

// ----------------------------------------------------------------------------- SU2

// SU2: the elements of the model's dimension (VTK's types and node orders, indices from
// 0), the nodes, and one marker per physical group of the dimension below (as Gmsh:
// no NMARK line when there is none).
void writeSu2(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  int dim = 0;
  for (const MeshEntity& e : mesh.entities()) dim = std::max(dim, e.dim);
  if (dim < 2)
    throw ScriptError(fmt::format("SU2 mesh output valid only for 2D or 3D models (not {}D)", dim));
  auto su2Type = [](int type) {
    const VtkType* v = vtkType(type);
    if (!v || elementType(type).order != 1 || type == 15) unsupported("SU2", type);
    return v;
  };
  // one element: VTK type, node indices, and its number when `id` >= 0
  auto element = [&](Out& o, const ElementBlock& b, size_t k, long id) {
    const VtkType* vt = su2Type(b.type);
    const size_t n = size_t(b.nodesPerElement());
    o.num(vt->vtk);
    for (size_t c = 0; c < n; c++) {
      o.put(' ');
      o.num(set.dense[b.nodes[k * n + (vt->perm.empty() ? c : size_t(vt->perm[c]))]] - 1);
    }
    o.put(' ');
    if (id >= 0) o.num(id);
    o.put('\n');
    o.check();
  };
  io::writeFile(path, [&](Out& o) {
    size_t nelem = 0;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      if (e.dim == dim) nelem += b.size(), su2Type(b.type);
    });
    o.put(fmt::format("NDIME= {}\nNELEM= {}\n", dim, nelem));
    long id = 0;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      if (e.dim == dim)
        for (size_t k = 0; k < b.size(); k++) element(o, b, k, id++);
    });
    o.put(fmt::format("NPOIN= {}\n", set.numNodes));
    forSavedNodes(mesh, set, [&](Tag t, const double* x) {
      for (int c = 0; c < dim; c++) {
        o.real(x[c] * s.scalingFactor);
        o.put(' ');
      }
      o.num(set.dense[t] - 1);
      o.put('\n');
      o.check();
    });
    std::vector<std::pair<const PhysicalGroup*, size_t>> markers;  // non-empty groups
    const std::vector<PhysicalGroup> groups = mesh.physicalGroups();
    for (const PhysicalGroup& g : groups) {
      if (g.dim != dim - 1) continue;
      size_t n = 0;
      for (int t : g.entities)
        if (const MeshEntity* e = mesh.find(g.dim, std::abs(t))) n += e->numElements();
      if (n) markers.emplace_back(&g, n);
    }
    if (markers.empty()) return;
    o.put(fmt::format("NMARK= {}\n", markers.size()));
    for (auto [g, n] : markers) {
      o.put(fmt::format("MARKER_TAG= {}\nMARKER_ELEMS= {}\n",
                        solverGroupName(mesh, g->dim, g->tag, kUnvKinds), n));
      for (int t : g->entities)
        if (const MeshEntity* e = mesh.find(g->dim, std::abs(t)))
          for (Family fam : kGmshFamilyOrder)
            for (const ElementBlock& b : e->blocks)
              if (elementType(b.type).family == fam)
                for (size_t k = 0; k < b.size(); k++) element(o, b, k, -1);
    }
  });
}

// ----------------------------------------------------------------------------- UNV

namespace {

struct UnvType {
  int gmsh, fe;
  std::vector<int> perm;
};

const UnvType* unvType(int type) {
  static const std::vector<UnvType> table = {
      {1, 21, {}},
      {8, 24, {0, 2, 1}},
      {2, 91, {}},
      {9, 92, {0, 3, 1, 4, 2, 5}},
      {3, 94, {}},
      {16, 95, {0, 4, 1, 5, 2, 6, 3, 7}},
      {4, 111, {}},
      {11, 118, {0, 4, 1, 5, 2, 6, 7, 9, 8, 3}},
      {5, 115, {}},
      {17, 116, {0, 8, 1, 11, 2, 13, 3, 9, 10, 12, 14, 15, 4, 16, 5, 18, 6, 19, 7, 17}},
      {6, 112, {}},
      {18, 113, {0, 6, 1, 9, 2, 7, 8, 10, 11, 3, 12, 4, 14, 5, 13}}};
  for (const UnvType& t : table)
    if (t.gmsh == type) return &t;
  return nullptr;
}

// A Fortran D25.16 field.
void unvReal(Out& o, double v) {
  std::string s = fmt::format("{:25.16E}", v);
  auto e = s.find('E');
  if (e != std::string::npos) s[e] = 'D';
  o.put(s);
}

}  // namespace

void writeUnv(const Mesh& mesh, const std::string& path, const WriteSettings& s) {
  SaveSet set = io::selectForSave(mesh, s.saveAll);
  forSavedBlocks(mesh, set, [&](const MeshEntity&, const ElementBlock& b) {
    if (b.type != 15 && !unvType(b.type)) unsupported("UNV", b.type);
  });
  io::writeFile(path, [&](Out& o) {
    o.put("    -1\n  2411\n");
    forSavedNodes(mesh, set, [&](size_t r, const double* x) {
      o.put(fmt::format("{:10}{:10}{:10}{:10}\n", r, 1, 1, 11));
      for (int c = 0; c < 3; c++) unvReal(o, x[c] * s.scalingFactor);
      o.put('\n');
      o.check();
    });
    o.put("    -1\n    -1\n  2412\n");
    std::map<std::pair<int, int>, std::vector<size_t>> groups;
    forSavedBlocks(mesh, set, [&](const MeshEntity& e, const ElementBlock& b) {
      if (b.type == 15) return;
      const UnvType* u = unvType(b.type);
      const int n = b.nodesPerElement();
      for (size_t k = 0; k < b.size(); k++) {
        size_t id = b.tags[k];
        for (int p : e.physicals) groups[{e.dim, std::abs(p)}].push_back(id);
        o.put(fmt::format("{:10}{:10}{:10}{:10}{:10}{:10}\n", id, u->fe, e.tag, 0, 7, n));
        if (u->fe == 21 || u->fe == 24) o.put(fmt::format("{:10}{:10}{:10}\n", 0, 0, 0));
        for (int c = 0; c < n; c++) {
          size_t src = size_t(u->perm.empty() ? c : u->perm[size_t(c)]);
          o.put(fmt::format("{:10}", b.nodes[k * size_t(n) + src]));
          if (c % 8 == 7 || c == n - 1) o.put('\n');
        }
        o.check();
      }
    });
    o.put("    -1\n");
    if (groups.empty()) return;
    o.put("    -1\n  2477\n");
    for (auto& [key, ids] : groups) {
      o.put(fmt::format("{:10}{:10}{:10}{:10}{:10}{:10}{:10}{:10}\n", key.second, 0, 0, 0, 0, 0, 0,
                        ids.size()));
      o.put(solverGroupName(mesh, key.first, key.second, kUnvKinds) + "\n");
      for (size_t i = 0; i < ids.size(); i++) {
        o.put(fmt::format("{:10}{:10}{:10}{:10}", 8, ids[i], 0, 0));
        if (i % 2 == 1 || i + 1 == ids.size()) o.put('\n');
      }
    }
    o.put("    -1\n");
  });
}

}  // namespace geovm::mesh
