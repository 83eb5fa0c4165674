// Transfinite surfaces: grid node positions (transfinite interpolation of a
// Progression), node and element counts, the arrangements' diagonals, quadrangles with
// Recombine, 3-sided grids, curved (filled) surfaces, the smoother, and the errors Gmsh
// gives (opposite sides that differ, wrong corners).
#include "structured/structured_fixture.h"

#include <algorithm>

#include "common/source_loc.h"

using namespace structured_test;

namespace {

// 2 x 1 rectangle: 5 nodes with Progression 1.5 along x (curve 3 reversed so that both
// sides match), 4 nodes along y.
geo::Model graded(const std::string& arrangement = "Left", bool recombine = false) {
  geo::Model m;
  rectangle(m, 2, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, -3}, 5, 1, 1.5);
  m.tables().mesh.setTransfiniteCurve(m, {2, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, arrangement, {});
  if (recombine) m.tables().mesh.setRecombine(m, 2, 1, true);
  return m;
}

// The x of curve 1's nodes, from point 1 to point 2.
std::vector<double> sideX(const Meshed& r) {
  std::vector<double> x{0.};
  for (mesh::Tag t : r.mesh.find(1, 1)->nodeTags) x.push_back(r.at(t)[0]);
  x.push_back(2.);
  return x;
}

TEST(Transfinite, GridNodesInterpolateTheBoundary) {
  Meshed r = meshModel(graded(), 2);
  const mesh::MeshEntity* s = r.mesh.find(2, 1);
  ASSERT_EQ(s->numNodes(), 3u * 2u);  // (5-2) x (4-2) interior nodes
  std::vector<double> x = sideX(r);
  ASSERT_EQ(x.size(), 5u);
  // Progression 1.5: each interval 1.5 times the previous one.
  for (int i = 1; i + 1 < 5; ++i) EXPECT_NEAR((x[i + 1] - x[i]) / (x[i] - x[i - 1]), 1.5, 1e-6);
  // The top side's x (curve 3 runs from x = 2 to 0), equal to the bottom's to 1e-8.
  std::vector<double> top{2.};
  for (mesh::Tag t : r.mesh.find(1, 3)->nodeTags) top.push_back(r.at(t)[0]);
  top.push_back(0.);
  std::reverse(top.begin(), top.end());
  // Interior nodes i by i, j by j, at the interpolation of the bottom and top x, y_j.
  size_t k = 0;
  for (int i = 1; i < 4; ++i)
    for (int j = 1; j < 3; ++j, ++k) {
      V3 p{s->xyz[3 * k], s->xyz[3 * k + 1], s->xyz[3 * k + 2]};
      EXPECT_NEAR(p[0], x[i], 1e-7) << "node " << k;
      EXPECT_NEAR(p[0], (1 - j / 3.) * x[i] + j / 3. * top[i], 1e-12) << "node " << k;
      EXPECT_NEAR(p[1], j / 3., 1e-12) << "node " << k;
      EXPECT_EQ(p[2], 0.);
    }
}

TEST(Transfinite, TrianglesCoverTheSurfaceOrientedLikeItsLoop) {
  Meshed r = meshModel(graded(), 2);
  const mesh::ElementBlock* t = r.block(2, 1, 2);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), 2u * 4u * 3u);
  EXPECT_EQ(r.count(2, 1, 3), 0u);
  EXPECT_NEAR(areaAlong(r, *t, {0, 0, 1}), 2.0, 1e-12);
}

TEST(Transfinite, ReversedLoopGivesElementsAlongItsNormal) {
  geo::Model m;
  rectangle(m, 2, 1);
  m.addCurveLoop(2, {-4, -3, -2, -1});
  m.addPlaneSurface(2, {2});
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  m.tables().mesh.setTransfiniteSurface(m, 2, "Left", {});
  Meshed r = meshModel(m, 2);
  EXPECT_NEAR(areaAlong(r, *r.block(2, 1, 2), {0, 0, 1}), 2.0, 1e-12);
  EXPECT_NEAR(areaAlong(r, *r.block(2, 2, 2), {0, 0, -1}), 2.0, 1e-12);
}

TEST(Transfinite, RecombineGivesQuadrangles) {
  Meshed r = meshModel(graded("Left", true), 2);
  EXPECT_EQ(r.count(2, 1, 2), 0u);
  const mesh::ElementBlock* q = r.block(2, 1, 3);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->size(), 4u * 3u);
  EXPECT_NEAR(areaAlong(r, *q, {0, 0, 1}), 2.0, 1e-12);
  // Mesh.RecombineAll does the same without Recombine Surface.
  mesh::SurfaceMeshSettings all;
  all.recombineAll = true;
  EXPECT_EQ(meshModel(graded(), 2, all).count(2, 1, 3), 12u);
}

