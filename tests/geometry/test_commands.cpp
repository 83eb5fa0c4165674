// Tests of the less central commands: Compound Spline, Split Curve, Intersect Curve,
// BoundingBox, twisted point extrusion, extrusion layers, and the meshing attributes
// recorded for the mesh module. Expected values come from /usr/bin/gmsh 4.8.4 runs of
// the construction in each comment.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/model.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

// sp.geo: Point(1..5) = {0,0,0},{1,0,0},{2,0.5,0},{3,0,0},{4,1,0}; Spline(1) = {1..5};
// Point(6) = {4,3,0}; Point(7) = {0,3,0}; Line(2)={5,6}; Line(3)={6,7}; Line(4)={7,1};
// Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1}; Physical Curve(10) = {1,2};
void spGeo(Model& m) {
  const double p[][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0.5, 0}, {3, 0, 0},
                         {4, 1, 0}, {4, 3, 0}, {0, 3, 0}};
  for (int i = 0; i < 7; i++) m.addPoint(i + 1, {p[i][0], p[i][1], p[i][2]});
  m.addCurve(1, CurveType::Spline, {1, 2, 3, 4, 5});
  m.addCurve(2, CurveType::Line, {5, 6});
  m.addCurve(3, CurveType::Line, {6, 7});
  m.addCurve(4, CurveType::Line, {7, 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.tables().physicals.set(1, 10, {1, 2}, PhysicalOp::Set);
}

}  // namespace

// Split Curve{1} Point{3}; gmsh: newl=13, Boundary{Surface{1};} = 11 12 2 3 4,
// Curve{:} = 2 3 4 11 12, physical curve 10 = {11, 12, 2}.
TEST(Commands, SplitCurve) {
  Model m;
  GeoSettings s;
  spGeo(m);
  auto pieces = m.splitCurve(1, {3}, s);
  EXPECT_EQ(pieces, (std::vector<int>{11, 12}));
  EXPECT_EQ(m.newTag(TagKind::Curve, s), 13);
  EXPECT_EQ(m.surface(1).curves, (std::vector<int>{11, 12, 2, 3, 4}));
  EXPECT_EQ(m.tags(1), (std::vector<int>{2, 3, 4, 11, 12}));
  EXPECT_EQ(m.tables().physicals.all().at({1, 10}).entities, (std::vector<int>{11, 12, 2}));
  EXPECT_EQ(m.curve(11).ctrl, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(m.curve(12).ctrl, (std::vector<int>{3, 4, 5}));
}

// BoundingBox Curve{2} = 4 1 0 4 3 0; Point(20)={0.5,0.5,-1}; Point(21)={0.5,0.5,1};
// Line(20)={20,21}; Intersect Curve{20} Surface{1} = 22 at (0.5, 0.5, 0).
TEST(Commands, BoundingBoxAndIntersect) {
  Model m;
  spGeo(m);
  BoundingBox b = m.boundingBox({{1, 2}});
  EXPECT_EQ(b.min, Vec3(4, 1, 0));
  EXPECT_EQ(b.max, Vec3(4, 3, 0));
  m.addPoint(20, {0.5, 0.5, -1});
  m.addPoint(21, {0.5, 0.5, 1});
  m.addCurve(20, CurveType::Line, {20, 21});
  auto x = m.intersectCurvesWithSurface({20}, 1);
  ASSERT_EQ(x, (std::vector<int>{22}));
  EXPECT_NEAR((m.point(22).x - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-12);
  // Entities in a box: only line 2 lies in x >= 3.9.
  EXPECT_EQ(m.entitiesInBox({3.9, -1, -1}, {5, 5, 1}, 1), (std::vector<int>{2}));
}

// Point(30) = {1,0,5}; Extrude {{0,0,1},{0,0,1},{0,0,0},Pi/2} { Point{30}; } (after
// sp.geo, Line 20 and point 22) = 35 21 with newp=36; Point{35} = (1.66e-16, 1, 6).
TEST(Commands, TwistedPointExtrusion) {
  Model m;
  GeoSettings s;
  Log log;
  spGeo(m);
  m.addPoint(20, {0.5, 0.5, -1});
  m.addPoint(21, {0.5, 0.5, 1});
  m.addCurve(20, CurveType::Line, {20, 21});
  m.intersectCurvesWithSurface({20}, 1);
  m.addPoint(30, {1, 0, 5});
  ExtrudeTransform t;
  t.kind = ExtrudeKind::TranslateRotate;
  t.translation = {0, 0, 1};
  t.axis = {0, 0, 1};
  t.angle = M_PI / 2;
  auto out = m.extrude({{0, 30}}, t, nullptr, s, log);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].tag, 35);
  EXPECT_EQ(out[1].tag, 21);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 36);
  EXPECT_NEAR(m.point(35).x[0], 1.66533453693773e-16, 1e-15);
  EXPECT_NEAR(m.point(35).x[1], 1, 1e-15);
  EXPECT_NEAR(m.point(35).x[2], 6, 1e-14);
  EXPECT_EQ(m.curve(21).type, CurveType::Spline);
  EXPECT_EQ(m.curve(21).ctrl.size(), 6u);
}

