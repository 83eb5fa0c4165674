// Model tests: tag allocation, Extrude return lists, Boundary signs, Duplicata
// numbering, Coherence, physical groups, deletion. Expected values are what
// /usr/bin/gmsh 4.8.4 prints for the same construction (the .geo is in the comment).
#include <gtest/gtest.h>

#include "geometry/model.h"
#include "tests/geometry/dimtags.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

// Point(1..4) = unit square; Line(1..4) = its sides; Curve Loop(1); Plane Surface(1).
void unitSquare(Model& m, double z = 0.) {
  m.addPoint(1, {0, 0, z}, 0.1);
  m.addPoint(2, {1, 0, z}, 0.1);
  m.addPoint(3, {1, 1, z}, 0.1);
  m.addPoint(4, {0, 1, z}, 0.1);
  m.addCurve(1, CurveType::Line, {1, 2});
  m.addCurve(2, CurveType::Line, {2, 3});
  m.addCurve(3, CurveType::Line, {3, 4});
  m.addCurve(4, CurveType::Line, {4, 1});
}

// The unit square and a second one on its right (points 5=(2,0), 6=(2,1); lines
// 5={2,5} 6={5,6} 7={6,3}; Curve Loop(2) = {5,6,7,-2}; Plane Surface(2)).
void twoSquares(Model& m) {
  unitSquare(m);
  m.addPoint(5, {2, 0, 0}, 0.1);
  m.addPoint(6, {2, 1, 0}, 0.1);
  m.addCurve(5, CurveType::Line, {2, 5});
  m.addCurve(6, CurveType::Line, {5, 6});
  m.addCurve(7, CurveType::Line, {6, 3});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.addCurveLoop(2, {5, 6, 7, -2});
  m.addPlaneSurface(2, {2});
}

struct Fixture : ::testing::Test {
  Model m;
  GeoSettings s;
  Log log;
};

}  // namespace

// gmsh: after the square's points and lines, newp=5 newl=5 newc=5 newll=5 news=5
// newreg=5 newsl=5 newv=5 (Geometry.OldNewReg=1).
TEST_F(Fixture, CountersAfterSquare) {
  unitSquare(m);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 5);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 5);
  EXPECT_EQ(m.newTag(TagKind::CurveLoop, s), 5);
  EXPECT_EQ(m.newTag(TagKind::Surface, s), 5);
  EXPECT_EQ(m.newTag(TagKind::SurfaceLoop, s), 5);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 5);
  EXPECT_EQ(m.newTag(TagKind::Region, s), 5);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  EXPECT_EQ(m.newTag(TagKind::Surface, s), 5);
  GeoSettings fresh = s;
  fresh.oldNewReg = 0;
  EXPECT_EQ(m.newTag(TagKind::Curve, fresh), 5);
  EXPECT_EQ(m.newTag(TagKind::CurveLoop, fresh), 2);
  EXPECT_EQ(m.newTag(TagKind::Surface, fresh), 2);
  EXPECT_EQ(m.newTag(TagKind::Volume, fresh), 1);
}

// out[] = Extrude {0,0,1} { Surface{1}; };  gmsh prints 26 1 13 17 21 25, then
// newp=15 newl=27 news=27 newreg=27 newv=27; Boundary{Volume{1};} = -1 26 13 17 21 25;
// Boundary{Surface{26};} = 6 7 8 9; Boundary{Surface{13};} = 1 12 -6 -11;
// PointsOf{Volume{1};} = 1 2 3 4 5 6 10 14; a second Extrude{0,0,1}{Line{1};} gives 6.
TEST_F(Fixture, ExtrudeSurfaceTranslation) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  ExtrudeTransform t;
  t.translation = {0, 0, 1};
  auto out = m.extrude({{2, 1}}, t, nullptr, s, log);
  EXPECT_EQ(tagsOf(out), (std::vector<int>{26, 1, 13, 17, 21, 25}));
  EXPECT_EQ(out[1].dim, 3);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 15);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 27);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 27);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 4, 5, 6, 10, 14}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 16, 20}));
  EXPECT_EQ(m.tags(2), (std::vector<int>{1, 13, 17, 21, 25, 26}));
  EXPECT_EQ(tagsOf(m.boundary({{3, 1}}, false)), (std::vector<int>{-1, 26, 13, 17, 21, 25}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 26}}, false)), (std::vector<int>{6, 7, 8, 9}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 13}}, false)), (std::vector<int>{1, 12, -6, -11}));
  EXPECT_EQ(m.boundary({{3, 1}}, true).size(), 6u);
  EXPECT_EQ(m.pointsOf({{3, 1}}), (std::vector<int>{1, 2, 3, 4, 5, 6, 10, 14}));
  // msh $Entities: curve 17 of the lateral surface 17 is 2 16 -7 -12
  EXPECT_EQ(m.surface(17).curves, (std::vector<int>{2, 16, -7, -12}));
  EXPECT_EQ(m.point(10).x, Vec3(1, 1, 1));
  EXPECT_NEAR(m.mass(3, 1), 1., 1e-9);
  EXPECT_NEAR((m.centerOfMass(3, 1) - Vec3(0.5, 0.5, 0.5)).norm(), 0., 1e-9);
  EXPECT_NEAR(m.mass(1, 11), 1., 1e-12);
  // Extruding an edge of the bottom again only finds the existing top edge.
  auto again = m.extrude({{1, 1}}, t, nullptr, s, log);
  EXPECT_EQ(tagsOf(again), (std::vector<int>{6}));
  // The extrusion record the mesh module reads.
  const Volume& v = m.volume(1);
  ASSERT_TRUE(v.extrude);
  EXPECT_EQ(v.extrude->source, 1);
  EXPECT_EQ(v.extrude->mode, ExtrusionInfo::Extruded);
  ASSERT_TRUE(m.surface(26).extrude);
  EXPECT_EQ(m.surface(26).extrude->mode, ExtrusionInfo::Copied);
  EXPECT_EQ(m.surface(13).extrude->source, 1);
}