// Which diagonal each cell's two triangles share: +1 for (i,j)-(i+1,j+1), -1 for the other.
std::vector<int> diagonals(const Meshed& r) {
  const mesh::ElementBlock* t = r.block(2, 1, 2);
  std::vector<int> out;
  for (size_t k = 0; k + 1 < t->size(); k += 2) {
    std::vector<V3> shared;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (t->nodes[3 * k + a] == t->nodes[3 * k + 3 + b])
          shared.push_back(r.at(t->nodes[3 * k + a]));
    EXPECT_EQ(shared.size(), 2u);
    const double slope = (shared[1][1] - shared[0][1]) * (shared[1][0] - shared[0][0]);
    out.push_back(slope > 0 ? 1 : -1);
  }
  return out;
}

TEST(Transfinite, ArrangementsChooseGmshsDiagonals) {
  // Cells in order i = 0..3 (x), j = 0..2 (y).
  auto expect = [](auto rule) {
    std::vector<int> d;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) d.push_back(rule(i, j));
    return d;
  };
  EXPECT_EQ(diagonals(meshModel(graded("Left"), 2)), expect([](int, int) { return -1; }));
  EXPECT_EQ(diagonals(meshModel(graded("Right"), 2)), expect([](int, int) { return 1; }));
  auto alt = expect([](int i, int j) { return (i + j) % 2 ? 1 : -1; });
  EXPECT_EQ(diagonals(meshModel(graded("Alternate"), 2)), alt);
  EXPECT_EQ(diagonals(meshModel(graded("AlternateRight"), 2)), alt);
  EXPECT_EQ(diagonals(meshModel(graded("AlternateLeft"), 2)),
            expect([](int i, int j) { return (i + j) % 2 ? -1 : 1; }));
}

TEST(Transfinite, OppositeSidesMustMatch) {
  geo::Model m;
  rectangle(m, 2, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1}, 5, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {3}, 6, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {2, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  try {
    meshModel(m, 2);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_STREQ(e.what(),
                 "Surface 1 cannot be meshed using the transfinite algorithm (non-matching number "
                 "of nodes on "
                 "opposite sides 5 != 4 or 3 != 3)");
  }
}

TEST(Transfinite, FiveCurvesWithCornersGiven) {
  // The bottom side is made of two curves (1-5, 5-2): 3 + 3 intervals against 6 on top.
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(5, {1, 0, 0});
  m.addPoint(2, {2, 0, 0});
  m.addPoint(3, {2, 1, 0});
  m.addPoint(4, {0, 1, 0});
  m.addCurve(1, geo::CurveType::Line, {1, 5});
  m.addCurve(5, geo::CurveType::Line, {5, 2});
  m.addCurve(2, geo::CurveType::Line, {2, 3});
  m.addCurve(3, geo::CurveType::Line, {3, 4});
  m.addCurve(4, geo::CurveType::Line, {4, 1});
  m.addCurveLoop(1, {1, 5, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.tables().mesh.setTransfiniteCurve(m, {1, 5}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {3}, 7, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {2, 4}, 3, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {1, 2, 3, 4});
  m.tables().mesh.setRecombine(m, 2, 1, true);
  Meshed r = meshModel(m, 2);
  EXPECT_EQ(r.count(2, 1, 3), 6u * 2u);
  EXPECT_EQ(r.mesh.find(2, 1)->numNodes(), 5u * 1u);
  EXPECT_NEAR(areaAlong(r, *r.block(2, 1, 3), {0, 0, 1}), 2.0, 1e-12);
  // Without the corners the 5 curves give 5 corners: Gmsh's error.
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  EXPECT_THROW(meshModel(m, 2), ScriptError);
}

TEST(Transfinite, ThreeSidedGridIsDegenerateAtTheFirstCorner) {
  geo::Model m;
  polygon(m, {{0, 0, 0}, {2, 0, 0}, {1, 1.5, 0}});
  m.tables().mesh.setTransfiniteCurve(m, {1, 3}, 5, 1, 1.);  // L = 4
  m.tables().mesh.setTransfiniteCurve(m, {2}, 4, 1, 1.);     // H = 3
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  Meshed r = meshModel(m, 2);
  // A fan of H triangles at corner 1, then 2 triangles per cell of the L - 1 other columns.
  EXPECT_EQ(r.count(2, 1, 2), 3u + 2u * 3u * 3u);
  EXPECT_EQ(r.mesh.find(2, 1)->numNodes(), 3u * 2u);
  EXPECT_NEAR(areaAlong(r, *r.block(2, 1, 2), {0, 0, 1}), 1.5, 1e-12);
  m.tables().mesh.setRecombine(m, 2, 1, true);
  Meshed q = meshModel(m, 2);
  EXPECT_EQ(q.count(2, 1, 2), 3u);
  EXPECT_EQ(q.count(2, 1, 3), 9u);
}

TEST(Transfinite, TransfiniteTriGivesARegularTriangleGrid) {
  // Mesh.TransfiniteTri with three sides of 5 intervals: row i has i - 1 interior
  // nodes, and the 5 x 5 triangles of this plane triangle have equal areas.
  geo::Model m;
  polygon(m, {{0, 0, 0}, {2, 0, 0}, {1, 1.5, 0}});
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3}, 6, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  mesh::SurfaceMeshSettings tri;
  tri.transfiniteTri = true;
  Meshed r = meshModel(m, 2, tri);
  EXPECT_EQ(r.mesh.find(2, 1)->numNodes(), 0u + 1u + 2u + 3u);
  const mesh::ElementBlock* t = r.block(2, 1, 2);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), 25u);
  EXPECT_NEAR(areaAlong(r, *t, {0, 0, 1}), 1.5, 1e-12);
  for (size_t k = 0; k < t->size(); ++k) {
    V3 a = vectorArea(r, &t->nodes[3 * k], 3);
    EXPECT_NEAR(a[2], 1.5 / 25, 1e-12) << "triangle " << k;  // a uniform grid of an affine triangle
  }
  // With Recombine: one triangle per row, the rest quadrangles.
  for (const char* arrangement : {"Left", "Right", "Alternate"}) {
    m.tables().mesh.setTransfiniteSurface(m, 1, arrangement, {});
    m.tables().mesh.setRecombine(m, 2, 1, true);
    Meshed q = meshModel(m, 2, tri);
    EXPECT_EQ(q.count(2, 1, 2), 5u) << arrangement;
    EXPECT_EQ(q.count(2, 1, 3), 10u) << arrangement;
    EXPECT_NEAR(
        areaAlong(q, *q.block(2, 1, 2), {0, 0, 1}) + areaAlong(q, *q.block(2, 1, 3), {0, 0, 1}),
        1.5, 1e-12)
        << arrangement;
  }
}

