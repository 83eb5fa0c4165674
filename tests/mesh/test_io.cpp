// Mesh file tests: Gmsh's own files come back byte-identical through our reader and
// writer; every readable format survives write -> read -> write unchanged; meshio and
// (when installed) Gmsh read our files with the same counts; errors name file and line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "mesh/box_mesh.h"
#include "mesh/element_types.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_ops.h"
#include "support/process.h"

namespace geovm::mesh {
namespace {

namespace fs = std::filesystem;
using geovm::test::readFile;
using geovm::test::run;

std::string dataFile(const std::string& f) {
  return std::string(GEOVM_SOURCE_DIR) + "/tests/mesh/data/" + f;
}

struct TmpDir {
  std::string path = geovm::test::tempDir();
  ~TmpDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return path + "/" + f; }
};

WriteSettings settings(double version, bool binary, bool saveAll = false) {
  WriteSettings s;
  s.mshVersion = version;
  s.binary = binary;
  s.saveAll = saveAll;
  return s;
}

// Gmsh 4.8.4's own files (tests/mesh/data, made from the .geo files there) read and
// written again give exactly the same bytes.
TEST(MshIo, GmshFilesComeBackByteIdentical) {
  TmpDir tmp;
  struct Case {
    const char* file;
    double version;
    bool binary, saveAll, parametric = false;
  } cases[] = {{"square.msh", 4.1, false, false},
               {"box.msh", 4.1, false, false},
               {"box_bin.msh", 4.1, true, false},
               {"box_entities.msh", 4.1, false, false},
               {"square22.msh", 2.2, false, false},
               {"box22_all.msh", 2.2, false, true},
               {"square_param.msh", 4.1, false, false, true},  // gmsh -save_parametric
               {"box_order2.msh", 4.1, false, false},
               {"square_order3.msh", 4.1, false, false}};
  for (const Case& c : cases) {
    Mesh m;
    readMsh(m, dataFile(c.file));
    WriteSettings s = settings(c.version, c.binary, c.saveAll);
    s.saveParametric = c.parametric;
    writeMesh(m, tmp / "out.msh", s);
    EXPECT_EQ(readFile(tmp / "out.msh"), readFile(dataFile(c.file))) << c.file;
  }
}

// Files Gmsh saved with -save_all, read and saved with Gmsh's physical-group rule, give
// what Gmsh saves without -save_all: dropped elements and nodes, one MSH2 copy per group
// (reversed for a negative group). For the files of a fresh Gmsh run ("fresh"), the mesh
// is first renumbered as Gmsh does after meshing (Mesh.Renumber); the others are what
// `gmsh X_all.msh -0 -o X.msh` writes, which keeps the tags (MSH 4.1) or numbers them
// densely (MSH2).
TEST(MshIo, PhysicalRuleGivesGmshFiles) {
  TmpDir tmp;
  struct Case {
    const char* all;
    const char* expect;
    double version;
    bool binary, fresh;
  } cases[] = {
      {"square_all.msh", "square.msh", 4.1, false, true},
      {"square_all.msh", "square22.msh", 2.2, false, true},
      {"square_curve_all.msh", "square_curve.msh", 4.1, false, true},
      {"box_all.msh", "box.msh", 4.1, false, true},
      {"box_all.msh", "box22.msh", 2.2, false, true},
      {"box_all.msh", "box22_bin.msh", 2.2, true, false},
      {"box_all.msh", "box_all.msh", 4.1, false, false},
      {"signed1_all.msh", "signed1.msh", 4.1, false, true},  // empty blocks of saved entities
      {"signed_all.msh", "signed.msh", 4.1, false, false},
      {"signed_all.msh", "signed22.msh", 2.2, false, false},         // reversed copies for group -7
      {"signed_o2_all.msh", "signed22_o2.msh", 2.2, false, false},   // reversed 6-node triangles
      {"signed_o3_all.msh", "signed22_o3.msh", 2.2, false, false},   // and 10-node ones
      {"boxrev_o2_all.msh", "boxrev22_o2.msh", 2.2, false, false},   // 10-node tetrahedra
      {"hexrev_o1_all.msh", "hexrev22_o1.msh", 2.2, false, false},   // hexahedra
      {"hexrev_o2_all.msh", "hexrev22_o2.msh", 2.2, false, false},   // 27-node
      {"hexrev_s2_all.msh", "hexrev22_s2.msh", 2.2, false, false},   // 20-node
      {"mixrev_o1_all.msh", "mixrev22_o1.msh", 2.2, false, false},   // quadrangles, prisms
      {"mixrev_o2_all.msh", "mixrev22_o2.msh", 2.2, false, false},   // 9-node, 18-node
      {"mixrev_s2_all.msh", "mixrev22_s2.msh", 2.2, false, false},   // 8-node, 15-node
      {"pyrrev_all.msh", "pyrrev22.msh", 2.2, false, false},         // pyramids, MSH2 type order
      {"pyrrev_o2_all.msh", "pyrrev22_o2.msh", 2.2, false, false},   // 14-node pyramids
      {"pyrrev_s2_all.msh", "pyrrev22_s2.msh", 2.2, false, false}};  // 13-node
  for (const Case& c : cases) {
    Mesh m;
    readMsh(m, dataFile(c.all));
    bool same = std::string(c.all) == c.expect;
    if (c.fresh) renumberMesh(m, false);
    writeMesh(m, tmp / "out.msh", settings(c.version, c.binary, same));
    EXPECT_EQ(readFile(tmp / "out.msh"), readFile(dataFile(c.expect)))
        << c.all << " -> " << c.expect;
  }
}

TEST(MshIo, ReaderKeepsEntitiesPhysicalsAndPeriodicLinks) {
  Mesh m;
  readMsh(m, dataFile("box.msh"));
  EXPECT_EQ(m.numEntities(0), 8);
  EXPECT_EQ(m.numEntities(1), 12);
  EXPECT_EQ(m.numEntities(2), 6);
  EXPECT_EQ(m.numEntities(3), 1);
  EXPECT_TRUE(m.find(3, 1)->discrete);
  EXPECT_EQ(m.physicalNames().at({3, 10}), "solid");
  std::vector<PhysicalGroup> g = m.physicalGroups();
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[2].name, "sides");
  EXPECT_EQ(g[2].entities, (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(m.find(1, 1)->boundary, (std::vector<int>{1, -2}));
  ASSERT_FALSE(m.periodic().empty());
  EXPECT_EQ(m.periodic()[0].affine.size(), 16u);
  Mesh b;
  readMsh(b, dataFile("box_bin.msh"));
  EXPECT_EQ(b.numNodes(), m.numNodes());
  EXPECT_EQ(b.numElements(), m.numElements());
}

// Merge: an STL file read after a mesh adds a new surface, with new node and element tags.
TEST(MshIo, ReadingMergesIntoTheMesh) {
  Mesh m;
  readMsh(m, dataFile("square22.msh"));
  ASSERT_EQ(m.numElements(), 16u);
  readStl(m, dataFile("square.stl"));
  ASSERT_NE(m.find(2, 2), nullptr);
  EXPECT_EQ(m.find(2, 2)->numElements(), 14u);
  EXPECT_EQ(m.find(2, 2)->numNodes(), 12u);
  EXPECT_EQ(m.find(2, 2)->nodeTags.front(), 13u);
  EXPECT_EQ(m.maxElementTag(), 30u);
  EXPECT_NO_THROW(NodeIndex{m});  // no tag defined twice
}

// The readers' progress lines: an entity missing from $Entities is created with Gmsh's
// "[ p%] Creating discrete ..." line, p the nodes read before it in steps of 10% (in files
// of more than 100,000 nodes). Expected lines from gmsh 4.8.4 reading the same file:
// "1 entity", "100003 nodes", "[ 10%] Creating discrete curve 7", "[ 60%] Creating
// discrete curve 8", "1 element".
TEST(MshIo, ReaderReportsCountsAndCreatedEntitiesAsGmsh) {
  TmpDir dir;
  const size_t n = 50001;
  std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n1 0 0 0\n1 0 0 0 0\n"
      "$EndEntities\n$Nodes\n3 100003 1 100003\n";
  size_t tag = 1;
  for (auto [d, t, cnt] : {std::tuple{0, 1, size_t(1)}, {1, 7, n}, {1, 8, n}}) {
    text += fmt::format("{} {} 0 {}\n", d, t, cnt);
    for (size_t i = 0; i < cnt; i++) text += fmt::format("{}\n", tag + i);
    for (size_t i = 0; i < cnt; i++) text += fmt::format("{} 0 0\n", double(tag + i) * 1e-3);
    tag += cnt;
  }
  text += "$EndNodes\n$Elements\n1 1 1 1\n1 7 1 1\n1 1 2\n$EndElements\n";
  std::ofstream(dir / "big.msh") << text;
  std::vector<std::string> lines;
  Mesh m;
  readMsh(m, dir / "big.msh", [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(lines, (std::vector<std::string>{"1 entity", "100003 nodes",
                                             "[ 10%] Creating discrete curve 7",
                                             "[ 60%] Creating discrete curve 8", "1 element"}));
  EXPECT_EQ(m.numNodes(), 100003u);
}

TEST(MshIo, EntityOnlyModelHasNoNodeSections) {
  TmpDir tmp;
  Mesh m;
  readMsh(m, dataFile("box_entities.msh"));
  EXPECT_EQ(m.numNodes(), 0u);
  writeMesh(m, tmp / "e.msh", settings(4.1, false));
  std::string s = readFile(tmp / "e.msh");
  EXPECT_NE(s.find("$Entities\n8 12 6 1\n"), std::string::npos);
  EXPECT_EQ(s.find("$Nodes"), std::string::npos);
}

// write -> read -> write gives the same file, for every format we read.
TEST(MshIo, RoundTripsEveryReadableFormat) {
  TmpDir tmp;
  Mesh src = test::boxHexMesh(3, true);
  struct Case {
    const char* name;
    WriteSettings s;
  } cases[] = {{"a.msh", settings(4.1, false)},       {"b.msh", settings(4.1, true)},
               {"c.msh", settings(2.2, false)},       {"d.msh", settings(2.2, true)},
               {"e.msh", settings(4.1, false, true)}, {"f.msh", settings(2.2, false, true)},
               {"g.stl", settings(4.1, false)},       {"h.stl", settings(4.1, true)}};
  for (const Case& c : cases) {
    writeMesh(src, tmp / c.name, c.s);
    Mesh back;
    readMesh(back, tmp / c.name);
    std::string again = tmp / (std::string("again_") + c.name);
    writeMesh(back, again, c.s);
    EXPECT_EQ(readFile(again), readFile(tmp / c.name)) << c.name;
  }
}

TEST(MshIo, PhysicalRuleSavesOnlyGroupedElementsAndRenumbers) {
  TmpDir tmp;
  Mesh src = test::boxHexMesh(2, true);  // curve 1 has no physical group
  writeMesh(src, tmp / "a.msh", settings(4.1, false));
  Mesh back;
  readMsh(back, tmp / "a.msh");
  EXPECT_EQ(back.find(1, 1)->numElements(), 0u);  // the entity stays, without its elements
  EXPECT_EQ(back.numElements(), 8u + 24u);
  EXPECT_EQ(back.maxElementTag(), 32u);  // the line elements were numbered last
  writeMesh(src, tmp / "b.msh", settings(4.1, false, true));
  Mesh all;
  readMsh(all, tmp / "b.msh");
  EXPECT_EQ(all.numElements(), 8u + 24u + 2u);
}

// MSH2 writes an element once per physical group; a negative group reverses it.
TEST(MshIo, Msh2WritesOneCopyPerGroupAndReversesNegativeGroups) {
  TmpDir tmp;
  Mesh m;
  MeshEntity& s = m.entity(2, 1);
  s.addNode(1, 0, 0, 0);
  s.addNode(2, 1, 0, 0);
  s.addNode(3, 0, 1, 0);
  s.block(2).tags = {1};
  s.block(2).nodes = {1, 2, 3};
  m.addPhysical(2, 7, {-1});
  m.addPhysical(2, 8, {1});
  writeMesh(m, tmp / "n.msh", settings(2.2, false));
  std::string f = readFile(tmp / "n.msh");
  EXPECT_NE(f.find("$Elements\n2\n1 2 2 7 1 1 3 2\n2 2 2 8 1 1 2 3\n$EndElements"),
            std::string::npos)
      << f;
  writeMesh(m, tmp / "n4.msh", settings(4.1, false));
  EXPECT_NE(readFile(tmp / "n4.msh").find(" 2 -7 8 0 \n"), std::string::npos);
}

TEST(MshIo, ParametricCoordinatesAreSavedWhenAsked) {
  TmpDir tmp;
  Mesh m;
  MeshEntity& c = m.entity(1, 1);
  c.hasParams = true;
  double u = 0.25;
  c.addNode(1, 0.25, 0, 0, &u);
  WriteSettings s = settings(4.1, false);
  s.saveParametric = true;
  writeMesh(m, tmp / "p.msh", s);
  EXPECT_NE(readFile(tmp / "p.msh").find("1 1 1 1\n1\n0.25 0 0 0.25\n"), std::string::npos);
  Mesh back;
  readMsh(back, tmp / "p.msh");
  ASSERT_TRUE(back.find(1, 1)->hasParams);
  EXPECT_EQ(back.find(1, 1)->params[0], 0.25);
  s.scalingFactor = 2;
  writeMesh(m, tmp / "q.msh", s);
  EXPECT_NE(readFile(tmp / "q.msh").find("0.5 0 0 0.25\n"), std::string::npos);
}

void expectError(const std::string& path, const std::string& content, int line,
                 const std::string& what, int column = 0) {
  std::ofstream(path) << content;
  Mesh m;
  try {
    readMesh(m, path);
    FAIL() << "no error for " << content;
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.loc().file, path);
    EXPECT_EQ(e.loc().line, line) << e.what();
    if (column) {
      EXPECT_EQ(e.loc().column, column) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(MshIo, ErrorsNameFileLineAndWhatWasExpected) {
  TmpDir tmp;
  expectError(
      tmp / "a.msh",
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n0 1 0 1\n1\n0 zero 0\n$EndNodes\n", 8,
      "expected a node coordinate (a number), found 'zero'", 3);
  expectError(tmp / "b.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", 2,
              "MSH version 3 is not supported");
  expectError(tmp / "c.msh",
              "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Elements\n1\n1 99 2 0 1 1 2\n$EndElements\n",
              6, "unknown element type 99");
  expectError(tmp / "d.stl",
              "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\nendloop\n", 6,
              "expected a vertex coordinate, found 'endloop'", 1);
  expectError(tmp / "f.msh",
              "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n0 0 0 0\n$EndElements\n", 6,
              "expected '$EndNodes', found '$EndElements'", 1);
  expectError(tmp / "h.msh",
              "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 2\n0 1 0 999999999999\n", 6,
              "wrong number of nodes in the block: 999999999999 does not fit in the file");
  expectError(tmp / "i.msh",
              "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 999999999999 1 2\n0 1 0 1\n", 5,
              "wrong number of nodes: 999999999999 does not fit in the file", 3);
  expectError(tmp / "j.msh",
              "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n0 1 0 1\n99999999\n0 0 "
              "0\n$EndNodes\n",
              7, "node tag 99999999 is too large for a file of 1 nodes (at most 1048576)", 1);
  const char bin[] = "$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n$Nodes\n\x01\x00";
  expectError(tmp / "g.msh", std::string(bin, sizeof bin - 1), 0,
              "byte 47: unexpected end of file reading the number of node blocks");
  expectError(tmp / "e.msh",
              "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Elements\n1\n1 1 2 0 1 1 2\n$EndElements\n",
              6, "element 1 uses node 1, which is not defined");
}

// meshio (Debian's python3-meshio) reads what we write, with the same counts.
std::string meshioCounts(const std::string& path) {
  std::string py =
      "import meshio,sys; m=meshio.read(sys.argv[1]); "
      "print(len(m.points), sum(len(c.data) for c in m.cells), len(m.field_data))";
  auto r = run("/usr/bin/python3 -W ignore -c '" + py + "' '" + path + "'");
  EXPECT_EQ(r.status, 0) << path << ": " << r.err;
  std::string out = r.out;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out.substr(out.find_last_of('\n') + 1);  // the last line (meshio may print before)
}

TEST(MshIo, MeshioReadsOurFiles) {
  TmpDir tmp;
  // 64 nodes, 27 hexahedra, 54 quadrangles (SU2: as markers), 2 names (MSH only)
  Mesh src = test::boxHexMesh(3);
  struct Case {
    const char* name;
    WriteSettings s;
    const char* expect;
  } cases[] = {
      {"a.msh", settings(4.1, false), "64 81 2"},  {"b.msh", settings(4.1, true), "64 81 2"},
      {"c.msh", settings(2.2, false), "64 81 2"},  {"d.msh", settings(2.2, true), "64 81 2"},
      {"e.vtk", settings(4.1, false), "64 81 0"},  {"f.vtk", settings(4.1, true), "64 81 0"},
      {"g.stl", settings(4.1, false), "56 108 0"}, {"h.stl", settings(4.1, true), "56 108 0"},
      {"i.mesh", settings(4.1, false), "64 81 0"}, {"j.inp", settings(4.1, false), "64 81 0"},
      {"l.su2", settings(4.1, false), "64 81 0"}};
  // (BDF files are written as Gmsh writes them, bulk data without "BEGIN BULK", which
  // meshio refuses: they are compared with Gmsh's output in MeshFormats.SameAsGmshOutput.)
  for (const Case& c : cases) {
    writeMesh(src, tmp / c.name, c.s);
    EXPECT_EQ(meshioCounts(tmp / c.name), c.expect) << c.name;
  }
}

bool haveGmsh() { return std::system("command -v gmsh >/dev/null 2>&1") == 0; }

// Gmsh reads our MSH files and writes back the same counts.
TEST(MshIo, GmshReadsOurFiles) {
  if (!haveGmsh()) GTEST_SKIP() << "gmsh is not on the PATH";
  TmpDir tmp;
  Mesh src = test::boxHexMesh(3, true);
  const WriteSettings all[] = {settings(4.1, false), settings(4.1, true), settings(2.2, false),
                               settings(2.2, true)};
  int i = 0;
  for (const WriteSettings& s : all) {
    std::string ours = tmp / fmt::format("ours{}.msh", i++);
    writeMesh(src, ours, s);
    auto r = run("gmsh '" + ours + "' -0 -save_all -o '" + tmp / "back.msh" + "'");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    Mesh back;
    readMsh(back, tmp / "back.msh");
    EXPECT_EQ(back.numNodes(), 64u) << ours;
    EXPECT_EQ(back.numElements(), 27u + 54u) << ours;
    EXPECT_EQ(back.physicalNames().size(), 2u) << ours;
  }
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// The solver formats are written as Gmsh writes them (tests/mesh/data/square.*, box.*
// and signed.* are gmsh 4.8.4's `gmsh X.msh -0 -o X.<ext>` [-bin] [-save_all for _all];
// the .m files name the model as gmsh does, after the file read; box_v40.msh and
// box_v1.msh are `gmsh box.geo -3 -format msh40` / `msh1`, whose mesh is box.msh's), but for the
// program's name.
TEST(MeshFormats, SameAsGmshOutput) {
  TmpDir tmp;
  Mesh m;
  readMsh(m, dataFile("square.msh"));
  Mesh hexes;  // for the Nastran field formats
  readMsh(hexes, dataFile("hexes.msh"));
  Mesh box, reversed;  // tetrahedra with physical groups; a reversed physical surface
  readMsh(box, dataFile("box.msh"));
  readMsh(reversed, dataFile("signed.msh"));
  const char* files[] = {
      "square.vtk",     "square_bin.vtk",  "square.mesh",    "square.su2", "square.unv",
      "square.inp",     "square.stl",      "square_bin.stl", "square.bdf", "hexes.bdf",
      "hexes_free.bdf", "hexes_large.bdf", "square.ply2",    "square.wrl", "square.mail",
      "square.ir3",     "box.wrl",         "box.ir3",        "signed.ir3", "box_v40.msh",
      "box_v1.msh",     "square.m",        "box.m",          "box_all.m",  "signed.m"};
  for (std::string f : files) {
    WriteSettings s;
    s.binary = f.find("_bin") != std::string::npos;
    if (f.find("_v40") != std::string::npos) s.mshVersion = 4;  // MSH 4.0
    if (f.find("_v1") != std::string::npos) s.mshVersion = 1;   // MSH 1
    s.modelName = f.substr(0, f.find_first_of("._"));
    s.saveAll = f.find("_all") != std::string::npos;
    s.bdfFieldFormat = f.find("_free") != std::string::npos    ? 0
                       : f.find("_large") != std::string::npos ? 2
                                                               : 1;
    const Mesh& src = f.rfind("hexes", 0) == 0    ? hexes
                      : f.rfind("box", 0) == 0    ? box
                      : f.rfind("signed", 0) == 0 ? reversed
                                                  : m;
    writeMesh(src, tmp / f, s);
    std::string ours = readFile(tmp / f), theirs = readFile(dataFile(f));
    if (f == "square_bin.stl") {  // the 80-byte header names the program
      EXPECT_EQ(ours.substr(0, 16), "Created by geovm");
      ours = ours.substr(80), theirs = theirs.substr(80);
    }
    if (f == "square_bin.vtk") theirs += '\n';  // see writeVtk: our binary files end with a newline
    ours = replaceAll(ours, "Created by geovm", "Created by Gmsh");
    ours = replaceAll(ours, " " + tmp / f + "\n", " " + f + "\n");  // INP heading: the path
    EXPECT_EQ(ours, theirs) << f;
  }
}

// LS-DYNA (key), Tochnog (dat), DIFF, X3D, the mesh as a view (pos) and MSH 3 as
// Gmsh writes them: each data file is gmsh 4.8.4's `gmsh X.msh -0 -o X.<ext>` (in the
// file's folder: KEY titles name the path given), `-save_all` for _all, `-format msh3`
// for _v3.msh, `-string "Print.X3dSurfaces=3;Print.X3dVertices=1;"` for box_phys.x3d and
// `-string "Print.PostElement=1;Print.PostGamma=1;Print.PostSICN=1;"` for
// box_quality.pos. prism.msh and prism2.msh (hexahedra and prisms, first and second
// order) are gmsh's meshes of prism.geo.
TEST(MeshFormats, MoreFormatsSameAsGmshOutput) {
  TmpDir tmp;
  std::map<std::string, Mesh> sources;
  for (const char* m : {"square", "box", "hexes", "box_order2", "prism", "prism2"})
    readMsh(sources[m], dataFile(std::string(m) + ".msh"));
  const char* files[] = {"square.key",      "square.dat",      "square.diff",    "square.x3d",
                         "square.pos",      "box.key",         "box.dat",        "box.diff",
                         "box.x3d",         "box.pos",         "hexes.key",      "hexes.dat",
                         "hexes.diff",      "hexes.x3d",       "hexes.pos",      "box_order2.key",
                         "box_order2.dat",  "box_order2.diff", "square_all.key", "box_phys.x3d",
                         "box_quality.pos", "prism.key",       "prism.diff",     "prism2.key",
                         "prism2.x3d",      "prism2.diff",     "prism2.dat",     "prism2.pos",
                         "square_v3.msh",   "box_v3.msh",      "prism2_v3.msh"};
  for (std::string f : files) {
    WriteSettings s;
    s.saveAll = f.find("_all") != std::string::npos;
    if (f.find("_v3") != std::string::npos) s.mshVersion = 3;
    if (f == "box_phys.x3d") s.x3dSurfaces = 3, s.x3dVertices = 1;
    if (f == "box_quality.pos") s.posElement = s.posGamma = s.posSICN = true;
    std::string src = f.substr(0, f.find('.'));
    for (const char* suffix : {"_all", "_phys", "_quality", "_v3"})
      if (src.size() > strlen(suffix) && src.substr(src.size() - strlen(suffix)) == suffix)
        src.resize(src.size() - strlen(suffix));
    writeMesh(sources.at(src), tmp / f, s);
    std::string ours = readFile(tmp / f), theirs = readFile(dataFile(f));
    ours = replaceAll(ours, " " + tmp / f + "\n", " " + f + "\n");  // KEY title: the path
    EXPECT_EQ(ours, theirs) << f;
  }
}

// Gambit neutral files (neu) as gmsh 4.8.4 writes them (`gmsh X.msh -0 -o X.neu`), but
// for the date line (the time of writing). twovol.msh (gmsh's -3 mesh of twovol.geo)
// has three physical volumes, listed in gmsh's hash-map order (3, 12, 7), and a
// surface group named "wall" (Gambit code 51).
TEST(MeshFormats, GambitSameAsGmshOutput) {
  TmpDir tmp;
  auto withoutDate = [](std::string text) {
    size_t line5 = 0;
    for (int i = 0; i < 4; i++) line5 = text.find('\n', line5) + 1;
    return text.erase(line5, text.find('\n', line5) - line5);
  };
  for (std::string m : {"box", "box_order2", "prism", "prism2", "twovol"}) {
    Mesh src;
    readMsh(src, dataFile(m + ".msh"));
    writeMesh(src, tmp / (m + ".neu"), WriteSettings{});
    const std::string theirs = readFile(dataFile(m + ".neu"));
    EXPECT_EQ(withoutDate(readFile(tmp / (m + ".neu"))), withoutDate(theirs)) << m;
    EXPECT_EQ(theirs.substr(0, 20), "        CONTROL INFO") << m;
  }
  Mesh square;  // no physical volume: gmsh warns and writes an empty file
  readMsh(square, dataFile("square.msh"));
  writeMesh(square, tmp / "square.neu", WriteSettings{});
  EXPECT_EQ(readFile(tmp / "square.neu"), "");
}

TEST(MeshFormats, MoreFormatsRefuseWhatGmshCannotMatch) {
  TmpDir tmp;
  Mesh m;
  readMsh(m, dataFile("square.msh"));
  WriteSettings s;
  s.posDisto = true;  // a quality measure geovm does not compute
  EXPECT_THROW(writeMesh(m, tmp / "x.pos", s), ScriptError);
  s = WriteSettings{};
  s.x3dEdges = 1;  // curves from Gmsh's CAD triangulation
  EXPECT_THROW(writeMesh(m, tmp / "x.x3d", s), ScriptError);
  s = WriteSettings{};
  s.binary = true;  // as Gmsh: no binary DIFF
  EXPECT_THROW(writeMesh(m, tmp / "x.diff", s), ScriptError);
  struct stat st;
  EXPECT_NE(stat((tmp / "x.diff").c_str(), &st), 0);
  EXPECT_EQ(formatFromExtension("a.key"), Format::Key);
  EXPECT_EQ(formatFromExtension("a.dat"), Format::Tochnog);
  EXPECT_EQ(formatFromExtension("a.x3d"), Format::X3d);
  EXPECT_EQ(formatFromExtension("a.pos"), Format::Pos);
  EXPECT_EQ(formatFromExtension("a.diff"), Format::Diff);
}

TEST(MeshFormats, DispatchByNumberAndExtension) {
  EXPECT_EQ(formatFromExtension("a/b.MSH"), Format::Msh);
  EXPECT_EQ(formatFromExtension("x.nas"), Format::Bdf);
  EXPECT_EQ(formatFromExtension("x.su2"), Format::Su2);
  EXPECT_EQ(formatFromExtension("x.dir/y"), Format::Unknown);
  TmpDir tmp;
  Mesh src = test::boxHexMesh(1);
  WriteSettings s;
  s.format = int(Format::Unv);
  writeMesh(src, tmp / "x.dat", s);
  std::string unv = readFile(tmp / "x.dat");
  EXPECT_EQ(unv.rfind("    -1\n  2411\n", 0), 0u);
  EXPECT_NE(unv.find("  2477\n"), std::string::npos);
  EXPECT_THROW(writeMesh(src, tmp / "x.unknown", WriteSettings{}), ScriptError);
  s.format = 32;  // CGNS
  EXPECT_THROW(writeMesh(src, tmp / "x.cgns", s), ScriptError);
  // As gmsh 4.8.4 (`gmsh square.msh -0 -o x.msh2` ...): the extension gives the version.
  const std::pair<const char*, const char*> versions[] = {{"x.msh1", "$NOD\n"},
                                                          {"x.msh2", "$MeshFormat\n2.2 0 8\n"},
                                                          {"x.msh22", "$MeshFormat\n2.2 0 8\n"},
                                                          {"x.msh3", "$MeshFormat\n3 0 8\n"},
                                                          {"x.msh4", "$MeshFormat\n4.1 0 8\n"},
                                                          {"x.msh40", "$MeshFormat\n4 0 8\n"},
                                                          {"x.msh41", "$MeshFormat\n4.1 0 8\n"}};
  for (const auto& [name, head] : versions) {
    writeMesh(src, tmp / name, WriteSettings{});
    EXPECT_EQ(readFile(tmp / name).rfind(head, 0), 0u) << name;
  }
}

TEST(ElementTypes, TableMatchesGmshNumbering) {
  // (type, nodes, dim) as msh_stats.py and the manual list them
  const int expect[][3] = {
      {1, 2, 1},   {2, 3, 2},   {3, 4, 2},   {4, 4, 3},   {5, 8, 3},   {6, 6, 3},   {7, 5, 3},
      {8, 3, 1},   {9, 6, 2},   {10, 9, 2},  {11, 10, 3}, {12, 27, 3}, {13, 18, 3}, {14, 14, 3},
      {15, 1, 0},  {16, 8, 2},  {17, 20, 3}, {18, 15, 3}, {19, 13, 3}, {20, 9, 2},  {21, 10, 2},
      {22, 12, 2}, {23, 15, 2}, {24, 15, 2}, {25, 21, 2}, {26, 4, 1},  {27, 5, 1},  {28, 6, 1},
      {29, 20, 3}, {30, 35, 3}, {31, 56, 3}, {92, 64, 3}, {93, 125, 3}};
  for (auto& e : expect) {
    const ElementType& t = elementType(e[0]);
    EXPECT_EQ(t.numNodes, e[1]) << e[0];
    EXPECT_EQ(t.dim, e[2]) << e[0];
  }
  EXPECT_EQ(elementTypeId(Family::Tetrahedron, 2), 11);
  EXPECT_EQ(elementTypeId(Family::Quadrangle, 2, true), 16);
  EXPECT_THROW(elementType(77), ScriptError);
}

TEST(ElementTypes, ReversalsArePermutationsAndInvolutions) {
  for (const ElementType& t : allElementTypes()) {
    std::span<const int> p = reversePermutation(t.id);
    if (p.empty()) {
      EXPECT_TRUE(t.dim == 3 && t.order >= 3) << t.name;
      continue;
    }
    ASSERT_EQ(int(p.size()), t.numNodes) << t.name;
    std::vector<int> seen(p.size(), 0);
    for (int i : p) seen[size_t(i)]++;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), t.numNodes) << t.name;
    bool identity = true;
    for (size_t i = 0; i < p.size(); i++) identity &= p[i] == int(i);
    EXPECT_EQ(identity, t.dim == 0) << t.name;
    for (size_t i = 0; i < p.size(); i++) EXPECT_EQ(p[size_t(p[i])], int(i)) << t.name;
  }
  // the 10-node triangle: vertices 1<->2, edge nodes follow the reversed edges
  std::span<const int> tri10 = reversePermutation(21);
  EXPECT_EQ(std::vector<int>(tri10.begin(), tri10.end()),
            (std::vector<int>{0, 2, 1, 8, 7, 6, 5, 4, 3, 9}));
}

}  // namespace
}  // namespace geovm::mesh