// Two unit squares side by side (points 5=(2,0), 6=(2,1); lines 5={2,5} 6={5,6}
// 7={6,3}; loop 2 = {5,6,7,-2}). gmsh: Boundary{Line{1};} = 1 2;
// CombinedBoundary{Surface{1,2};} = 1 3 4 5 6 7;
// Translate{0,0,1}{Duplicata{Surface{1};}} = 8 with newp=17 newl=13 news=13,
// Boundary = 9 10 11 12, PointsOf = 7 8 12 16;
// Translate{0,0,3}{Duplicata{Line{5}; Point{6};}} = 13 21.
TEST_F(Fixture, BoundaryAndDuplicata) {
  twoSquares(m);
  EXPECT_EQ(tagsOf(m.boundary({{1, 1}}, false)), (std::vector<int>{1, 2}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 1}, {2, 2}}, true)), (std::vector<int>{1, 3, 4, 5, 6, 7}));
  // gmsh: CombinedBoundary of one surface is its boundary sorted by tag, signed.
  EXPECT_EQ(tagsOf(m.boundary({{2, 2}}, true)), (std::vector<int>{-2, 5, 6, 7}));
  auto d = m.copy({{2, 1}}, s);
  m.translate(d, {0, 0, 1}, s);
  EXPECT_EQ(tagsOf(d), (std::vector<int>{8}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 17);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 13);
  EXPECT_EQ(tagsOf(m.boundary({{2, 8}}, false)), (std::vector<int>{9, 10, 11, 12}));
  EXPECT_EQ(m.pointsOf({{2, 8}}), (std::vector<int>{7, 8, 12, 16}));
  auto d2 = m.copy({{1, 5}, {0, 6}}, s);
  m.translate(d2, {0, 0, 3}, s);
  EXPECT_EQ(tagsOf(d2), (std::vector<int>{13, 21}));
  EXPECT_EQ(m.point(21).x, Vec3(2, 1, 3));
}