// Point(1)={1,0,0}; Point(2)={0,0,0}; Point(3)={0,1,0}; Point(4)={-1,0,0};
// Circle(1)={1,2,3}; Circle(2)={3,2,4}; Compound Spline(5) = {1,2} Using 4;
// gmsh: newp=11, points 5..10 at the quarter points of the arcs, PointsOf = 1 4.
TEST(Commands, CompoundSpline) {
  Model m;
  GeoSettings s;
  m.addPoint(1, {1, 0, 0});
  m.addPoint(2, {0, 0, 0});
  m.addPoint(3, {0, 1, 0});
  m.addPoint(4, {-1, 0, 0});
  m.addCircleArc(1, 1, 2, 3);
  m.addCircleArc(2, 3, 2, 4);
  m.addCompoundSpline(5, CurveType::Spline, {1, 2}, 4);
  EXPECT_EQ(m.newTag(TagKind::Point, s), 11);
  EXPECT_EQ(m.curve(5).ctrl, (std::vector<int>{1, 5, 6, 7, 3, 8, 9, 10, 4}));
  EXPECT_NEAR(m.point(5).x[0], 0.9238795325112867, 1e-15);
  EXPECT_NEAR(m.point(9).x[0], -0.7071067811865475, 1e-15);
  EXPECT_EQ(m.pointsOf({{1, 5}}), (std::vector<int>{1, 4}));
}

// Extrude {0,0,1} { Surface{1}; Layers{{2,3},{0.5,1}}; Recombine; } records the
// layers on every entity the extrusion makes, with its source.
TEST(Commands, ExtrusionLayersAreRecorded) {
  Model m;
  GeoSettings s;
  Log log;
  spGeo(m);
  ExtrudeLayers layers;
  layers.enabled = true;
  layers.numElements = {2, 3};
  layers.heights = {0.5, 1};
  layers.recombine = true;
  ExtrudeTransform t;
  t.translation = {0, 0, 1};
  auto out = m.extrude({{2, 1}}, t, &layers, s, log);
  const Volume& v = m.volume(out[1].tag);
  ASSERT_TRUE(v.extrude);
  EXPECT_EQ(v.extrude->layers.numElements, (std::vector<int>{2, 3}));
  EXPECT_TRUE(v.extrude->layers.recombine);
  const Surface& top = m.surface(out[0].tag);
  EXPECT_EQ(top.extrude->mode, ExtrusionInfo::Copied);
  EXPECT_EQ(top.extrude->source, 1);
  EXPECT_EQ(top.extrude->transform.apply({1, 2, 3}, 0.5), Vec3(1, 2, 3.5));
  for (std::size_t i = 2; i < out.size(); i++) {
    const Surface& lat = m.surface(out[i].tag);
    ASSERT_TRUE(lat.extrude);
    EXPECT_EQ(lat.extrude->mode, ExtrusionInfo::Extruded);
    EXPECT_TRUE(lat.extrude->layers.enabled);
  }
}

// Meshing attributes: Transfinite Curve{-1} = 10 Using Progression 1.2 stores the
// reversed distribution; Recombine, Periodic with its affine map, embedding.
TEST(Commands, MeshAttributes) {
  Model m;
  spGeo(m);
  EXPECT_TRUE(m.tables().mesh.setTransfiniteCurve(m, {-1, 2}, 10, 1, 1.2).empty());
  EXPECT_EQ(m.attributes().curve(1).transfinite->distribution, -1);
  EXPECT_EQ(m.attributes().curve(2).transfinite->distribution, 1);
  EXPECT_EQ(m.attributes().curve(2).transfinite->numPoints, 10);
  EXPECT_EQ(m.tables().mesh.setTransfiniteCurve(m, {99}, 10, 1, 1.), (std::vector<int>{99}));
  m.tables().mesh.setTransfiniteSurface(m, 1, "Alternate", {1, 5, 6, 7});
  EXPECT_EQ(m.attributes().surface(1).transfinite->corners, (std::vector<int>{1, 5, 6, 7}));
  m.tables().mesh.setRecombine(m, 2, 1, true);
  EXPECT_TRUE(m.attributes().surface(1).recombine);
  EXPECT_EQ(m.setMeshSize({1, 2}, 0.25), std::vector<int>{});
  EXPECT_EQ(m.point(2).lc, 0.25);
  std::vector<double> aff{1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1, 0, 0, 0, 0, 1};
  m.tables().mesh.addPeriodic(m, 1, {3}, {-2}, aff);
  ASSERT_EQ(m.attributes().periodic().size(), 1u);
  EXPECT_EQ(m.attributes().periodic()[0].master, -2);
  EXPECT_EQ(m.attributes().periodic()[0].affine[7], 3);
  m.tables().mesh.embed(m, 0, {3}, 2, 1);
  EXPECT_EQ(m.attributes().embedded().at({2, 1}), (std::vector<DimTag>{{0, 3}}));
  EXPECT_THROW(m.tables().mesh.embed(m, 0, {42}, 2, 1), ScriptError);
  m.tables().mesh.removeEmbedded({});
  EXPECT_TRUE(m.attributes().embedded().empty());
  m.tables().visibility.set({{1, 2}}, false);
  EXPECT_TRUE(m.tables().visibility.hidden(1, 2));
  m.tables().visibility.setAll(m, true);
  EXPECT_FALSE(m.tables().visibility.hidden(1, 2));
}
