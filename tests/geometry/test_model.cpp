// Model tests: tag allocation, Extrude return lists, Boundary signs, Duplicata
// numbering, Coherence, physical groups, deletion. Expected values are what
// /usr/bin/gmsh 4.8.4 prints for the same construction (the .geo is in the comment).
#include <gtest/gtest.h>

#include "geometry/model.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

std::vector<int> tagsOf(const std::vector<DimTag>& v) {
  std::vector<int> out;
  for (const DimTag& d : v) out.push_back(d.tag);
  return out;
}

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
  EXPECT_EQ(tagsOf(m.boundary({{2, -3}}, false)), (std::vector<int>{-1, -2, -3, -4, 7, 6, 5}));
  EXPECT_THROW(m.addCurveLoop(13, {1, 2, 4}), ScriptError);
  try {
    m.addCurveLoop(14, {1, 2, 3});
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Curve loop 14 is not closed");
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
  int a = m.physicalTagForName(1, "a");
  m.setPhysical(1, a, {1}, PhysicalOp::Set, "a");
  int b = m.physicalTagForName(1, "b");
  m.setPhysical(1, b, {2}, PhysicalOp::Set, "b");
  m.setPhysical(0, 20, {1}, PhysicalOp::Set);
  int c = m.physicalTagForName(2, "c");
  m.setPhysical(2, c, {}, PhysicalOp::Set, "c");
  int a2 = m.physicalTagForName(1, "a");
  m.setPhysical(1, a2, {3}, PhysicalOp::Add, "a");
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(c, 21);
  EXPECT_EQ(a2, 1);
  EXPECT_EQ(m.newTag(TagKind::Region, s), 23);
  EXPECT_EQ(m.physicals().at({1, 1}).entities, (std::vector<int>{1, 3}));
  m.setPhysical(0, 7, {1}, PhysicalOp::Set);
  try {
    m.setPhysical(0, 7, {3}, PhysicalOp::Set);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Physical point 7 already exists");
  }
  m.setPhysical(0, 8, {1, 2}, PhysicalOp::Set);
  m.setPhysical(0, 8, {1, 2}, PhysicalOp::Remove);
  EXPECT_EQ(m.physicals().count({0, 8}), 0u);
  m.removePhysicals();
  EXPECT_TRUE(m.physicals().empty());
}

// Coherence merges duplicate points (lowest tag kept), then the duplicate lines they
// make (orientation carried into surfaces and physical groups), then the duplicate
// surface those make.
TEST_F(Fixture, CoherenceMergesPointsCurvesSurfaces) {
  unitSquare(m);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.addPoint(5, {1, 0, 1e-12});  // same place as 2
  m.addPoint(6, {1, 1, 0});      // same place as 3
  m.addCurve(5, CurveType::Line, {6, 5});  // becomes -2
  m.addCurve(6, CurveType::Line, {1, 5});  // becomes 1
  m.addCurve(7, CurveType::Line, {6, 4});  // becomes 3
  m.addCurveLoop(2, {6, -5, 7, 4});
  m.addPlaneSurface(2, {2});
  m.setPhysical(1, 9, {5}, PhysicalOp::Set);
  m.setPhysical(2, 10, {2}, PhysicalOp::Set);
  m.coherence(s);
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.tags(2), (std::vector<int>{1}));
  EXPECT_EQ(m.physicals().at({1, 9}).entities, (std::vector<int>{-2}));
  EXPECT_EQ(m.physicals().at({2, 10}).entities, (std::vector<int>{1}));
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