// Point(100) = {0,0,5}; Extrude{{0,0,1},{0,0,0},Pi/2}{Point{100};} = 100 (on the axis);
// then Extrude{{0,0,1},{0,0,0},Pi/2}{Point{5};} with 5=(2,0,0) = 102 14, newp=103,
// Point{102} = 1.2246467991473532e-16 2 0; Extrude ... {Line{6};} = 15 18 17 -14;
// with Geometry.ExtrudeReturnLateralEntities=0, Extrude{0,0,1}{Line{1};} = 9 22.
TEST_F(Fixture, ExtrudeRotationAndLateral) {
  twoSquares(m);
  auto d = m.copy({{2, 1}}, s);
  m.translate(d, {0, 0, 1}, s);
  auto d2 = m.copy({{1, 5}, {0, 6}}, s);
  m.translate(d2, {0, 0, 3}, s);
  m.addPoint(100, {0, 0, 5});
  ExtrudeTransform rot;
  rot.kind = ExtrudeKind::Rotate;
  rot.axis = {0, 0, 1};
  rot.angle = M_PI / 2;
  EXPECT_EQ(tagsOf(m.extrude({{0, 100}}, rot, nullptr, s, log)), (std::vector<int>{100}));
  auto r2 = m.extrude({{0, 5}}, rot, nullptr, s, log);
  EXPECT_EQ(tagsOf(r2), (std::vector<int>{102, 14}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 103);
  EXPECT_EQ(m.point(102).x[0], 1.2246467991473532e-16);
  EXPECT_EQ(m.point(102).x[1], 2.);
  EXPECT_EQ(m.curve(14).type, CurveType::Circle);
  auto r3 = m.extrude({{1, 6}}, rot, nullptr, s, log);
  EXPECT_EQ(tagsOf(r3), (std::vector<int>{15, 18, 17, -14}));
  EXPECT_EQ(m.point(104).x[0], -0.9999999999999999);
  s.extrudeReturnLateral = false;
  ExtrudeTransform up;
  up.translation = {0, 0, 1};
  EXPECT_EQ(tagsOf(m.extrude({{1, 1}}, up, nullptr, s, log)), (std::vector<int>{9, 22}));
  // msh $Entities: surface 18 is bounded by 6 17 -15 -14
  EXPECT_EQ(m.surface(18).curves, (std::vector<int>{6, 17, -15, -14}));
}

// Curve Loop(10) = {1,3,2,4} is reordered: Boundary{Surface{1};} = 1 2 3 4;
// Curve Loop(11) = {-1,-4,-3,-2}: Boundary = -1 -4 -3 -2; a triangle hole
// (lines 5,6,7) in loop 10: Boundary{Surface{3};} = 1 2 3 4 -7 -6 -5.
// Curve Loop(13) = {1,2,4}: gmsh "Curve Loop 13 is wrong".
TEST_F(Fixture, CurveLoopsAndHoles) {
  unitSquare(m);
  m.addCurveLoop(10, {1, 3, 2, 4});
  EXPECT_EQ(m.curveLoop(10).curves, (std::vector<int>{1, 2, 3, 4}));
  m.addCurveLoop(11, {-1, -4, -3, -2});
  m.addPlaneSurface(1, {10});
  m.addPlaneSurface(2, {11});
  EXPECT_EQ(tagsOf(m.boundary({{2, 1}}, false)), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 2}}, false)), (std::vector<int>{-1, -4, -3, -2}));
  m.addPoint(5, {0.2, 0.2, 0});
  m.addPoint(6, {0.4, 0.2, 0});
  m.addPoint(7, {0.4, 0.4, 0});
  m.addCurve(5, CurveType::Line, {5, 6});
  m.addCurve(6, CurveType::Line, {6, 7});
  m.addCurve(7, CurveType::Line, {7, 5});
  m.addCurveLoop(12, {5, 6, 7});
  m.addPlaneSurface(3, {10, 12});
  EXPECT_EQ(tagsOf(m.boundary({{2, 3}}, false)), (std::vector<int>{1, 2, 3, 4, -7, -6, -5}));
  EXPECT_EQ(m.surfaceBoundaryLoops(3), (std::vector<std::vector<int>>{{1, 2, 3, 4}, {-7, -6, -5}}));
  // gmsh: Boundary{Surface{-12};} is Boundary{Surface{12};}; Boundary{Curve{-12};} is
  // end point then start point.
  EXPECT_EQ(tagsOf(m.boundary({{2, -3}}, false)), (std::vector<int>{1, 2, 3, 4, -7, -6, -5}));
  EXPECT_EQ(tagsOf(m.boundary({{1, -2}}, false)), (std::vector<int>{3, 2}));
  EXPECT_THROW(m.addCurveLoop(13, {1, 2, 4}), ScriptError);
  // An open chain is accepted (gmsh 4.8.4 only fails when meshing its surface); a
  // curve that never connects is gmsh's "Curve Loop 15 is wrong".
  m.addCurveLoop(14, {1, 2, 3});
  try {
    m.addCurveLoop(15, {1, 3});
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Curve Loop 15 is wrong (curve 3 does not connect)");
  }
  EXPECT_NEAR(m.mass(2, 3), 1. - 0.02, 1e-6);
  EXPECT_NEAR(m.mass(2, 1), 1., 1e-9);
}

// Physical Curve("a") = {1}; Physical Curve("b") = {2}; Physical Point(20) = {1};
// Physical Surface("c") = {}; Physical Curve("a") += {3};  gmsh: "a"=1, "b"=2,
// "c"=21 and newreg=23 afterwards (each named reference bumps the counter).
// Physical Point(7) = {1}; Physical Point(7) = {3}; -> "Physical point 7 already exists".
// Physical Point(8) = {1,2}; Physical Point(8) -= {1,2}; -> group 8 is gone.
TEST_F(Fixture, PhysicalGroups) {
  unitSquare(m);
  int a = m.tables().physicals.tagForName(1, "a");
  m.tables().physicals.set(1, a, {1}, PhysicalOp::Set, "a");
  int b = m.tables().physicals.tagForName(1, "b");
  m.tables().physicals.set(1, b, {2}, PhysicalOp::Set, "b");
  m.tables().physicals.set(0, 20, {1}, PhysicalOp::Set);
  int c = m.tables().physicals.tagForName(2, "c");
  m.tables().physicals.set(2, c, {}, PhysicalOp::Set, "c");
  int a2 = m.tables().physicals.tagForName(1, "a");
  m.tables().physicals.set(1, a2, {3}, PhysicalOp::Add, "a");
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(c, 21);
  EXPECT_EQ(a2, 1);
  EXPECT_EQ(m.newTag(TagKind::Region, s), 23);
  EXPECT_EQ(m.tables().physicals.all().at({1, 1}).entities, (std::vector<int>{1, 3}));
  m.tables().physicals.set(0, 7, {1}, PhysicalOp::Set);
  try {
    m.tables().physicals.set(0, 7, {3}, PhysicalOp::Set);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Physical point 7 already exists");
  }
  m.tables().physicals.set(0, 8, {1, 2}, PhysicalOp::Set);
  m.tables().physicals.set(0, 8, {1, 2}, PhysicalOp::Remove);
  EXPECT_EQ(m.tables().physicals.all().count({0, 8}), 0u);
  m.tables().physicals.removeAll();
  EXPECT_TRUE(m.tables().physicals.all().empty());
}

