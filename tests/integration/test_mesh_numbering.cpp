// Numbering of the saved mesh, through the geovm binary: after meshing, nodes and
// elements are numbered continuously from 1 with what is saved first (Mesh.Renumber, as
// Gmsh 4.8.4 does it), so that files have no gaps even when points, a circle's centre or
// a surface outside every physical group are not saved; RenumberMeshNodes /
// RenumberMeshElements; -preserve_numbering_msh2; Mesh.FirstNodeTag. And the group
// names and references the solver formats carry, as Gmsh writes them.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "mesh/io/mesh_io.h"
#include "support/process.h"

namespace geovm {
namespace {

using test::geovmBin;
using test::readFile;
using test::run;
using test::tempDir;

// A plate with a hole (a circle's centre point, never saved), an unused point, a second
// surface (the hole) outside every physical group, groups named with spaces and one
// given with a reversed curve.
constexpr const char* kPlate =
    "lc = 0.1;\n"
    "Point(1) = {0,0,0,lc}; Point(2) = {1,0,0,lc}; Point(3) = {1,1,0,lc}; Point(4) = {0,1,0,lc};\n"
    "Point(5) = {0.5,0.5,0,lc}; Point(6) = {0.7,0.5,0,lc}; Point(7) = {0.3,0.5,0,lc};\n"
    "Point(8) = {5,5,0,lc};\n"
    "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};\n"
    "Circle(5) = {6,5,7}; Circle(6) = {7,5,6};\n"
    "Curve Loop(1) = {1,2,3,4}; Curve Loop(2) = {5,6};\n"
    "Plane Surface(1) = {1,2}; Plane Surface(2) = {2};\n"
    "Physical Surface(\"My surface\") = {1};\n"
    "Physical Curve(5) = {1,2};\n"
    "Physical Curve(\"in let\") = {-3};\n";

mesh::Mesh readBack(const std::string& path) {
  mesh::Mesh m;
  mesh::readMesh(m, path);
  return m;
}

// The sorted node tags and element tags of a file read back.
std::pair<std::vector<size_t>, std::vector<size_t>> tags(const mesh::Mesh& m) {
  std::vector<size_t> nodes, elems;
  for (const mesh::MeshEntity& e : m.entities()) {
    nodes.insert(nodes.end(), e.nodeTags.begin(), e.nodeTags.end());
    for (const mesh::ElementBlock& b : e.blocks)
      elems.insert(elems.end(), b.tags.begin(), b.tags.end());
  }
  std::sort(nodes.begin(), nodes.end());
  std::sort(elems.begin(), elems.end());
  return {nodes, elems};
}

// True when v is first, first + 1, ..., first + size - 1.
bool continuous(const std::vector<size_t>& v, size_t first = 1) {
  for (size_t i = 0; i < v.size(); i++)
    if (v[i] != first + i) return false;
  return !v.empty();
}

// The line after `section` in a text file (its header line).
std::string headerOf(const std::string& text, const std::string& section) {
  std::istringstream in(text.substr(text.find(section + "\n") + section.size() + 1));
  std::string line;
  std::getline(in, line);
  return line;
}

struct Workdir {
  std::string dir = tempDir();
  std::string file(const std::string& f) const { return dir + "/" + f; }
  void script(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
  }
  void geovm(const std::string& args) const {
    auto r = run(geovmBin() + " " + args, dir);
    ASSERT_EQ(r.status, 0) << args << "\n" << r.out << r.err;
  }
};

// MSH 4.1 and 2.2, orders 1 and 2, with and without -save_all: continuous tags from 1,
// the $Nodes and $Elements headers say so (gmsh 4.8.4 writes e.g. "13 142 1 142").
TEST(MeshNumbering, SavedFilesHaveContinuousTagsFromOne) {
  Workdir r;
  r.script("plate.geo", kPlate);
  for (const char* order : {"1", "2"})
    for (const char* all : {"", " -save_all"})
      for (const char* format : {"msh41", "msh22"}) {
        const std::string what = std::string("-order ") + order + all + " -format " + format;
        r.geovm("plate.geo -2 -order " + std::string(order) + all + " -format " + format +
                " -o out.msh");
        mesh::Mesh m = readBack(r.file("out.msh"));
        auto [nodes, elems] = tags(m);
        EXPECT_TRUE(continuous(nodes))
            << what << ": " << nodes.size() << " nodes up to " << nodes.back();
        if (std::string(format) == "msh41") {
          EXPECT_TRUE(continuous(elems)) << what;
          std::string text = readFile(r.file("out.msh"));
          const std::string n = std::to_string(nodes.size()), e = std::to_string(elems.size());
          EXPECT_EQ(headerOf(text, "$Nodes"), (*all ? "16 " : "13 ") + n + " 1 " + n) << what;
          EXPECT_EQ(headerOf(text, "$Elements"), (*all ? "16 " : "4 ") + e + " 1 " + e) << what;
        } else {  // MSH2: the saved copies numbered 1, 2, ... in file order
          EXPECT_TRUE(continuous(elems)) << what;
        }
        // every element node is a saved node
        std::set<size_t> have(nodes.begin(), nodes.end());
        for (const mesh::MeshEntity& e : m.entities())
          for (const mesh::ElementBlock& b : e.blocks)
            for (size_t t : b.nodes) ASSERT_TRUE(have.count(t)) << what << ": node " << t;
      }
}

// Mesh.Renumber = 0 leaves the mesher's numbers (gaps where the hole's surface and the
// circle's centre have theirs); RenumberMeshNodes; and RenumberMeshElements; close them.
TEST(MeshNumbering, RenumberCommandsAndOption) {
  Workdir r;
  r.script("gaps.geo", std::string(kPlate) + "Mesh.Renumber = 0;\nMesh 2;\nSave \"gaps.msh\";\n");
  r.geovm("gaps.geo -0 -o unused.msh");
  auto [n0, e0] = tags(readBack(r.file("gaps.msh")));
  EXPECT_FALSE(continuous(n0));
  EXPECT_FALSE(continuous(e0));
  r.script("fixed.geo",
           std::string(kPlate) +
               "Mesh.Renumber = 0;\nMesh 2;\nRenumberMeshNodes;\nRenumberMeshElements;\n"
               "Save \"fixed.msh\";\n");
  r.geovm("fixed.geo -0 -o unused.msh");
  auto [n1, e1] = tags(readBack(r.file("fixed.msh")));
  EXPECT_TRUE(continuous(n1));
  EXPECT_TRUE(continuous(e1));
  EXPECT_EQ(n1.size(), n0.size());
  EXPECT_EQ(e1.size(), e0.size());
  // Mesh.FirstNodeTag / Mesh.FirstElementTag move the start
  r.script("from.geo",
           std::string(kPlate) + "Mesh.FirstNodeTag = 100;\nMesh.FirstElementTag = 7;\n");
  r.geovm("from.geo -2 -o from.msh");
  auto [n2, e2] = tags(readBack(r.file("from.msh")));
  EXPECT_TRUE(continuous(n2, 100));
  EXPECT_TRUE(continuous(e2, 7));
}

// -preserve_numbering_msh2: MSH2 element numbers are the element tags, repeated for each
// group of an entity in two groups (gmsh 4.8.4 writes "3 2 2 1 1 ..." then "3 2 2 2 1 ...").
TEST(MeshNumbering, PreserveNumberingMsh2KeepsElementTags) {
  Workdir r;
  r.script("two.geo",
           "Point(1) = {0,0,0,0.5}; Point(2) = {1,0,0,0.5}; Point(3) = {1,1,0,0.5}; Point(4) = "
           "{0,1,0,0.5};\n"
           "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};\n"
           "Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};\n"
           "Physical Surface(1) = {1}; Physical Surface(2) = {1}; Physical Curve(3) = {1};\n");
  r.geovm("two.geo -2 -format msh22 -preserve_numbering_msh2 -o kept.msh");
  r.geovm("two.geo -2 -format msh22 -o plain.msh");
  std::istringstream kept(readFile(r.file("kept.msh"))), plain(readFile(r.file("plain.msh")));
  auto elementNumbers = [](std::istringstream& in) {
    std::string line;
    while (std::getline(in, line) && line != "$Elements") {
    }
    std::getline(in, line);
    std::vector<long> nums;
    while (std::getline(in, line) && line != "$EndElements") nums.push_back(std::stol(line));
    return nums;
  };
  std::vector<long> k = elementNumbers(kept), p = elementNumbers(plain);
  ASSERT_EQ(k.size(), p.size());
  ASSERT_GE(k.size(), 4u);
  std::vector<long> one(p.size());
  std::iota(one.begin(), one.end(), 1);
  EXPECT_EQ(p, one);   // 1, 2, 3, ... in file order
  EXPECT_EQ(k[0], 1);  // the two line elements of curve 1
  EXPECT_EQ(k[1], 2);
  EXPECT_EQ(k[2], k[3]);                            // a triangle, once per group
  EXPECT_EQ(k.back(), long(k.size() - 2) / 2 + 2);  // 2 lines + the triangles, each twice
}

// Names made valid as Gmsh makes them (gmsh 4.8.4 on kPlate writes these lines), the
// VTK CellEntityIds signed as the group's entity (-6: "in let" holds curve -3).
TEST(MeshNumbering, SolverFormatsNameGroupsAsGmsh) {
  Workdir r;
  r.script("plate.geo", kPlate);
  for (const char* ext : {"inp", "su2", "unv", "vtk"})
    r.geovm(std::string("plate.geo -2 -o plate.") + ext);
  const std::string inp = readFile(r.file("plate.inp")), su2 = readFile(r.file("plate.su2"));
  const std::string unv = readFile(r.file("plate.unv")), vtk = readFile(r.file("plate.vtk"));
  for (const char* line :
       {"*ELSET,ELSET=PhysicalLine5\n", "*ELSET,ELSET=in_let\n", "*ELSET,ELSET=My_surface\n"})
    EXPECT_NE(inp.find(line), std::string::npos) << line;
  EXPECT_NE(su2.find("NMARK= 2\nMARKER_TAG= PhysicalLine5\nMARKER_ELEMS= 20\n"), std::string::npos)
      << su2.substr(0, 200);
  EXPECT_NE(su2.find("MARKER_TAG= in_let\nMARKER_ELEMS= 10\n"), std::string::npos);
  for (const char* line : {"\nPhysicalLine5\n", "\nin_let\n", "\nMy_surface\n"})
    EXPECT_NE(unv.find(line), std::string::npos) << line;
  const size_t data = vtk.find("CELL_DATA ");
  ASSERT_NE(data, std::string::npos);
  std::istringstream ids(vtk.substr(vtk.find("LOOKUP_TABLE default\n", data) + 21));
  std::map<int, int> count;
  for (int v; ids >> v;) count[v]++;
  EXPECT_EQ(count[-6], 10);  // the 10 segments of curve 3 (lc 0.1 on a unit side)
  EXPECT_EQ(count[5], 20);
  EXPECT_EQ(count.size(), 3u);  // 5, -6 and the surface's group
  // no physical group: no CELL_DATA (as Gmsh)
  r.script("bare.geo", "Point(1) = {0,0,0,0.5}; Point(2) = {1,0,0,0.5}; Line(1) = {1,2};\n");
  r.geovm("bare.geo -1 -o bare.vtk");
  EXPECT_EQ(readFile(r.file("bare.vtk")).find("CELL_DATA"), std::string::npos);
}

}  // namespace
}  // namespace geovm
