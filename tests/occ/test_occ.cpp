// Tests of the OpenCASCADE kernel (geometry/occ/) run through scripts on a session:
// the tags Gmsh's bookkeeping gives after booleans, transformations and deletions,
// measures of the primitive solids, boundaries, STEP/BREP round trips, and the clear
// errors of failing commands. Expected numbers come from gmsh 4.8.4 runs of the same
// scripts (`gmsh -0 file.geo`, Printf output), as noted at each test.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "lang/runner.h"
#include "stdlib/model_binding.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

struct Script {
  Log log;
  Session s{log};
  lang::Runner runner{s.vm, log};
  std::vector<std::string> printed;
  explicit Script(const std::string& code) {
    log.setVerbosity(1);
    runner.setDataFileHandler([this](const std::string& p) { s.mergeDataFile(p); });
    runner.runString("SetFactory(\"OpenCASCADE\");\n" + code, "test.geo");
  }
  const vm::Value& var(const std::string& name) {
    const vm::Value* v = s.vm.lookup(name);
    if (!v) throw std::runtime_error("undefined variable " + name);
    return *v;
  }
  double num(const std::string& name) { return var(name).toNumVector().at(0); }
  std::vector<double> list(const std::string& name) { return var(name).toNumVector(); }
};

// The script of t1.geo (see the file comment), run by gmsh 4.8.4.
const char* kFragments =
    "Box(1) = {0,0,0, 1,1,1};\n"
    "Box(2) = {0,0,0, 0.5,0.5,0.5};\n"
    "BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };\n"
    "Cylinder(4) = {0.5,0.5,-0.5, 0,0,2, 0.2};\n"
    "f() = BooleanFragments{ Volume{3}; Delete; }{ Volume{4}; Delete; };\n";