// Coherence merges duplicate points (lowest tag kept), then the duplicate lines they
// make (orientation carried into surfaces and physical groups), then the duplicate
// surface those make.
TEST_F(Fixture, CoherenceMergesPointsCurvesSurfaces) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.addPoint(5, {1, 0, 1e-12});            // same place as 2
  m.addPoint(6, {1, 1, 0});                // same place as 3
  m.addCurve(5, CurveType::Line, {6, 5});  // becomes -2
  m.addCurve(6, CurveType::Line, {1, 5});  // becomes 1
  m.addCurve(7, CurveType::Line, {6, 4});  // becomes 3
  m.addCurveLoop(2, {6, -5, 7, 4});
  m.addPlaneSurface(2, {2});
  m.tables().physicals.set(1, 9, {5}, PhysicalOp::Set);
  m.tables().physicals.set(2, 10, {2}, PhysicalOp::Set);
  m.coherence(s);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.tags(2), (std::vector<int>{1}));
  EXPECT_EQ(m.tables().physicals.all().at({1, 9}).entities, (std::vector<int>{-2}));
  EXPECT_EQ(m.tables().physicals.all().at({2, 10}).entities, (std::vector<int>{1}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 5);
}

// Delete{Point{1};} keeps a point used by a line; Recursive Delete{Surface{1};}
// removes the surface, its curves and their points.
TEST_F(Fixture, DeleteKeepsUsedEntities) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.addPoint(9, {5, 5, 5});
  m.remove({{0, 1}, {1, 1}}, false);
  EXPECT_TRUE(m.exists(0, 1));
  EXPECT_TRUE(m.exists(1, 1));
  m.remove({{2, 1}}, true);
  EXPECT_EQ(m.tags(2), std::vector<int>{});
  EXPECT_EQ(m.tags(1), std::vector<int>{});
  EXPECT_EQ(m.tags(0), (std::vector<int>{9}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 10);
}

TEST_F(Fixture, ErrorsNameTheEntity) {
  unitSquare(m);
  try {
    m.addCurve(3, CurveType::Line, {1, 7});
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "GEO curve with tag 3 already exists");
  }
  try {
    m.addCurve(8, CurveType::Line, {1, 7});
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Unknown point 7 in line 8");
  }
  for (int i = 0; i < 5; i++)
    m.addPoint(11 + i, {std::cos(i * 2 * M_PI / 5), std::sin(i * 2 * M_PI / 5), 0});
  for (int i = 0; i < 5; i++) m.addCurve(11 + i, CurveType::Line, {11 + i, 11 + (i + 1) % 5});
  m.addCurveLoop(5, {11, 12, 13, 14, 15});
  try {
    m.addSurfaceFilling(2, {5});
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Surface 2 has 5 curves: filling needs 3 or 4");
  }
}

// Translate{...}{Point{2};} moves the point; Dilate and Symmetry by their matrices;
// Rotate{{0,0,1},{1,0,0},Pi}{Point{4};} sends (0,1,0) to (2,-1,0).
TEST_F(Fixture, Transformations) {
  unitSquare(m);
  m.translate({{0, 2}}, {0, 0, 1}, s);
  EXPECT_EQ(m.point(2).x, Vec3(1, 0, 1));
  m.dilate({{0, 3}}, {1, 1, 0}, {2, 3, 4}, s);
  EXPECT_EQ(m.point(3).x, Vec3(1, 1, 0));
  m.dilate({{0, 2}}, {0, 0, 0}, {2, 3, 4}, s);
  EXPECT_EQ(m.point(2).x, Vec3(2, 0, 4));
  m.symmetry({{0, 2}}, 1, 0, 0, -1, s);  // plane x = 1
  EXPECT_EQ(m.point(2).x, Vec3(0, 0, 4));
  m.rotate({{0, 4}}, {0, 0, 1}, {1, 0, 0}, M_PI, s);
  EXPECT_NEAR(m.point(4).x[0], 2, 1e-15);
  EXPECT_NEAR(m.point(4).x[1], -1, 1e-15);
  // Moving a line moves its points once each.
  m.translate({{1, 1}, {1, 4}}, {0, 0, 10}, s);
  EXPECT_EQ(m.point(1).x, Vec3(0, 0, 10));
}

// Point(1)={0,0,0}; Point(2)={1000,1000,0}; Point(3)={1e-6,0,0}; Point(4)={0,1e-3,0};
// Coherence;  gmsh keeps 1 2 4: the tolerance is Geometry.Tolerance times the model size.
TEST_F(Fixture, CoherenceToleranceIsRelativeToModelSize) {
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {1000, 1000, 0});
  m.addPoint(3, {1e-6, 0, 0});
  m.addPoint(4, {0, 1e-3, 0});
  m.coherence(s);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 4}));
}

