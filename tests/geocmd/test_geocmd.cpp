// Tests of the geometry command natives (stdlib/geo_*.cpp) and of the calling
// convention between lang/compiler_commands.cpp and stdlib/command_args.h: scripts are
// run on a session, then the session's model is inspected.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/runner.h"
#include "mesh/io/mesh_io.h"
#include "stdlib/command_args.h"
#include "stdlib/model_binding.h"
#include "stdlib/session.h"
#include "tests/support/process.h"

namespace geovm::stdlib {
namespace {

struct Script {
  Log log;
  Session s{log};
  lang::Runner runner{s.vm, log};
  explicit Script(const std::string& code) {
    log.setVerbosity(1);
    runner.runString(code, "test.geo");
  }
};

std::string square() {
  return "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {1,1,0,0.1}; Point(4) = "
         "{0,1,0,0.1};\n"
         "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};\n"
         "Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};\n";
}

TEST(CommandArgs, DecodesTheDescriptor) {
  // the tag, the args (folded into one list), the Point item's list, the clause's value
  std::vector<vm::Value> v = {
      vm::Value(3.), vm::Value::makeNumList({1, 2}), vm::Value::makeNumList({0, 0, 1}),
      vm::Value(1.2),
      vm::Value::makeStr(
          "PExtrude|M1|T1|A=|[|IPoint1|IRecombine-|D|[|ICurve*|]|]|KUsing Progression1")};
  CommandArgs c = decodeCommand(v);
  EXPECT_EQ(c.phrase, "Extrude");
  EXPECT_EQ(c.mode, 1);
  ASSERT_EQ(c.tags.size(), 1u);
  EXPECT_EQ(c.tags.item(0).num(), 3);
  EXPECT_TRUE(c.args.flat);
  EXPECT_EQ(c.args.nums("t"), (std::vector<double>{1, 2}));
  ASSERT_EQ(c.blocks.size(), 1u);
  ASSERT_EQ(c.blocks[0].size(), 3u);
  EXPECT_EQ(c.blocks[0][0].kind, "Point");
  EXPECT_EQ(c.blocks[0][0].list.ints("t"), (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(c.blocks[0][1].kind, "Recombine");
  EXPECT_TRUE(c.blocks[0][2].duplicata);
  ASSERT_EQ(c.blocks[0][2].nested.size(), 1u);
  EXPECT_TRUE(c.blocks[0][2].nested[0].list.all);
  ASSERT_NE(c.clause("Using Progression"), nullptr);
  EXPECT_EQ(c.clause("Using Progression")->args.nums("t"), (std::vector<double>{1.2}));
  // a descriptor that does not match the values is a compiler bug, reported as such
  std::vector<vm::Value> bad = {vm::Value::makeStr("PPoint|M0|T1")};
  EXPECT_THROW(decodeCommand(bad), ScriptError);
}

TEST(GeoNatives, MeshingAttributes) {
  Script t(square() +
           "Transfinite Curve{1, -3} = 11 Using Progression 1.2;\n"
           "Transfinite Curve{2} = 5 Using Bump 0.3;\n"
           "Transfinite Surface{1} = {1, 2, 3, 4} Alternate;\n"
           "Recombine Surface{1} = 30;\n"
           "MeshAlgorithm Surface{1} = 8;\n"
           "Smoother Surface{1} = 4;\n"
           "MeshSize{1, 2} = 0.05;\n"
           "Point(5) = {0.5, 0.5, 0};\n"
           "Point{5} In Surface{1};\n"
           "ReverseMesh Curve{4};\n");
  const geo::Model& m = t.s.model;
  ASSERT_TRUE(m.attributes().curve(1).transfinite.has_value());
  EXPECT_EQ(m.attributes().curve(1).transfinite->numPoints, 11);
  EXPECT_EQ(m.attributes().curve(1).transfinite->distribution, 1);
  EXPECT_DOUBLE_EQ(m.attributes().curve(1).transfinite->coef, 1.2);
  EXPECT_EQ(m.attributes().curve(3).transfinite->distribution, -1);  // set on the reversed curve
  EXPECT_EQ(m.attributes().curve(2).transfinite->distribution, 2);
  ASSERT_TRUE(m.attributes().surface(1).transfinite.has_value());
  EXPECT_EQ(m.attributes().surface(1).transfinite->arrangement, "Alternate");
  EXPECT_EQ(m.attributes().surface(1).transfinite->corners, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_TRUE(m.attributes().surface(1).recombine);
  EXPECT_DOUBLE_EQ(m.attributes().surface(1).recombineAngle, 30);
  EXPECT_EQ(m.attributes().surface(1).meshAlgorithm, 8);
  EXPECT_EQ(m.attributes().surface(1).smoothing, 4);
  EXPECT_DOUBLE_EQ(m.point(1).lc, 0.05);
  EXPECT_DOUBLE_EQ(m.point(3).lc, 0.1);
  EXPECT_TRUE(m.attributes().curve(4).reverseMesh);
  auto emb = m.attributes().embedded().find({2, 1});
  ASSERT_NE(emb, m.attributes().embedded().end());
  ASSERT_EQ(emb->second.size(), 1u);
  EXPECT_EQ(emb->second[0], (geo::DimTag{0, 5}));
}

TEST(GeoNatives, PeriodicWithTranslation) {
  Script t(square() + "Periodic Curve{3} = {1} Translate{0, 1, 0};\n");
  ASSERT_EQ(t.s.model.attributes().periodic().size(), 1u);
  const geo::PeriodicLink& p = t.s.model.attributes().periodic()[0];
  EXPECT_EQ(p.slave, 3);
  EXPECT_EQ(p.master, 1);
  ASSERT_EQ(p.affine.size(), 16u);
  EXPECT_EQ(p.affine[7], 1);  // the y translation
  EXPECT_EQ(p.affine[3], 0);
}

TEST(GeoNatives, SettingsComeFromOptions) {
  Script t(
      "Geometry.ExtrudeReturnLateralEntities = 0;\n"
      "Point(1) = {0,0,0}; Point(2) = {1,0,0}; Line(1) = {1,2};\n"
      "out[] = Extrude{0,1,0}{ Curve{1}; };\n"
      "n = #out[];\n");
  EXPECT_EQ(t.s.vm.lookup("n")->num(), 2);  // top and surface, no laterals
  EXPECT_FALSE(geoSettings(t.s).extrudeReturnLateral);
  EXPECT_EQ(writeSettings(t.s).mshVersion, 4.1);
}

TEST(GeoNatives, ErrorsCarryTheScriptLocation) {
  Log log;
  log.setVerbosity(0);
  Session s(log);
  lang::Runner r(s.vm, log);
  try {
    r.runString("Point(1) = {0,0,0};\n  Line(1) = {1, 9};\n", "bad.geo");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Unknown point 9 in line 1");
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_EQ(e.loc().column, 3);
  }
}

// -0 writes the model as a script (NAME.geo_unrolled, as gmsh 4.8.4), -0 -o x.msh the
// entities only, -1 the 1D mesh, as MSH 4.1 (read back here).
TEST(GeoDriver, BatchOutput) {
  namespace fs = std::filesystem;
  fs::path dir = test::tempDir();
  {
    std::ofstream f(dir / "sq.geo");
    f << square() << "Physical Curve(\"bottom\") = {1};\n";
  }
  const std::string bin = GEOVM_BIN, geo = (dir / "sq.geo").string();
  auto r0 = test::run(bin + " " + geo + " -0");
  ASSERT_EQ(r0.status, 0) << r0.err;
  ASSERT_TRUE(fs::exists(dir / "sq.geo_unrolled"));  // Gmsh's default name and format
  EXPECT_FALSE(fs::exists(dir / "sq.msh"));
  auto rb = test::run(bin + " " + (dir / "sq.geo_unrolled").string() + " -0 -o " +
                      (dir / "zero.msh").string());
  ASSERT_EQ(rb.status, 0) << rb.err;
  mesh::Mesh m0;
  mesh::readMesh(m0, (dir / "zero.msh").string());
  EXPECT_EQ(m0.numEntities(0), 4);
  EXPECT_EQ(m0.numEntities(1), 4);
  EXPECT_EQ(m0.numEntities(2), 1);
  EXPECT_EQ(m0.numElements(), 0u);
  auto r1 = test::run(bin + " " + geo + " -1 -save_all -o " + (dir / "one.msh").string());
  ASSERT_EQ(r1.status, 0) << r1.err;
  mesh::Mesh m1;
  mesh::readMesh(m1, (dir / "one.msh").string());
  EXPECT_EQ(m1.numElements(), 4u + 40u);  // 4 points, 10 segments per side (size 0.1)
  EXPECT_EQ(m1.physicalNames().at({1, 1}), "bottom");
  auto r2 = test::run(bin + " " + geo + " -2 -save_all -o " + (dir / "two.msh").string());
  ASSERT_EQ(r2.status, 0) << r2.err;
  mesh::Mesh m2;
  mesh::readMesh(m2, (dir / "two.msh").string());
  ASSERT_NE(m2.find(2, 1), nullptr);
  EXPECT_GT(m2.find(2, 1)->numElements(), 100u);  // about 1 / (sqrt(3)/4 0.1^2) = 231 triangles
  // -3 on a model without volumes writes its 2D mesh, as Gmsh.
  auto r3 = test::run(bin + " " + geo + " -3 -o " + (dir / "three.msh").string());
  ASSERT_EQ(r3.status, 0) << r3.err;
  mesh::Mesh m3;
  mesh::readMesh(m3, (dir / "three.msh").string());
  EXPECT_EQ(m3.numElements(), 10u);  // only the physical curve's 10 lines (no -save_all)
  // A volume that cannot be meshed (its surface loop is open) stops -3 before anything
  // is written.
  {
    std::ofstream f(dir / "tet.geo");
    f << "Point(1) = {0,0,0,0.5}; Point(2) = {1,0,0,0.5}; Point(3) = {0,1,0,0.5};\n"
         "Point(4) = {0,0,1,0.5}; Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,1};\n"
         "Line(4) = {1,4}; Line(5) = {2,4}; Line(6) = {3,4};\n"
         "Curve Loop(1) = {1,2,3}; Plane Surface(1) = {1};\n"
         "Curve Loop(2) = {1,5,-4}; Plane Surface(2) = {2};\n"
         "Curve Loop(3) = {2,6,-5}; Plane Surface(3) = {3};\n"
         "Curve Loop(4) = {3,4,-6}; Plane Surface(4) = {4};\n"
         "Surface Loop(1) = {1,2,3}; Volume(1) = {1};\n";
  }
  auto r4 =
      test::run(bin + " " + (dir / "tet.geo").string() + " -3 -o " + (dir / "four.msh").string());
  EXPECT_EQ(r4.status, 1);
  EXPECT_NE(r4.err.find("3D meshing of volume 1 made no tetrahedra"), std::string::npos) << r4.err;
  EXPECT_FALSE(fs::exists(dir / "four.msh"));  // never a partial mesh
  fs::remove_all(dir);
}

// The top of a layered extrusion copies its source curve's mesh (as Gmsh), whatever
// the sizes at its points.
TEST(GeoMesh, ExtrudedTopCopiesTheSourceMesh) {
  Script t(
      "Point(1) = {0,0,0,0.01}; Point(2) = {1,0,0,0.01}; Line(1) = {1,2};\n"
      "Transfinite Curve{1} = 6;\n"
      "e[] = Extrude{0,1,0}{ Curve{1}; Layers{3}; };\n"
      "top = e[0];\n");
  t.s.meshTo(1);
  int top = int(t.s.vm.lookup("top")->num());
  const mesh::MeshEntity* src = t.s.mesh.find(1, 1);
  const mesh::MeshEntity* copy = t.s.mesh.find(1, top);
  ASSERT_TRUE(src && copy);
  EXPECT_EQ(src->numElements(), 5u);
  EXPECT_EQ(copy->numElements(), 5u);
  // the lateral curves have the 3 layers
  const mesh::MeshEntity* lateral = t.s.mesh.find(1, int(t.s.vm.lookup("e")->numList()[2]));
  ASSERT_TRUE(lateral);
  EXPECT_EQ(lateral->numElements(), 3u);
}

// Homology requests are recorded with their dimensions and groups (computed, in Gmsh,
// after meshing; PolarSphere creates no entity).
TEST(GeoCommands, RecordsHomologyRequests) {
  Script t(
      "Point(1) = {0,0,0}; Point(2) = {1,0,0}; Line(1) = {1,2};\n"
      "Physical Curve(7) = {1}; Physical Point(8) = {2};\n"
      "Homology ({0, 1}) {{7}, {8}};\n"
      "Cohomology {{7}, {8}};\n"
      "Betti;\n"
      "PolarSphere(1) = {1, 2};\n");
  const auto& r = t.s.model.attributes().homologyRequests();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].type, "Homology");
  EXPECT_EQ(r[0].dims, (std::vector<int>{0, 1}));
  EXPECT_EQ(r[0].domain, (std::vector<int>{7}));
  EXPECT_EQ(r[0].subdomain, (std::vector<int>{8}));
  EXPECT_TRUE(r[0].split);
  EXPECT_EQ(r[1].type, "Cohomology");
  // the outer braces are syntax, as in Gmsh's grammar: two lists
  EXPECT_EQ(r[1].domain, (std::vector<int>{7}));
  EXPECT_EQ(r[1].subdomain, (std::vector<int>{8}));
  EXPECT_TRUE(r[1].split);
  EXPECT_EQ(r[2].type, "Betti");
  EXPECT_TRUE(r[2].domain.empty() && r[2].dims.empty());
  EXPECT_EQ(t.s.model.currentSurface(), 1);
  EXPECT_EQ(t.s.model.tags(2).size(), 0u);
  EXPECT_EQ(t.s.model.tags(0).size(), 2u);
}

}  // namespace
}  // namespace geovm::stdlib
