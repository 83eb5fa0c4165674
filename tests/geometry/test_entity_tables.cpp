// Tests of the tables of what scripts attach to entities (geometry/entity_tables.h):
// readers' defaults, the setters' checks against a kernel, and the built-in model
// keeping the tables in step when it copies, deletes and merges entities. The node
// counts in comments come from /usr/bin/gmsh 4.8.4 runs of the script quoted.
#include <gtest/gtest.h>

#include "geometry/entity_tables.h"
#include "geometry/model.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

// Point(1) = {0,0,0}; Point(2) = {1,0,0}; Line(1) = {1,2}; and a square surface 1 on
// points 1..4 with curves 1..4 when `square`.
void line(Model& m, bool square = false) {
  m.addPoint(1, {0, 0, 0}), m.addPoint(2, {1, 0, 0});
  m.addCurve(1, CurveType::Line, {1, 2});
  if (!square) return;
  m.addPoint(3, {1, 1, 0}), m.addPoint(4, {0, 1, 0});
  m.addCurve(2, CurveType::Line, {2, 3});
  m.addCurve(3, CurveType::Line, {3, 4});
  m.addCurve(4, CurveType::Line, {4, 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
}

TEST(EntityTables, DefaultsAndChecks) {
  Model m;
  line(m, true);
  MeshAttributes& a = m.tables().mesh;
  EXPECT_FALSE(a.curve(1).transfinite.has_value());
  EXPECT_DOUBLE_EQ(a.surface(1).recombineAngle, 45.);
  EXPECT_EQ(a.surface(1).meshSizeFromBoundary, -1);
  EXPECT_EQ(a.surface(1).smoothing, -1);
  EXPECT_TRUE(a.embeddedIn(2, 1).empty());
  a.setRecombine(m, 2, 1, true, 30.);
  EXPECT_TRUE(a.surface(-1).recombine);  // the sign is the orientation
  EXPECT_DOUBLE_EQ(a.surface(1).recombineAngle, 30.);
  try {
    a.setRecombine(m, 2, -7, true);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(), "Unknown surface 7");
  }
  EXPECT_THROW(a.setTransfiniteSurface(m, 1, "Left", {1, 2, 3, 9}), ScriptError);
  EXPECT_THROW(a.setReverseMesh(m, 3, 1, true), ScriptError);
  a.embed(m, 0, {3}, 2, 1);
  EXPECT_EQ(a.embeddedIn(2, 1), (std::vector<DimTag>{{0, 3}}));
}

// Transfinite Curve{1} = 5; Geometry.CopyMeshingMethod = 1; Translate{0,1,0}{Duplicata
// {Curve{1};}} (curve 2); CopyMeshingMethod = 0; the same (curve 3); Delete{Curve{1};}
// Line(1) = {1,2}; with lc 0.1 at both points, gmsh -1 gives curve 1 9 inner nodes,
// curve 2 3 (the copied transfinite), curve 3 9.
TEST(EntityTables, FollowTheModelsEntities) {
  EntityTables tables;
  Model m(tables);
  line(m);
  EXPECT_TRUE(tables.mesh.setTransfiniteCurve(m, {1}, 5, 1, 1.).empty());
  GeoSettings copying;
  copying.copyMeshingMethod = true;
  const std::vector<DimTag> c = m.copy({{1, 1}}, copying);
  const std::vector<DimTag> d = m.copy({{1, 1}}, GeoSettings());
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(tables.mesh.curve(c[0].tag).transfinite->numPoints, 5);
  EXPECT_FALSE(tables.mesh.curve(d[0].tag).transfinite.has_value());
  m.remove({{1, 1}}, false);
  m.addCurve(1, CurveType::Line, {1, 2});
  EXPECT_FALSE(tables.mesh.curve(1).transfinite.has_value());  // a new curve 1
  // Physical groups live in the same tables; Delete; empties them, and the model
  // keeps using the tables it was given.
  tables.physicals.set(1, 10, {1}, PhysicalOp::Set);
  EXPECT_EQ(m.tables().physicals.all().size(), 1u);
  m.clear();
  EXPECT_EQ(&m.tables(), &tables);
  EXPECT_TRUE(tables.physicals.all().empty());
  EXPECT_FALSE(tables.mesh.curve(c[0].tag).transfinite.has_value());
}

// Coherence rewrites the references the tables hold: a physical group and a
// transfinite surface's corner naming a merged point get the kept one.
TEST(EntityTables, CoherenceRewritesReferences) {
  Model m;
  line(m, true);
  m.addPoint(5, {1, 1, 0});  // a duplicate of point 3
  m.tables().physicals.set(0, 1, {5}, PhysicalOp::Set);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {1, 2, 5, 4});
  m.coherence(GeoSettings());
  EXPECT_FALSE(m.exists(0, 5));
  EXPECT_EQ(m.tables().physicals.all().at({0, 1}).entities, (std::vector<int>{3}));
  EXPECT_EQ(m.attributes().surface(1).transfinite->corners, (std::vector<int>{1, 2, 3, 4}));
}

TEST(EntityTables, Visibility) {
  Model m;
  line(m);
  Visibility& v = m.tables().visibility;
  v.setAll(m, false);
  EXPECT_TRUE(v.hidden(0, 2));
  EXPECT_TRUE(v.hidden(1, -1));
  v.set({{1, 1}}, true);
  EXPECT_FALSE(v.hidden(1, 1));
}

}  // namespace