// The geometry of tutorial t3 (t1's rectangle: Curve Loop(1) = {4,1,-2,3}), then
// a[] = Extrude {0,0,h} {Surface{1}; Layers{{8,2},{0.5,1}};}     -> 28 1 15 19 23 27
// b[] = Extrude {{0,1,0},{-0.1,0,0.1},-Pi/2} {Surface{28}; ...}  -> 50 2 37 41 45 49
// c[] = Extrude {{-2h,0,0},{1,0,0},{0,0.15,0.25},Pi/2} {Surface{50}; ...}
//                                                              -> 72 3 59 63 67 71
// then newp=96 newl=73 news=73 newv=73; Boundary{Volume{3};} = -50 72 59 63 67 71;
// PointsOf{Surface{72};} = 39 40 44 48; Point{39} = (-0.3, 0.2, 0.4),
// Point{48} = (-0.3, 0.09999999999999995, 0.4).
TEST_F(Fixture, TutorialT3Extrusions) {
  const double lc = 1e-2, h = 0.1;
  m.addPoint(1, {0, 0, 0}, lc);
  m.addPoint(2, {.1, 0, 0}, lc);
  m.addPoint(3, {.1, .3, 0}, lc);
  m.addPoint(4, {0, .3, 0}, lc);
  m.addCurve(1, CurveType::Line, {1, 2});
  m.addCurve(2, CurveType::Line, {3, 2});
  m.addCurve(3, CurveType::Line, {3, 4});
  m.addCurve(4, CurveType::Line, {4, 1});
  m.addCurveLoop(1, {4, 1, -2, 3});
  m.addPlaneSurface(1, {1});
  m.tables().physicals.set(1, 5, {1, 2, 4}, PhysicalOp::Set);
  int named = m.tables().physicals.tagForName(2, "My surface");
  m.tables().physicals.set(2, named, {1}, PhysicalOp::Set, "My surface");
  ExtrudeTransform up;
  up.translation = {0, 0, h};
  ExtrudeLayers l1;
  l1.enabled = true, l1.numElements = {8, 2}, l1.heights = {0.5, 1};
  EXPECT_EQ(tagsOf(m.extrude({{2, 1}}, up, &l1, s, log)),
            (std::vector<int>{28, 1, 15, 19, 23, 27}));
  ExtrudeTransform rot;
  rot.kind = ExtrudeKind::Rotate;
  rot.axis = {0, 1, 0};
  rot.point = {-0.1, 0, 0.1};
  rot.angle = -M_PI / 2;
  EXPECT_EQ(tagsOf(m.extrude({{2, 28}}, rot, nullptr, s, log)),
            (std::vector<int>{50, 2, 37, 41, 45, 49}));
  ExtrudeTransform twist;
  twist.kind = ExtrudeKind::TranslateRotate;
  twist.translation = {-2 * h, 0, 0};
  twist.axis = {1, 0, 0};
  twist.point = {0, 0.15, 0.25};
  twist.angle = M_PI / 2;
  auto out = m.extrude({{2, 50}}, twist, nullptr, s, log);
  EXPECT_EQ(tagsOf(out), (std::vector<int>{72, 3, 59, 63, 67, 71}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 96);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 73);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 73);
  EXPECT_EQ(tagsOf(m.boundary({{3, 3}}, false)), (std::vector<int>{-50, 72, 59, 63, 67, 71}));
  EXPECT_EQ(m.pointsOf({{2, 72}}), (std::vector<int>{39, 40, 44, 48}));
  EXPECT_NEAR((m.point(39).x - Vec3(-0.3, 0.2, 0.4)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.point(48).x - Vec3(-0.3, 0.09999999999999995, 0.4)).norm(), 0, 1e-15);
}

// k.geo (unit square surface 1):
// s[] = Symmetry {1,0,0,0} { Duplicata{ Surface{1}; } };  -> 5, newp=11 newl=9,
//   Boundary{Surface{5};} = 6 7 8 4 (the copy of line 4 is line 4 itself);
// e[] = Extrude {0,0,1} { Surface{1}; };
// v[] = Rotate {{0,0,1},{0,0,0},Pi/2} { Duplicata{ Volume{e[1]}; } };  -> 31,
//   newp=47 newl=58 newv=58, Boundary{Volume{31};} = -5 37 29 47 52 57;
// d[] = Dilate {{0,0,0},{2,3,1}} { Duplicata{ Curve{1}; } };  -> 58, PointsOf = 1 48,
//   Point{48} = (2,0,0); Delete{Curve{58};} -> newp=49 newl=58;
// Recursive Delete{Volume{31};} -> newp=49 newl=58 news=58 newv=58.
TEST_F(Fixture, DuplicataTransformsAndDeletes) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  auto sym = m.copy({{2, 1}}, s);
  m.symmetry(sym, 1, 0, 0, 0, s);
  EXPECT_EQ(tagsOf(sym), (std::vector<int>{5}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 11);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 9);
  EXPECT_EQ(tagsOf(m.boundary({{2, 5}}, false)), (std::vector<int>{6, 7, 8, 4}));
  ExtrudeTransform up;
  up.translation = {0, 0, 1};
  auto e = m.extrude({{2, 1}}, up, nullptr, s, log);
  auto v = m.copy({e[1]}, s);
  m.rotate(v, {0, 0, 1}, {0, 0, 0}, M_PI / 2, s);
  EXPECT_EQ(tagsOf(v), (std::vector<int>{31}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 47);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 58);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 58);
  EXPECT_EQ(tagsOf(m.boundary({{3, 31}}, false)), (std::vector<int>{-5, 37, 29, 47, 52, 57}));
  auto d = m.copy({{1, 1}}, s);
  m.dilate(d, {0, 0, 0}, {2, 3, 1}, s);
  EXPECT_EQ(tagsOf(d), (std::vector<int>{58}));
  EXPECT_EQ(m.pointsOf({{1, 58}}), (std::vector<int>{1, 48}));
  EXPECT_EQ(m.point(48).x, Vec3(2, 0, 0));
  m.remove({{1, 58}}, false);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 49);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 58);
  m.remove({{3, 31}}, true);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 49);
  EXPECT_EQ(m.newTag(TagKind::Surface, s), 58);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 58);
  EXPECT_FALSE(m.exists(3, 31));
}