TEST(Transfinite, FilledSurfaceNodesLieOnTheSurface) {
  // A 4-sided filling bounded by a bent spline: nodes from the (u, v) interpolation
  // mapped onto the surface, elements along its normal.
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {2, 0, 0.3});
  m.addPoint(3, {2, 1, 0});
  m.addPoint(4, {0, 1, 0.5});
  m.addPoint(5, {1, -0.3, 0.2});
  m.addCurve(1, geo::CurveType::Spline, {1, 5, 2});
  m.addCurve(2, geo::CurveType::Line, {2, 3});
  m.addCurve(3, geo::CurveType::Line, {3, 4});
  m.addCurve(4, geo::CurveType::Line, {4, 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addSurfaceFilling(1, {1});
  m.tables().mesh.setTransfiniteCurve(m, {1, 3}, 6, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {2, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  Meshed r = meshModel(m, 2);
  const mesh::MeshEntity* s = r.mesh.find(2, 1);
  ASSERT_EQ(s->numNodes(), 4u * 2u);
  geo::SurfaceGeom g = m.surfaceGeom(1);
  for (size_t i = 0; i < s->numNodes(); ++i) {
    geo::Vec3 p = g.point(s->params[2 * i], s->params[2 * i + 1]);
    EXPECT_NEAR(p.x(), s->xyz[3 * i], 1e-12);
    EXPECT_NEAR(p.z(), s->xyz[3 * i + 2], 1e-12);
  }
  const mesh::ElementBlock* t = r.block(2, 1, 2);
  ASSERT_EQ(t->size(), 2u * 5u * 3u);
  for (size_t k = 0; k < t->size(); ++k) {
    V3 a = vectorArea(r, &t->nodes[3 * k], 3);
    const mesh::Tag n0 = t->nodes[3 * k];
    geo::Vec3 x(r.at(n0)[0], r.at(n0)[1], r.at(n0)[2]);
    Eigen::Vector2d uv = g.project(x);
    geo::Vec3 n = g.normal(uv[0], uv[1]);
    EXPECT_GT(a[0] * n.x() + a[1] * n.y() + a[2] * n.z(), 0) << "triangle " << k;
  }
}

TEST(Transfinite, SmootherKeepsTheBoundaryAndMovesInteriorNodes) {
  // A trapezoid, whose TFI grid the elliptic smoother changes.
  geo::Model m;
  polygon(m, {{0, 0, 0}, {3, 0, 0}, {2, 1, 0}, {0.5, 2, 0}});
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 6, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  Meshed plain = meshModel(m, 2);
  m.tables().mesh.setSmoothing(m, 1, 10);
  Meshed smooth = meshModel(m, 2);
  const mesh::MeshEntity *a = plain.mesh.find(2, 1), *b = smooth.mesh.find(2, 1);
  ASSERT_EQ(a->numNodes(), b->numNodes());
  double moved = 0;
  for (size_t i = 0; i < a->xyz.size(); ++i)
    moved = std::max(moved, std::abs(a->xyz[i] - b->xyz[i]));
  EXPECT_GT(moved, 1e-3);
  EXPECT_LT(moved, 0.5);
  const double area =
      0.5 * std::abs(3 * 1 - 2 * 0 + 2 * 2 - 0.5 * 1 + 0.5 * 0 - 0 * 2);  // shoelace
  EXPECT_NEAR(areaAlong(smooth, *smooth.block(2, 1, 2), {0, 0, 1}), area, 1e-9);
}

}  // namespace