TEST(OccBooleans, FragmentsKeepGmshsTags) {
  Script t(kFragments);
  // gmsh 4.8.4: "frag 4: 1 2 3" (then 4), "counts 22 36 19 4"
  EXPECT_EQ(t.list("f"), (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(t.s.occ.tags(0).size(), 22u);
  EXPECT_EQ(t.s.occ.tags(1).size(), 36u);
  EXPECT_EQ(t.s.occ.tags(2).size(), 19u);
  EXPECT_EQ(t.s.occ.tags(3), (std::vector<int>{1, 2, 3, 4}));
  // gmsh 4.8.4: "vol 1 0.7650442571" ... "vol 4 0.07853981634"
  const double vol[] = {0.7650442571, 0.1099557429, 0.06283185307, 0.07853981634};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(t.s.occ.mass(3, i + 1), vol[i], 1e-9) << "volume " << i + 1;
}

TEST(OccBooleans, DifferenceWithExplicitTagAndUnion) {
  Script t(std::string(kFragments) +
           "Sphere(10) = {5,0,0, 1};\n"
           "Torus(11) = {10,0,0, 2, 0.5};\n"
           "u() = BooleanUnion{ Volume{10}; Delete; }{ Volume{11}; Delete; };\n"
           "n = newv;\n");
  // gmsh 4.8.4: "u 10 11 n 42" (two disjoint solids keep their tags; newv follows
  // the highest tag of any dimension, Geometry.OldNewReg = 1).
  EXPECT_EQ(t.list("u"), (std::vector<double>{10, 11}));
  EXPECT_EQ(t.num("n"), 42);
}

TEST(OccBooleans, KeptInputsWithoutDelete) {
  Script t(
      "Box(1) = {0,0,0, 1,1,1}; Box(2) = {0.5,0,0, 1,1,1};\n"
      "v() = BooleanIntersection{ Volume{1}; }{ Volume{2}; };\n");
  // gmsh 4.8.4: "v 3 nv 3": without Delete both inputs stay; the intersection is new.
  EXPECT_EQ(t.list("v"), (std::vector<double>{3}));
  EXPECT_EQ(t.s.occ.tags(3), (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(t.s.occ.mass(3, 3), 0.5, 1e-12);
}

TEST(OccSolids, MeasuresMatchGmsh) {
  Script t(
      "Sphere(10) = {5,0,0, 1};\n"
      "Torus(11) = {10,0,0, 2, 0.5};\n"
      "Cone(12) = {15,0,0, 0,0,1, 1, 0.5};\n"
      "Wedge(13) = {20,0,0, 1,1,1, 0.5};\n"
      "Rectangle(120) = {0,5,0, 2,1, 0.25};\n"
      "b() = Boundary{Volume{12};};\n"
      "c() = CenterOfMass Volume{13};\n"
      "m = Mass Surface{b(0)};\n");
  // gmsh 4.8.4: "sphere 4.188790205 torus 9.869604401 cone 1.832595715 wedge 0.75"
  EXPECT_NEAR(t.s.occ.mass(3, 10), 4.188790205, 1e-8);
  EXPECT_NEAR(t.s.occ.mass(3, 11), 9.869604401, 1e-8);
  EXPECT_NEAR(t.s.occ.mass(3, 12), 1.832595715, 1e-8);
  EXPECT_NEAR(t.s.occ.mass(3, 13), 0.75, 1e-12);
  // gmsh 4.8.4: "rrect 1.946349541", "b 3 4 5 m 5.268611048",
  // "wedge com 20.38888889 0.4444444444 0.5"
  EXPECT_NEAR(t.s.occ.mass(2, 120), 1.946349541, 1e-8);
  EXPECT_EQ(t.list("b"), (std::vector<double>{3, 4, 5}));
  EXPECT_NEAR(t.num("m"), 5.268611048, 1e-8);
  std::vector<double> c = t.list("c");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0], 20.38888889, 1e-7);
  EXPECT_NEAR(c[1], 0.4444444444, 1e-9);
  EXPECT_NEAR(c[2], 0.5, 1e-9);
}

TEST(OccSolids, BoxBoundaryAndBoundingBox) {
  Script t(
      "Box(1) = {0,0,0, 1,2,3};\n"
      "s() = Boundary{Volume{1};};\n"
      "c() = Boundary{Surface{1};};\n"
      "p() = PointsOf{Volume{1};};\n"
      "bb() = BoundingBox Volume{1};\n"
      "cb() = CombinedBoundary{Surface{1,2};};\n");
  // gmsh 4.8.4: "s 1 2 3 4 5 6", "c 1 2 -3 -4 np 8 ncb 8"
  EXPECT_EQ(t.list("s"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(t.list("c"), (std::vector<double>{1, 2, -3, -4}));
  EXPECT_EQ(t.list("p").size(), 8u);
  // OCCT's boxes are widened by the shapes' tolerance (gmsh prints -1e-07 too).
  std::vector<double> bb = t.list("bb");
  ASSERT_EQ(bb.size(), 6u);
  EXPECT_NEAR(bb[0], -1e-7, 1e-12);
  EXPECT_NEAR(bb[5], 3 + 1e-7, 1e-12);
  // Faces x = 0 and x = 1 share no curve: their combined boundary has all 8 curves.
  EXPECT_EQ(t.list("cb").size(), 8u);
}

TEST(OccTags, ElementaryEntitiesAndDeletion) {
  Script t(
      "Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};\n"
      "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};\n"
      "Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};\n"
      "e() = Extrude{0,0,1}{ Surface{1}; };\n"
      "d() = Translate{2,0,0}{ Duplicata{ Volume{1}; } };\n"
      "Delete{ Volume{1}; }\n"
      "n2 = newv;\n");
  // gmsh 4.8.4: "e 6 1 2 3 4 5 d 2 n2 25", "ns 12 nv 1": the extrusion returns the
  // top surface, the volume, then the 4 sides.
  EXPECT_EQ(t.list("e"), (std::vector<double>{6, 1, 2, 3, 4, 5}));
  EXPECT_EQ(t.list("d"), (std::vector<double>{2}));
  EXPECT_NEAR(t.s.occ.mass(3, 2), 1.0, 1e-12);
  // A non-recursive Delete keeps the surfaces of volume 1.
  EXPECT_EQ(t.s.occ.tags(3), (std::vector<int>{2}));
  EXPECT_TRUE(t.s.occ.has(2, 1));
  EXPECT_EQ(t.s.occ.tags(2).size(), 12u);
  EXPECT_EQ(t.num("n2"), 25);
}

TEST(OccFiles, BrepAndStepRoundTrip) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "geovm_occ_test";
  std::filesystem::create_directories(dir);
  for (const char* ext : {"brep", "step"}) {
    std::string f = (dir / (std::string("cyl.") + ext)).string();
    {
      Script w("Cylinder(1) = {0,0,0, 0,0,2, 0.5};\nSave \"" + f + "\";\n");
      ASSERT_TRUE(std::filesystem::exists(f)) << f;
    }
    Script r("Merge \"" + f + "\";\nv() = Volume{:};\n");
    EXPECT_EQ(r.list("v"), (std::vector<double>{1})) << ext;
    EXPECT_NEAR(r.s.occ.mass(3, 1), M_PI * 0.25 * 2, 1e-6) << ext;
    EXPECT_EQ(r.s.occ.tags(2).size(), 3u) << ext;
  }
  // Geometry.OCCTargetUnit converts a STEP file's millimetres to metres: gmsh 4.8.4 prints
  // 1.570796327e-09 for the volume of this cylinder (saved by gmsh) read back so.
  const std::string f = (dir / "cyl.step").string();
  Script m("Geometry.OCCTargetUnit = \"M\";\nv() = ShapeFromFile(\"" + f + "\");\n");
  EXPECT_NEAR(m.s.occ.mass(3, 1), 1.570796327e-09, 1e-17);
  std::filesystem::remove_all(dir);
}

TEST(OccMesh, CurvesMeshedAsGmsh) {
  Script t("Box(1) = {0,0,0, 1,2,3};\n");
  t.s.meshTo(1);
  // gmsh 4.8.4 -1 on this box: 68 nodes (8 points, 12 curves), 27 entities.
  EXPECT_EQ(t.s.mesh.numNodes(), 68u);
  EXPECT_EQ(t.s.mesh.entities().size(), 27u);
  const mesh::MeshEntity* c = t.s.mesh.find(1, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_GT(c->numElements(), 1u);
}

// The kernel read through geo::Kernel (the interface the meshers and the
// kernel-independent operations use). gmsh 4.8.4 on this script: Boundary{Surface{1};}
// = {1, 2, 3, 4}; Boundary{Surface{2};} = {5} (one closed curve); Boundary{Curve{-2};}
// = {3, 2}; BoundingBox Curve{5} = {2.5, -0.5, 0, 3.5, 0.5, 0} (up to 1e-7).
TEST(OccKernelInterface, TopologyAndShapesAsGmsh) {
  Script t("Rectangle(1) = {0, 0, 0, 1, 2};\nDisk(2) = {3, 0, 0, 0.5};\n");
  t.s.occ.synchronize();
  const geo::Kernel& k = t.s.occ;
  EXPECT_EQ(k.kernelName(), "OpenCASCADE");
  EXPECT_EQ(k.entityTags(1), (std::vector<int>{1, 2, 3, 4, 5}));
  std::vector<int> b;
  for (const geo::DimTag& d : geo::boundary(k, {{2, 1}}, false)) b.push_back(d.tag);
  EXPECT_EQ(b, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_EQ(k.surfaceWires(2).size(), 1u);
  EXPECT_EQ(std::abs(k.surfaceWires(2)[0].at(0)), 5);
  EXPECT_EQ(k.curveEndPoints(-2), std::make_pair(3, 2));
  const geo::BoundingBox box = k.entityBox(1, 5);
  EXPECT_NEAR(box.min.x(), 2.5, 1e-6);
  EXPECT_NEAR(box.max.y(), 0.5, 1e-6);
  EXPECT_EQ(k.curveForm(1), geo::CurveForm::Line);
  EXPECT_EQ(k.curveForm(5), geo::CurveForm::Conic);
  // Curve 2 runs from point 2 to point 3; reversed, from 3 to 2 over the same range.
  const auto c = k.curveShape(2), r = k.curveShape(-2);
  const geo::ParamRange range = c->range();
  EXPECT_NEAR((c->point(range.min) - k.pointPosition(2)).norm(), 0., 1e-12);
  EXPECT_NEAR((r->point(range.min) - k.pointPosition(3)).norm(), 0., 1e-12);
  EXPECT_NEAR((r->d1(range.min) + c->d1(range.max)).norm(), 0., 1e-12);
  geo::Vec3 at;
  const double u = c->project(geo::Vec3(2, 1, 0), &at);
  EXPECT_NEAR((at - geo::Vec3(1, 1, 0)).norm(), 0., 1e-9);
  EXPECT_NEAR((c->point(u) - at).norm(), 0., 1e-12);
  const auto s = k.surfaceShape(1);
  EXPECT_TRUE(s->planar());
  const Eigen::Vector2d uv = s->project(geo::Vec3(0.25, 0.5, 1));
  EXPECT_NEAR((s->point(uv[0], uv[1]) - geo::Vec3(0.25, 0.5, 0)).norm(), 0., 1e-9);
  EXPECT_NEAR(std::abs(s->normal(uv[0], uv[1]).z()), 1., 1e-12);
  // geo::Kernel's defaults for what only the built-in kernel knows: the forms from
  // planarity, no move of points by meshing.
  EXPECT_EQ(k.surfaceForm(1), geo::SurfaceForm::Plane);
  EXPECT_FALSE(k.boundaryLayerEntity(0, 1));
  try {
    t.s.occ.setPointPosition(1, geo::Vec3(1, 1, 1));
    ADD_FAILURE() << "an OpenCASCADE point was moved";
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Point 1 of the OpenCASCADE kernel cannot be moved by meshing");
  }
}

// A point whose foot on the face's surface falls outside the face's parameter bounds
// projects on the closest point of the bounds' sides (not on a corner: points beyond the
// same side stay apart). Exact distances: the rectangle's side x = 1 and the cylinder's
// top rim z = 1 (Gmsh's OCCFace projection gives these points too, geometry alone).
TEST(OccKernelInterface, ProjectionOutsideTheFaceGoesToTheClosestSidePoint) {
  Script t(
      "Rectangle(1) = {0, 0, 0, 1, 2};\n"
      "Cylinder(2) = {3, 0, 0, 0, 0, 1, 0.5};\n");
  t.s.occ.synchronize();
  const geo::Kernel& k = t.s.occ;
  auto foot = [&](int face, const geo::Vec3& p) {
    const auto s = k.surfaceShape(face);
    const Eigen::Vector2d uv = s->project(p);
    return s->point(uv[0], uv[1]);
  };
  const geo::Vec3 a = foot(1, geo::Vec3(2, 0.5, 1)), b = foot(1, geo::Vec3(2, 1.5, 1));
  EXPECT_NEAR((a - geo::Vec3(1, 0.5, 0)).norm(), 0., 1e-9);
  EXPECT_NEAR((b - geo::Vec3(1, 1.5, 0)).norm(), 0., 1e-9);
  EXPECT_NEAR((a - geo::Vec3(2, 0.5, 1)).norm(), std::sqrt(2.), 1e-9);
  // The cylinder's side (surface 2 of the solid: bottom, side, top are 3 faces).
  int side = 0;
  for (int f : k.entityTags(2))
    if (k.surfaceTypeName(f) == "Cylinder") side = f;
  ASSERT_GT(side, 0);
  const geo::Vec3 c = foot(side, geo::Vec3(3.5, 0, 3)), d = foot(side, geo::Vec3(3, 0.5, 3));
  EXPECT_NEAR((c - geo::Vec3(3.5, 0, 1)).norm(), 0., 1e-9);
  EXPECT_NEAR((d - geo::Vec3(3, 0.5, 1)).norm(), 0., 1e-9);
  EXPECT_NEAR((c - geo::Vec3(3.5, 0, 3)).norm(), 2., 1e-9);
  EXPECT_GT((c - d).norm(), 0.7);  // not the same corner
  // Inside the bounds, OCCT's extremum as before.
  EXPECT_NEAR((foot(side, geo::Vec3(3, 1, 0.5)) - geo::Vec3(3, 0.5, 0.5)).norm(), 0., 1e-9);
}

// Mesh attributes reach the kernel's curves (the session's tables, keyed by (dim, tag)).
// gmsh 4.8.4 -1: 27 nodes; curve 1 has 5 inner nodes, curve 3 2, curves 2 and 4 8.
TEST(OccMesh, TransfiniteCurvesAsGmsh) {
  Script t(
      "Rectangle(1) = {0, 0, 0, 1, 2};\n"
      "Transfinite Curve{1} = 7;\n"
      "Transfinite Curve{3} = 4 Using Progression 1.5;\n");
  EXPECT_EQ(t.log.warningCount(), 0);
  t.s.meshTo(1);
  EXPECT_EQ(t.s.mesh.numNodes(), 27u);
  EXPECT_EQ(t.s.mesh.find(1, 1)->nodeTags.size(), 5u);
  EXPECT_EQ(t.s.mesh.find(1, 3)->nodeTags.size(), 2u);
  EXPECT_EQ(t.s.mesh.find(1, 2)->nodeTags.size(), 8u);
}

// `Delete Physicals` removes the groups but not their names, which Gmsh's model keeps
// and writes: gmsh 4.8.4 -0 writes the four names "my surface" (2 2), "nothing" (2 3),
// "my volume" (3 1) and "new" (3 4) for this script.
TEST(OccPhysicals, DeletedGroupsKeepTheirNames) {
  Script t(
      "Box(1) = {0,0,0, 1,1,1};\nPhysical Volume(\"my volume\") = 1;\n"
      "Physical Surface(\"my surface\") = {2, 3};\nPhysical Surface(\"nothing\") = {99};\n"
      "Delete Physicals;\nPhysical Volume(\"new\") = 1;\n");
  t.s.meshTo(0);
  const std::map<std::pair<int, int>, std::string> expected = {
      {{2, 2}, "my surface"}, {{2, 3}, "nothing"}, {{3, 1}, "my volume"}, {{3, 4}, "new"}};
  EXPECT_EQ(t.s.mesh.physicalNames(), expected);
  size_t grouped = 0;  // only volume 1 is in a group
  for (const mesh::MeshEntity& e : t.s.mesh.entities()) grouped += !e.physicals.empty();
  EXPECT_EQ(grouped, 1u);
}

// Runs a script expected to fail and returns the error's message.
std::string failure(const std::string& code) {
  try {
    Script t(code);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(OccErrors, ClearMessagesNotCrashes) {
  EXPECT_EQ(failure("BooleanUnion{ Volume{1}; }{ Volume{2}; }"),
            "BooleanUnion: unknown OpenCASCADE volume 1");
  EXPECT_EQ(failure("Box(1) = {0,0,0, 1,1,1}; Box(1) = {0,0,0, 2,2,2};"),
            "OpenCASCADE volume with tag 1 already exists");
  EXPECT_EQ(failure("Box(1) = {0,0,0, 1,0,1};"), "Box: degenerate box (a side of length 0)");
  // A fillet larger than the box: OCCT fails, the command says so.
  std::string f = failure("Box(1) = {0,0,0, 1,1,1}; f() = Fillet{1}{1}{5};");
  EXPECT_EQ(f.rfind("Fillet: ", 0), 0u) << f;
  EXPECT_EQ(
      failure("Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {2,0,0}; Line(1) = {1,2,3};"),
      "Line: an OpenCASCADE line joins 2 points, not 3 (polylines are not supported, as in Gmsh)");
}

// Nurbs with this kernel: the knot sequence's repeats are multiplicities, the Order the
// degree; an unclamped curve gets new end points. gmsh 4.8.4 prints "2.488653526 2" for
// the two lengths, "[0]5 [1]6" for the third curve's points, 1.623225033 for its length,
// and refuses 3 points with knots {0,0,1,1} of order 2.
TEST(OccCurves, NurbsAsGmsh) {
  Script t(
      "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {1,1,0,0.1};\n"
      "Point(4) = {0,1,0,0.1};\n"
      "Nurbs(1) = {1,2,3,4} Knots {0,0,0, 0.5, 1,1,1} Order 2;\n"
      "Nurbs(2) = {1,2,3,4} Knots {0,0,0,0, 1,1,1,1} Order 3;\n"
      "Nurbs(3) = {1,2,3,4} Knots {0,1,2,3,4,5,6} Order 2;\n"
      "p() = PointsOf{Curve{3};};\n");
  EXPECT_NEAR(t.s.occ.mass(1, 1), 2.488653526, 1e-8);
  EXPECT_NEAR(t.s.occ.mass(1, 2), 2., 1e-9);
  EXPECT_NEAR(t.s.occ.mass(1, 3), 1.623225033, 1e-8);
  EXPECT_EQ(t.list("p"), (std::vector<double>{5, 6}));
  EXPECT_EQ(failure("Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0};"
                    "Nurbs(1) = {1,2,3} Knots {0,0,1,1} Order 2;"),
            "BSpline: 3 control points where the multiplicities ask for 1");
}

// ThickSolid and the curve fillings. gmsh 4.8.4 prints 0.2659697631 for the hollowed box's
// volume, its 24 faces "[0]2 [1]3 [2]1 [3]4 [4]5 [5]7 [6]8 .. [22]24" (face 6 opened), and
// "1.282627727 0.8831875334" for the BSpline and Bezier surfaces' areas.
TEST(OccSolids, ThickSolidAndCurveFillingsAsGmsh) {
  Script t(
      "Box(1) = {0,0,0,1,1,1};\n"
      "ThickSolid(100) = {1, 0.05, 6};\n"
      "b() = Boundary{Volume{100};};\n"
      "Point(201) = {0,0,3}; Point(202) = {1,0,3.2}; Point(203) = {1,1,3};\n"
      "Point(204) = {0,1,3.1}; Point(205) = {0.5,-0.2,3.1}; Point(206) = {1.2,0.5,3};\n"
      "Point(207) = {0.5,1.2,3}; Point(208) = {-0.2,0.5,3};\n"
      "BSpline(131) = {201,205,202}; BSpline(132) = {202,206,203};\n"
      "BSpline(133) = {203,207,204}; BSpline(134) = {204,208,201};\n"
      "Curve Loop(101) = {131,132,133,134};\n"
      "BSpline Surface(50) = {101};\n"
      "Bezier(141) = {201,205,202}; Bezier(142) = {202,206,203}; Bezier(143) = {203,207,201};\n"
      "Curve Loop(300) = {141,142,143};\n"
      "Bezier Surface(51) = {300};\n");
  EXPECT_NEAR(t.s.occ.mass(3, 100), 0.2659697631, 1e-9);
  std::vector<double> faces{2, 3, 1, 4, 5};
  for (int f = 7; f <= 24; ++f) faces.push_back(f);
  EXPECT_EQ(t.list("b"), faces);
  EXPECT_NEAR(t.s.occ.mass(2, 50), 1.282627727, 1e-8);
  EXPECT_NEAR(t.s.occ.mass(2, 51), 0.8831875334, 1e-8);
  EXPECT_EQ(failure("Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {0,1,0};"
                    "Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,1}; Curve Loop(1) = {1,2,3};"
                    "BSpline Surface(1) = {1};"),
            "BSpline Surface: the bounding curves must be BSpline curves");
}

// gmsh 4.8.4 prints "p 8 q 9" for this script.
TEST(OccFactory, ModuleLoadedOnlyWhenUsed) {
  // A built-in script (MeshSize and synchronisation ask the kernel too) never loads
  // libgeovm_occ.so; SetFactory("OpenCASCADE") does.
  Log log;
  log.setVerbosity(1);
  Session s{log};
  lang::Runner runner{s.vm, log};
  runner.runString(
      "Point(1) = {0,0,0};\nMeshSize{1} = 0.1;\nPoint(2) = {1,0,0};\nLine(1) = {1,2};\n",
      "builtin.geo");
  s.meshTo(1);
  EXPECT_FALSE(s.occ.loaded());
  EXPECT_TRUE(s.occ.empty());
  EXPECT_TRUE(s.occ.tags(0).empty());
  runner.runString("SetFactory(\"OpenCASCADE\");\nBox(1) = {0,0,0, 1,1,1};\n", "occ.geo");
  EXPECT_TRUE(s.occ.loaded());
  EXPECT_EQ(s.occ.tags(2).size(), 6u);
}

TEST(OccFactory, SwitchingKernelsCarriesTags) {
  Script t(
      "SetFactory(\"Built-in\");\n"
      "Point(7) = {0,0,0};\n"
      "SetFactory(\"OpenCASCADE\");\n"
      "p = newp;\n"
      "Point(p) = {1,0,0};\n"
      "SetFactory(\"Built-in\");\n"
      "q = newp;\n");
  EXPECT_EQ(t.num("p"), 8);
  EXPECT_TRUE(t.s.occ.has(0, 8));
  EXPECT_TRUE(t.s.model.exists(0, 7));
  EXPECT_EQ(t.num("q"), 9);
}

}  // namespace
}  // namespace geovm::stdlib