// As ExtrudeSurfaceTranslation with Geometry.OldNewReg = 0 (each counter separate):
// gmsh gives 7 1 3 4 5 6; Boundary{Surface{7};} = 5 6 7 8; Boundary{Surface{3};} =
// 1 11 -5 -10; curves 1..8 10 11 14 17; surfaces 1 3 4 5 6 7; a second extrusion of
// line 1 gives 5.
TEST_F(Fixture, ExtrudeWithSeparateCounters) {
  s.oldNewReg = 0;
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  ExtrudeTransform t;
  t.translation = {0, 0, 1};
  EXPECT_EQ(tagsOf(m.extrude({{2, 1}}, t, nullptr, s, log)), (std::vector<int>{7, 1, 3, 4, 5, 6}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 7}}, false)), (std::vector<int>{5, 6, 7, 8}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 3}}, false)), (std::vector<int>{1, 11, -5, -10}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 14, 17}));
  EXPECT_EQ(m.tags(2), (std::vector<int>{1, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 4, 5, 6, 10, 14}));
  EXPECT_EQ(tagsOf(m.extrude({{1, 1}}, t, nullptr, s, log)), (std::vector<int>{5}));
}

// Tutorial t2 (on t1's rectangle), command by command. gmsh prints "New surfaces '12'
// and '17'", and its $Entities list the tags below; Point 5 ends at
// (0.05656854249492381, 0.3848528137423857, 0); then newp=114 newl=152 newv=152.
TEST_F(Fixture, TutorialT2) {
  const double lc = 1e-2;
  m.addPoint(1, {0, 0, 0}, lc);
  m.addPoint(2, {.1, 0, 0}, lc);
  m.addPoint(3, {.1, .3, 0}, lc);
  m.addPoint(4, {0, .3, 0}, lc);
  m.addCurve(1, CurveType::Line, {1, 2});
  m.addCurve(2, CurveType::Line, {3, 2});
  m.addCurve(3, CurveType::Line, {3, 4});
  m.addCurve(4, CurveType::Line, {4, 1});
  m.addCurveLoop(1, {4, 1, -2, 3});
  m.addPlaneSurface(1, {1});
  m.tables().physicals.set(1, 5, {1, 2, 4}, PhysicalOp::Set);
  m.tables().physicals.set(2, m.tables().physicals.tagForName(2, "My surface"), {1},
                           PhysicalOp::Set, "My surface");
  m.addPoint(5, {0, .4, 0}, lc);
  m.addCurve(5, CurveType::Line, {4, 5});
  m.translate({{0, 5}}, {-0.02, 0, 0}, s);
  m.rotate({{0, 5}}, {0, 0, 1}, {0, 0.3, 0}, -M_PI / 4, s);
  auto d = m.copy({{0, 3}}, s);
  m.translate(d, {0, 0.05, 0}, s);
  EXPECT_EQ(tagsOf(d), (std::vector<int>{6}));
  m.addCurve(7, CurveType::Line, {3, 6});
  m.addCurve(8, CurveType::Line, {6, 5});
  m.addCurveLoop(10, {5, -8, -7, 3});
  m.addPlaneSurface(11, {10});
  auto news = m.copy({{2, 1}, {2, 11}}, s);
  m.translate(news, {0.12, 0, 0}, s);
  EXPECT_EQ(tagsOf(news), (std::vector<int>{12, 17}));
  m.addPoint(100, {0., 0.3, 0.12}, lc);
  m.addPoint(101, {0.1, 0.3, 0.12}, lc);
  m.addPoint(102, {0.1, 0.35, 0.12}, lc);
  const Vec3 xyz = m.point(5).x;
  EXPECT_EQ(xyz[0], 0.05656854249492381);
  EXPECT_EQ(xyz[1], 0.3848528137423857);
  m.addPoint(103, {xyz[0], xyz[1], 0.12}, lc);
  const int lines[][3] = {{110, 4, 100},   {111, 3, 101},   {112, 6, 102},   {113, 5, 103},
                          {114, 103, 100}, {115, 100, 101}, {116, 101, 102}, {117, 102, 103}};
  for (const auto& l : lines) m.addCurve(l[0], CurveType::Line, {l[1], l[2]});
  m.addCurveLoop(118, {115, -111, 3, 110});
  m.addPlaneSurface(119, {118});
  m.addCurveLoop(120, {111, 116, -112, -7});
  m.addPlaneSurface(121, {120});
  m.addCurveLoop(122, {112, 117, -113, -8});
  m.addPlaneSurface(123, {122});
  m.addCurveLoop(124, {114, -110, 5, 113});
  m.addPlaneSurface(125, {124});
  m.addCurveLoop(126, {115, 116, 117, 114});
  m.addPlaneSurface(127, {126});
  m.addSurfaceLoop(128, {127, 119, 121, 123, 125, 11});
  m.addVolume(129, {128});
  ExtrudeTransform up;
  up.translation = {0, 0, 0.12};
  m.extrude({{2, news[1].tag}}, up, nullptr, s, log);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1,  2,  3,   4,   5,   6,   7,   8,   12,  16,
                                         24, 28, 100, 101, 102, 103, 104, 105, 109, 113}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1,   2,   3,   4,   5,   7,   8,   13,  14,  15,
                                         16,  18,  19,  20,  110, 111, 112, 113, 114, 115,
                                         116, 117, 131, 132, 133, 134, 136, 137, 141, 145}));
  EXPECT_EQ(m.tags(2),
            (std::vector<int>{1, 11, 12, 17, 119, 121, 123, 125, 127, 138, 142, 146, 150, 151}));
  EXPECT_EQ(m.tags(3), (std::vector<int>{129, 130}));
  EXPECT_EQ(tagsOf(m.boundary({{3, 130}}, false)),
            (std::vector<int>{-17, 151, 138, 142, 146, 150}));
  EXPECT_EQ(tagsOf(m.boundary({{3, 129}}, false)), (std::vector<int>{127, 119, 121, 123, 125, 11}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 114);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 152);
  EXPECT_EQ(m.newTag(TagKind::Volume, s), 152);
}

