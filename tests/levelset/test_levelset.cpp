// Tests of the level sets (mesh/levelset/levelset.h) and of `Levelset CutMesh`: the functions'
// values, a cut whose output file is compared byte for byte with Gmsh 4.8's on the same
// input mesh (data/plate.msh, cut by x = 1.5), and scripts meshed then cut in a session.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "common/source_loc.h"
#include "lang/runner.h"
#include "mesh/io/mesh_io.h"
#include "mesh/levelset/levelset.h"
#include "stdlib/model_binding.h"
#include "stdlib/session.h"
#include "tests/support/process.h"

namespace geovm {
namespace {

using mesh::LevelSet;
using mesh::LevelSets;

struct Script {
  Log log;
  stdlib::Session s{log};
  lang::Runner runner{s.vm, log};
  explicit Script(const std::string& code) {
    log.setVerbosity(1);
    runner.setDataFileHandler([this](const std::string& path) { s.mergeDataFile(path); });
    runner.runString(code, "test.geo");
  }
};

std::string errorOf(const std::string& code) {
  try {
    Script sc(code);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

std::string dataDir() { return std::string(GEOVM_SOURCE_DIR) + "/tests/levelset/data"; }

TEST(LevelSets, PrimitiveValues) {
  LevelSets ls;
  ls.addPlane(1, {0, 1, 0, -7});                // y - 7
  ls.addPlane(2, {0, 0, 1, 0, 0, 2});           // point (0,0,1), normal (0,0,2)
  ls.addPlane(3, {0, 0, 0, 1, 0, 0, 0, 1, 0});  // normal (1,0,0)x(0,1,0) = z
  ls.addSphere(4, {1, 1, 0, 0.5});
  ls.addSphere(5, {1, 1, 0, -0.5});                 // the outside of the sphere
  ls.addEllipsoid(6, {0, 0, 0, 1, 0, 0, 2, 1, 1});  // half-axis 2 along x
  ls.addCylinder(7, {0, 0, 0, 0, 0, 1, 2});         // radius 2 about z
  EXPECT_DOUBLE_EQ(ls.value(1, 3, 5, 9), -2);
  EXPECT_DOUBLE_EQ(ls.value(2, 0, 0, 3), 4);
  EXPECT_DOUBLE_EQ(ls.value(3, 5, 5, -1), -1);
  EXPECT_DOUBLE_EQ(ls.value(4, 1, 2, 0), 0.5);
  EXPECT_DOUBLE_EQ(ls.value(5, 1, 2, 0), -0.5);
  EXPECT_NEAR(ls.value(6, 2, 0, 0), 0, 1e-14);
  EXPECT_NEAR(ls.value(6, 0, 1, 0), 0, 1e-14);
  EXPECT_NEAR(ls.value(6, 0, 0, 0), -1, 1e-14);
  EXPECT_NEAR(ls.value(6, 0, 0, 2), 3, 1e-14);
  EXPECT_NEAR(ls.value(7, 3, 0, 100), 5, 1e-12);  // 3^2 - 2^2
  EXPECT_NEAR(ls.value(7, 0, 1, -4), -3, 1e-12);
}

TEST(LevelSets, CombinationsFollowGmsh) {
  LevelSets ls;
  ls.addPlane(1, {1, 0, 0, 0});  // x
  ls.addPlane(2, {0, 1, 0, 0});  // y
  ls.addCombination(10, LevelSet::Kind::Intersection, {1, 2});
  ls.addCombination(11, LevelSet::Kind::Union, {1, 2});
  ls.addCombination(12, LevelSet::Kind::Cut, {1, 2});
  ls.addCombination(13, LevelSet::Kind::Reverse, {12});
  ls.addCombination(14, LevelSet::Kind::Union, {10, 1});
  EXPECT_DOUBLE_EQ(ls.value(10, -1, 2, 0), 2);   // max
  EXPECT_DOUBLE_EQ(ls.value(11, -1, 2, 0), -1);  // min
  EXPECT_DOUBLE_EQ(ls.value(12, -1, 2, 0), -1);  // max(x, -y)
  EXPECT_DOUBLE_EQ(ls.value(13, -1, 2, 0), 1);
  EXPECT_EQ(ls.primitives(14), (std::vector<int>{1, 2, 1}));
  const double v[3] = {3, -4, -5};
  EXPECT_DOUBLE_EQ(ls.combine(14, v), -5);  // min(max(3, -4), -5)
}

TEST(LevelSets, BadDefinitionsAreErrors) {
  LevelSets ls;
  ls.addPlane(1, {1, 0, 0, 0});
  EXPECT_THROW(ls.addPlane(1, {1, 0, 0, 0}), ScriptError);  // exists
  EXPECT_THROW(ls.addPlane(2, {1, 0, 0}), ScriptError);     // 3 numbers
  EXPECT_THROW(ls.addSphere(3, {0, 0, 0}), ScriptError);
  EXPECT_THROW(ls.addCombination(4, LevelSet::Kind::Union, {1, 9}), ScriptError);  // 9 unknown
  EXPECT_THROW(ls.addMathEval(5, "x +* 2"), ScriptError);
  EXPECT_THROW(ls.get(42), ScriptError);
  ls.addMathEval(6, "x^2 + y^2 - 1");
  EXPECT_DOUBLE_EQ(ls.value(6, 2, 0, 0), 3);
}

// The mesh of data/plate.msh cut by x = 1.5: the file written is Gmsh 4.8's, byte for
// byte (entities and their new tags, "_in"/"_out" groups, "levelset_L1", child lines
// (type 70), level-set lines (type 67), new nodes on the cut).
TEST(CutMesh, PlateIsCutAsGmshCutsIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test::tempDir());
  Script sc("Merge \"" + dataDir() +
            "/plate.msh\";\nLevelset Plane (1) = {1,0,0,-1.5};\nLevelset CutMesh {1};\n" +
            "Mesh.SaveAll = 1;\nSave \"" + (dir / "cut.msh").string() + "\";\n");
  EXPECT_EQ(test::readFile((dir / "cut.msh").string()),
            test::readFile(dataDir() + "/plate_cut_gmsh.msh"));
  const mesh::Mesh& m = sc.s.mesh;
  const mesh::MeshEntity* ls = m.find(1, 8);
  ASSERT_NE(ls, nullptr);
  ASSERT_EQ(ls->blocks.size(), 1u);
  EXPECT_EQ(ls->blocks[0].type, 67);
  EXPECT_EQ(ls->blocks[0].tags, (std::vector<mesh::Tag>{21, 24}));
  ASSERT_EQ(ls->numNodes(), 1u);  // (1.5, 0.5): the ends are on curves 1 and 3
  EXPECT_DOUBLE_EQ(ls->xyz[0], 1.5);
  EXPECT_DOUBLE_EQ(ls->xyz[1], 0.5);
  EXPECT_EQ(m.physicalNames().at({2, 21}), "plate_out");
  EXPECT_EQ(m.physicalNames().at({1, 1}), "levelset_L1");
  fs::remove_all(dir);
}

std::string squareScript() {
  return "Point(1) = {0.1, 0.1, 0.1, 1}; Point(2) = {0.1, 10, 0.1, 1}; Point(3) = {10, 10, 0.1, "
         "1};\n"
         "Point(4) = {10, 0.1, 0.1, 1};\n"
         "Line(1) = {2, 3}; Line(2) = {3, 4}; Line(3) = {4, 1}; Line(4) = {1, 2};\n"
         "Line Loop(5) = {1, 2, 3, 4}; Plane Surface(6) = {5};\n"
         "Physical Line(\"top\") = {1}; Physical Line(\"bottom\") = {3}; Physical Line(\"left\") = "
         "{4};\n"
         "Physical Line(\"right\") = {2}; Physical Surface(\"inside\") = {6};\n"
         "Mesh 2;\n";
}

double length(const mesh::Mesh& m, const mesh::MeshEntity& e, int type) {
  mesh::NodeIndex idx(m);
  double len = 0;
  for (const mesh::ElementBlock& b : e.blocks) {
    if (b.type != type) continue;
    for (size_t i = 0; i < b.size(); ++i) {
      const double *p = idx.xyz(b.nodes[2 * i]), *q = idx.xyz(b.nodes[2 * i + 1]);
      len += std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    }
  }
  return len;
}

// benchmarks/levelset/squareP.geo: Gmsh makes 4 points, 7 curves, 2 surfaces and these
// 9 physical names; the level-set curve spans the square along y = 7.
TEST(CutMesh, SquareCutByAPlane) {
  Script sc(squareScript() +
            "Levelset Plane (1) = {0,1,0,-7};\nLevelset CutMesh {1};\n"
            "Physical Surface(100) = {7};\n");
  const mesh::Mesh& m = sc.s.mesh;
  EXPECT_EQ(m.numEntities(0), 4);
  EXPECT_EQ(m.numEntities(1), 7);
  EXPECT_EQ(m.numEntities(2), 2);
  std::set<int> points;
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == 0) points.insert(e.tag);
  EXPECT_EQ(points, (std::set<int>{1, 4, 5, 6}));  // points 2 and 3 are outside: 5, 6
  std::map<std::pair<int, int>, std::string> names = {
      {{1, 1}, "levelset_L1"}, {{1, 2}, "bottom"},    {{1, 3}, "left_in"},
      {{1, 4}, "right_in"},    {{1, 5}, "top"},       {{1, 6}, "right_out"},
      {{1, 7}, "left_out"},    {{2, 5}, "inside_in"}, {{2, 6}, "inside_out"}};
  EXPECT_EQ(m.physicalNames(), names);
  const mesh::MeshEntity* cut = m.find(1, 1);
  ASSERT_NE(cut, nullptr);
  EXPECT_NEAR(length(m, *cut, 67), 9.9, 1e-9);
  for (size_t i = 0; i < cut->numNodes(); ++i) EXPECT_NEAR(cut->xyz[3 * i + 1], 7, 1e-12);
  // curve 2 (x = 10, from y = 10 down to 0.1) is split at y = 7
  EXPECT_NEAR(length(m, *m.find(1, 2), 1) + length(m, *m.find(1, 2), 70), 6.9, 1e-9);
  EXPECT_NEAR(length(m, *m.find(1, 6), 1) + length(m, *m.find(1, 6), 70), 3.0, 1e-9);
  // every triangle kept is on its side
  mesh::NodeIndex idx(m);
  for (int s : {6, 7}) {
    const mesh::MeshEntity* e = m.find(2, s);
    ASSERT_NE(e, nullptr);
    ASSERT_GT(e->numElements(), 10u);
    for (mesh::Tag n : e->blocks.at(0).nodes)
      EXPECT_TRUE(s == 6 ? idx.xyz(n)[1] <= 7 : idx.xyz(n)[1] >= 7);
  }
  // the script goes on with a new model: its groups apply to the cut entities
  sc.s.meshTo(0);
  EXPECT_EQ(m.find(2, 7)->physicals, (std::vector<int>{6, 100}));
}

// carreTri.geo's intersection of a plane and a sphere: a curve for each primitive (tags
// 1 and 3), the original curves all outside (5 to 8, groups 401 to 404).
TEST(CutMesh, IntersectionMakesOneCurvePerPrimitive) {
  Script sc(
      "Point(1) = {-1,-1,0,0.2}; Point(2) = {-1,1,0,0.2}; Point(3) = {1,1,0,0.2}; Point(4) = "
      "{1,-1,0,0.2};\n"
      "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};\n"
      "Line Loop(5) = {1,2,3,4}; Plane Surface(6) = {5};\n"
      "Physical Line(100) = {1}; Physical Line(200) = {2}; Physical Line(300) = {3}; Physical "
      "Line(400) = {4};\n"
      "Mesh 2;\n"
      "Levelset Plane (1) = {0,-1,0,0.22};\nLevelset Sphere (3) = {{0,0,0},0.75};\n"
      "Levelset Intersection (10) = {1,3};\nLevelset CutMeshTri {10};\n");
  const mesh::Mesh& m = sc.s.mesh;
  std::vector<std::pair<int, int>> tags;
  for (const mesh::MeshEntity& e : m.entities()) tags.push_back({e.dim, e.tag});
  EXPECT_EQ(tags, (std::vector<std::pair<int, int>>{{0, 5},
                                                    {0, 6},
                                                    {0, 7},
                                                    {0, 8},
                                                    {1, 1},
                                                    {1, 3},
                                                    {1, 5},
                                                    {1, 6},
                                                    {1, 7},
                                                    {1, 8},
                                                    {2, 6},
                                                    {2, 7}}));
  EXPECT_EQ(m.find(1, 5)->physicals, (std::vector<int>{401}));
  EXPECT_TRUE(m.find(1, 1)->physicals.empty());  // the surface had no group
  mesh::NodeIndex idx(m);
  for (mesh::Tag n : m.find(1, 1)->blocks.at(0).nodes) EXPECT_NEAR(idx.xyz(n)[1], 0.22, 1e-12);
  for (mesh::Tag n : m.find(1, 3)->blocks.at(0).nodes) {
    const double* x = idx.xyz(n);
    EXPECT_NEAR(std::hypot(x[0], x[1]), 0.75, 0.01);  // on the edges, where the interpolant is zero
    EXPECT_GE(x[1], 0.22 - 1e-12);
  }
  EXPECT_NEAR(length(m, *m.find(1, 1), 67), 2 * std::sqrt(0.75 * 0.75 - 0.22 * 0.22), 0.01);
}

TEST(CutMesh, Errors) {
  EXPECT_NE(errorOf(squareScript() + "Levelset CutMesh {3};").find("Unknown levelset (3)"),
            std::string::npos);
  EXPECT_NE(errorOf("Point(1)={0,0,0,0.5}; Point(2)={1,0,0,0.5}; Line(1)={1,2};\n"
                    "Extrude {0,1,0} { Curve{1}; Layers{2}; Recombine; }\n"
                    "Extrude {0,0,1} { Surface{5}; Layers{2}; Recombine; }\nMesh 3;\n"
                    "Levelset Plane (1) = {1,0,0,-0.5};\nLevelset CutMesh {1};")
                .find("Levelset cut of volume meshes (volume 1) is not implemented yet"),
            std::string::npos);
  EXPECT_NE(errorOf("Levelset Cone (1) = {{0,0,0},{0,0,1},0.5};")
                .find("'Levelset Cone' is not implemented yet"),
            std::string::npos);
}

}  // namespace
}  // namespace geovm