// ax.geo: the unit square in the xz plane, edge 4 on the z axis, revolved by Pi/2:
// Extrude {{0,0,1},{0,0,0},Pi/2} {Surface{1};} = 21 1 12 16 19 (edge 4 makes no
// surface); Boundary{Surface{12};} = 1 11 -6 (3-sided); Boundary{Surface{19};} =
// -8 -15 3; points 1 2 3 4 6 10; curves 1 2 3 4 6 7 8 11 15; newp=11 newl=22.
TEST_F(Fixture, RevolutionTouchingTheAxis) {
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {1, 0, 0}, 0.1);
  m.addPoint(3, {1, 0, 1}, 0.1);
  m.addPoint(4, {0, 0, 1}, 0.1);
  for (int i = 0; i < 4; i++) m.addCurve(1 + i, CurveType::Line, {1 + i, 1 + (i + 1) % 4});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  ExtrudeTransform rot;
  rot.kind = ExtrudeKind::Rotate;
  rot.angle = M_PI / 2;
  auto out = m.extrude({{2, 1}}, rot, nullptr, s, log);
  EXPECT_EQ(tagsOf(out), (std::vector<int>{21, 1, 12, 16, 19}));
  EXPECT_EQ(tagsOf(m.boundary({{3, 1}}, false)), (std::vector<int>{-1, 21, 12, 16, 19}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 12}}, false)), (std::vector<int>{1, 11, -6}));
  EXPECT_EQ(tagsOf(m.boundary({{2, 19}}, false)), (std::vector<int>{-8, -15, 3}));
  EXPECT_EQ(m.surface(12).type, SurfaceType::Triangle);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 4, 6, 10}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4, 6, 7, 8, 11, 15}));
  EXPECT_EQ(m.newTag(TagKind::Point, s), 11);
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 22);
  // The 3-sided lateral surface is the exact quarter disc swept by edge 1.
  SurfaceGeom g = m.surfaceGeom(12);
  EXPECT_NEAR(
      (g.point(0.5, 0.5) - Vec3(0.5 * std::cos(M_PI / 4), 0.5 * std::sin(M_PI / 4), 0)).norm(), 0,
      1e-14);
  EXPECT_NEAR(m.mass(3, 1), M_PI / 4, 1e-6);  // quarter of a unit cylinder
}

// Boundary layers (checked against gmsh 4.8.4 -0):
//   Point(1) = {0,0,0}; Point(2) = {1,0,0}; Line(1) = {1,2};
//   a[] = Extrude { Line{1}; Layers{5, 0.1}; Using Index[0]; };   -> 2 5 4 -3
//   b[] = Extrude { Line{-1}; Layers{5, 0.1}; Using Index[1]; };  -> 6 9 -1 8 -7
// leaves points 1 2 5 6 7 8 9 10 (7 and 8, copies of the curve's points with index 1,
// merge with nothing), curves 1 2(5,6) 3(1,5) 4(2,6) 6(9,10) 7(2,9) 8(1,10) and
// surfaces 5 = {1,4,-2,-3}, 9 = {-1,8,-6,-7}.
// Point(1) = {0,0,0}; Point(2) = {1,0,0}; Line(1) = {1,2}; and the transform and
// layers of `Extrude { ...; Layers{5, 0.1}; }`.
struct LayerFixture : Fixture {
  ExtrudeTransform t;
  ExtrudeLayers l;
  LayerFixture() {
    m.addPoint(1, {0, 0, 0}, 0.1);
    m.addPoint(2, {1, 0, 0}, 0.1);
    m.addCurve(1, CurveType::Line, {1, 2});
    t.kind = ExtrudeKind::BoundaryLayer;
    l.enabled = true;
    l.numElements = {5};
    l.heights = {0.1};
  }
};

TEST_F(LayerFixture, BoundaryLayerExtrusionOfCurves) {
  auto a = m.extrude({{1, 1}}, t, &l, s, log);
  EXPECT_EQ(tagsOf(a), (std::vector<int>{2, 5, 4, -3}));
  l.boundaryLayerIndex = 1;
  auto b = m.extrude({{1, -1}}, t, &l, s, log);
  EXPECT_EQ(tagsOf(b), (std::vector<int>{6, 9, -1, 8, -7}));
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4, 6, 7, 8}));
  EXPECT_EQ(m.surface(5).curves, (std::vector<int>{1, 4, -2, -3}));
  EXPECT_EQ(m.surface(9).curves, (std::vector<int>{-1, 8, -6, -7}));
  EXPECT_EQ(m.curveBegin(2), 5);
  EXPECT_EQ(m.curveEnd(2), 6);
  EXPECT_EQ(m.curveBegin(8), 1);
  EXPECT_EQ(m.curveEnd(8), 10);
  // the new entities stay on their sources until meshing
  EXPECT_EQ(m.point(10).x, Vec3(0, 0, 0));
  EXPECT_TRUE(m.curve(6).boundaryLayer && m.surface(9).boundaryLayer);
  EXPECT_TRUE(m.point(9).boundaryLayer);
  EXPECT_EQ(m.point(9).layerIndex, 1);
  EXPECT_FALSE(m.point(7).boundaryLayer);
  EXPECT_EQ(m.point(7).layerIndex, 1);
}

// A boundary-layer point extrusion always makes a curve; a second extrusion of the
// line then reuses it (gmsh: a[] = {3, 2}; b[] = {3, 6, 5, -2}; curves 1 2 3 5,
// points 1 2 3 7).
TEST_F(LayerFixture, BoundaryLayerCurvesMergeBySource) {
  EXPECT_EQ(tagsOf(m.extrude({{0, 1}}, t, &l, s, log)), (std::vector<int>{3, 2}));
  EXPECT_EQ(tagsOf(m.extrude({{1, 1}}, t, &l, s, log)), (std::vector<int>{3, 6, 5, -2}));
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 7}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 5}));
  EXPECT_EQ(m.surface(6).curves, (std::vector<int>{1, 5, -3, -2}));
}

// Coherence merges into point 0 too (a circle centred on Point(0)).
TEST_F(Fixture, CoherenceKeepsPointZero) {
  m.addPoint(0, {0, 0, 0});
  m.addPoint(1, {1, 0, 0});
  m.addPoint(2, {0, 0, 0});
  m.coherence(s);
  EXPECT_EQ(m.tags(0), (std::vector<int>{0, 1}));
}

// PointsOf lists each entity's points in turn, as gmsh (square 1..4 with Surface 1):
// PointsOf{Line{3,1};} = 3 4 1 2; PointsOf{Line{4};} = 4 1;
// PointsOf{Line{3,2};} has 4 entries; PointsOf{Point{2}; Surface{1};} = 2 1 2 3 4.
TEST_F(Fixture, PointsOfEntityByEntity) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  EXPECT_EQ(m.pointsOf({{1, 3}, {1, 1}}), (std::vector<int>{3, 4, 1, 2}));
  EXPECT_EQ(m.pointsOf({{1, 4}}), (std::vector<int>{4, 1}));
  EXPECT_EQ(m.pointsOf({{1, 3}, {1, 2}}).size(), 4u);
  EXPECT_EQ(m.pointsOf({{0, 2}, {2, 1}}), (std::vector<int>{2, 1, 2, 3, 4}));
}

// Gmsh's Coherence tolerance is relative to the box of the points the script created,
// whatever moved since (gmsh 4.8.4: Point(1) = {0,0,0}; Point(2) = {2e-6,0,0};
// Point(3) = {1000,0,0}; Line(1) = {1,3}; Line(2) = {2,3};
// Translate {-999,0,0} { Point{3}; } Coherence; leaves one curve), and moves do not
// enlarge it (Point(3) = {1,0,0} then Translate {999,0,0}: two curves stay).
TEST_F(Fixture, CoherenceToleranceFollowsTheCreatedPoints) {
  for (double x3 : {1000., 1.}) {
    Model m;
    m.addPoint(1, {0, 0, 0});
    m.addPoint(2, {2e-6, 0, 0});
    m.addPoint(3, {x3, 0, 0});
    m.addCurve(1, CurveType::Line, {1, 3});
    m.addCurve(2, CurveType::Line, {2, 3});
    m.translate({{0, 3}}, {x3 == 1. ? 999. : -999., 0, 0}, s);
    m.coherence(s);
    EXPECT_EQ(m.tags(1).size(), x3 == 1. ? 2u : 1u) << x3;
  }
}

// Geometry.AutoCoherence = 2 also removes degenerate entities (gmsh 4.8.4, unit square
// with a fifth point 1e-12 from point 1 and Line(5) = {5,1} in the loop: after
// Coherence, 4 curves and Boundary{Surface{1};} = 1 2 3 4; with AutoCoherence = 1 the
// collapsed curve 5 stays, 5 curves).
TEST_F(Fixture, AutoCoherence2RemovesDegenerateCurves) {
  for (int mode : {1, 2}) {
    Model m;
    unitSquare(m);
    m.addPoint(5, {1e-12, 0, 0});
    m.remove({{1, 4}}, false);
    m.addCurve(4, CurveType::Line, {4, 5});
    m.addCurve(5, CurveType::Line, {5, 1});
    m.addCurveLoop(1, {1, 2, 3, 4, 5});
    m.addPlaneSurface(1, {1});
    GeoSettings gs = s;
    gs.autoCoherence = mode;
    m.coherence(gs);
    EXPECT_EQ(m.tags(1).size(), mode == 2 ? 4u : 5u);
    EXPECT_EQ(m.surface(1).curves.size(), mode == 2 ? 4u : 5u);
  }
}
