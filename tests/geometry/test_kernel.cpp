// Kernel interface tests: the built-in kernel seen only through geo::Kernel (tags,
// adjacency with orientations, wires, shells, shapes, boxes) and the operations written
// once over the interface (Boundary, CombinedBoundary, PointsOf, BoundingBox). The
// expected lists are what /usr/bin/gmsh 4.8.4 prints for the .geo in each comment.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/kernel.h"
#include "geometry/model.h"
#include "tests/geometry/dimtags.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

// Square [x0, x0 + w]^2 at height z with points p..p+3, lines l..l+3, loop and surface l.
void square(Model& m, int p, int l, double x0, double w, double z) {
  m.addPoint(p, {x0, x0, z}, 1);
  m.addPoint(p + 1, {x0 + w, x0, z}, 1);
  m.addPoint(p + 2, {x0 + w, x0 + w, z}, 1);
  m.addPoint(p + 3, {x0, x0 + w, z}, 1);
  for (int i = 0; i < 4; i++) m.addCurve(l + i, CurveType::Line, {p + i, p + (i + 1) % 4});
  m.addCurveLoop(l, {l, l + 1, l + 2, l + 3});
  m.addPlaneSurface(l, {l});
}

// The hollow cube of the gmsh script below, built through the model's commands:
//   Point(1..4), Line(1..4), Curve Loop(1), Plane Surface(1): square [0,3]^2 at z=0;
//   a[] = Extrude {0,0,3} { Surface{1}; };
//   Point(101..104), Line(101..104), ..., Plane Surface(101): square [1,2]^2 at z=1;
//   b[] = Extrude {0,0,1} { Surface{101}; };
//   ba[] = Boundary{Volume{a[1]};}; bb[] = Boundary{Volume{b[1]};};
//   Delete { Volume{a[1], b[1]}; }
//   Surface Loop(200) = {ba[]}; Surface Loop(201) = {bb[]}; Volume(300) = {200, 201};
struct HollowCube : ::testing::Test {
  Model model;
  const Kernel& k = model;
  GeoSettings s;
  Log log;
  void SetUp() override {
    ExtrudeTransform t;
    square(model, 1, 1, 0., 3., 0.);
    t.translation = {0, 0, 3};
    const std::vector<DimTag> a = model.extrude({{2, 1}}, t, nullptr, s, log);
    square(model, 101, 101, 1., 1., 1.);
    t.translation = {0, 0, 1};
    const std::vector<DimTag> b = model.extrude({{2, 101}}, t, nullptr, s, log);
    ASSERT_EQ(tagsOf(a), (std::vector<int>{26, 1, 13, 17, 21, 25}));
    ASSERT_EQ(tagsOf(b), (std::vector<int>{126, 2, 113, 117, 121, 125}));
    const std::vector<int> ba = tagsOf(boundary(k, {{3, 1}}, false));
    const std::vector<int> bb = tagsOf(boundary(k, {{3, 2}}, false));
    model.remove({{3, 1}, {3, 2}}, false);
    model.addSurfaceLoop(200, ba);
    model.addSurfaceLoop(201, bb);
    model.addVolume(300, {200, 201});
  }
};

}  // namespace

// gmsh: ba = -1 26 13 17 21 25; bb = -101 126 113 117 121 125;
// Boundary{Volume{300};} = -1 26 13 17 21 25 101 -126 -113 -117 -121 -125.
TEST_F(HollowCube, ShellsAndBoundary) {
  EXPECT_EQ(k.kernelName(), "Built-in");
  EXPECT_EQ(k.entityTags(3), (std::vector<int>{300}));
  EXPECT_TRUE(k.hasEntity(3, -300));
  EXPECT_FALSE(k.hasEntity(3, 1));
  EXPECT_EQ(k.maxEntityTag(3), 300);
  const auto shells = k.volumeShells(300);
  ASSERT_EQ(shells.size(), 2u);
  EXPECT_EQ(shells[0], (std::vector<int>{-1, 26, 13, 17, 21, 25}));
  EXPECT_EQ(shells[1], (std::vector<int>{101, -126, -113, -117, -121, -125}));
  EXPECT_EQ(tagsOf(boundary(k, {{3, 300}}, false)),
            (std::vector<int>{-1, 26, 13, 17, 21, 25, 101, -126, -113, -117, -121, -125}));
  // The model's own Boundary is the interface's.
  EXPECT_EQ(tagsOf(model.boundary({{3, 300}}, false)), tagsOf(boundary(k, {{3, 300}}, false)));
}

// gmsh: CombinedBoundary{Volume{300};} = -1 13 17 21 25 26 101 -113 -117 -121 -125 -126;
// PointsOf{Volume{300};} = 1 2 3 4 5 6 10 14 101 102 103 104 105 106 110 114;
// BoundingBox Volume{300} = 0 0 0 3 3 3.
TEST_F(HollowCube, CombinedBoundaryPointsAndBox) {
  EXPECT_EQ(tagsOf(boundary(k, {{3, 300}}, true)),
            (std::vector<int>{-1, 13, 17, 21, 25, 26, 101, -113, -117, -121, -125, -126}));
  EXPECT_EQ(pointsOf(k, {{3, 300}}),
            (std::vector<int>{1, 2, 3, 4, 5, 6, 10, 14, 101, 102, 103, 104, 105, 106, 110, 114}));
  const BoundingBox box = boundingBox(k, {{3, 300}});
  EXPECT_EQ(box.min, Vec3(0, 0, 0));
  EXPECT_EQ(box.max, Vec3(3, 3, 3));
  const BoundingBox inner = boundingBox(k, {{2, 126}});
  EXPECT_EQ(inner.min, Vec3(1, 1, 2));
  EXPECT_EQ(inner.max, Vec3(2, 2, 2));
  // Surfaces inside [0.5, 2.5]^3: the inner cube's six faces only.
  EXPECT_EQ(entitiesInBox(k, Vec3::Constant(0.5), Vec3::Constant(2.5), 2),
            (std::vector<int>{101, 113, 117, 121, 125, 126}));
  EXPECT_EQ(maxEntityTag(k), 300);
}

// Adjacency of curves and surfaces, and the shapes the meshers evaluate.
TEST_F(HollowCube, CurvesSurfacesAndShapes) {
  EXPECT_EQ(k.curveEndPoints(2), (std::pair<int, int>{2, 3}));
  EXPECT_EQ(k.curveEndPoints(-2), (std::pair<int, int>{3, 2}));
  EXPECT_EQ(tagsOf(entityBoundary(k, {1, -2})), (std::vector<int>{3, 2}));
  EXPECT_EQ(k.surfaceWires(1), (std::vector<std::vector<int>>{{1, 2, 3, 4}}));
  EXPECT_EQ(k.pointPosition(3), Vec3(3, 3, 0));
  EXPECT_EQ(k.pointSize(3), 1.);

  const auto c = k.curveShape(-2);  // from (3,3,0) back to (3,0,0)
  EXPECT_EQ(c->range().min, 0.);
  EXPECT_EQ(c->range().max, 1.);
  EXPECT_FALSE(c->closed());
  EXPECT_NEAR((c->point(0.) - Vec3(3, 3, 0)).norm(), 0., 1e-14);
  EXPECT_NEAR((c->point(0.25) - Vec3(3, 2.25, 0)).norm(), 0., 1e-14);
  EXPECT_NEAR((c->d1(0.5) - Vec3(0, -3, 0)).norm(), 0., 1e-12);
  Vec3 closest;
  EXPECT_NEAR(c->project(Vec3(4, 1, 0), &closest), 2. / 3., 1e-9);
  EXPECT_NEAR((closest - Vec3(3, 1, 0)).norm(), 0., 1e-9);

  const auto f = k.surfaceShape(1);
  EXPECT_TRUE(f->planar());
  EXPECT_FALSE(f->periodic(0));
  EXPECT_NEAR(std::abs(f->normal(0.3, 0.3).z()), 1., 1e-14);
  const Eigen::Vector2d uv = f->project(Vec3(1, 2, 5));
  EXPECT_NEAR((f->point(uv[0], uv[1]) - Vec3(1, 2, 0)).norm(), 0., 1e-12);
  const Eigen::Vector2d onCurve = k.curveParamOnSurface(1, 2, 0.5, 0);
  EXPECT_NEAR((f->point(onCurve[0], onCurve[1]) - Vec3(3, 1.5, 0)).norm(), 0., 1e-12);
  // The lateral surface 13 of the extrusion is not planar in the built-in kernel's
  // sense (a ruled surface), but its points are on the plane y = 0.
  const auto lat = k.surfaceShape(13);
  EXPECT_FALSE(lat->planar());
  EXPECT_NEAR(lat->point(0.4, 0.7).y(), 0., 1e-12);
}

TEST_F(HollowCube, UnknownEntitiesAreErrors) {
  EXPECT_THROW(k.curveEndPoints(999), ScriptError);
  EXPECT_THROW(k.volumeShells(1), ScriptError);
  EXPECT_THROW(entityBoundary(k, {0, 555}), ScriptError);
  EXPECT_THROW(entityBoundary(k, {4, 1}), ScriptError);
}

// What the meshers read beyond shapes (geo::Kernel's optional queries), from the
// construction above: the lateral surface 13 is swept from line 1 by {0,0,3}, the top
// 26 copies surface 1; the points span [0,3]^3.
TEST_F(HollowCube, MeshingQueries) {
  const ExtrusionInfo* lateral = k.extrusion(2, 13);
  ASSERT_NE(lateral, nullptr);
  EXPECT_EQ(lateral->mode, ExtrusionInfo::Extruded);
  EXPECT_EQ(std::abs(lateral->source), 1);
  EXPECT_EQ(lateral->transform.translation, Vec3(0, 0, 3));
  EXPECT_FALSE(lateral->layers.enabled);
  const ExtrusionInfo* top = k.extrusion(2, 26);
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->mode, ExtrusionInfo::Copied);
  EXPECT_EQ(std::abs(top->source), 1);
  EXPECT_EQ(k.extrusion(2, 1), nullptr);
  EXPECT_EQ(k.extrusion(1, 2), nullptr);
  EXPECT_EQ(k.extrusion(3, 300), nullptr);
  EXPECT_FALSE(k.boundaryLayerEntity(1, 2));
  EXPECT_FALSE(k.boundaryLayerEntity(2, 13));

  const BoundingBox box = k.modelBox();
  EXPECT_EQ(box.min, Vec3(0, 0, 0));
  EXPECT_EQ(box.max, Vec3(3, 3, 3));
  EXPECT_DOUBLE_EQ(modelSize(k), std::sqrt(27.));
  const std::vector<MeshPoint> points = k.meshPoints();
  ASSERT_EQ(points.size(), k.entityTags(0).size());
  EXPECT_EQ(points[2].tag, 3);
  EXPECT_EQ(points[2].x, Vec3(3, 3, 0));
  EXPECT_EQ(points[2].size, 1.);
}

// A quarter circle sweeps pi/2; a closed BSpline does not pass through its end point
// (gmsh 4.8.4 meshes `BSpline(1) = {1, 2, 3, 1};` from the curve's start, not from
// point 1).
TEST(KernelQueries, ConicAngleAndClosedBSpline) {
  Model m;
  const Kernel& k = m;
  m.addPoint(1, {1, 0, 0});
  m.addPoint(2, {0, 0, 0});
  m.addPoint(3, {0, 1, 0});
  m.addCircleArc(1, 1, 2, 3);
  m.addCurve(2, CurveType::BSpline, {1, 3, 2, 1});
  m.addCurve(3, CurveType::Line, {1, 3});
  EXPECT_EQ(k.curveForm(1), CurveForm::Conic);
  EXPECT_NEAR(k.conicAngle(1), M_PI / 2, 1e-14);
  EXPECT_TRUE(k.curvePassesThroughEnds(1));
  EXPECT_FALSE(k.curvePassesThroughEnds(2));
  EXPECT_TRUE(k.curvePassesThroughEnds(3));
  EXPECT_EQ(k.modelBox().max, Vec3(1, 1, 0));
}

// The forms of the built-in kernel's surfaces (Kernel::surfaceForm): Gmsh's
//   Plane Surface(1) (and its extrusion's top 26): Plane; the lateral surface 13 swept
//   from line 1: Extruded; Surface(5) = {4-sided loop}: Ruled; a 3-sided one: Triangle;
//   after PolarSphere(1) = {c, p}, a Plane Surface of points on it: OnSphere.
TEST_F(HollowCube, SurfaceForms) {
  EXPECT_EQ(k.surfaceForm(1), SurfaceForm::Plane);
  EXPECT_EQ(k.surfaceForm(26), SurfaceForm::Plane);
  EXPECT_EQ(k.surfaceForm(13), SurfaceForm::Extruded);
  EXPECT_FALSE(k.boundaryLayerEntity(0, 1));
}

TEST(KernelQueries, FillingAndSphereForms) {
  Model m;
  const Kernel& k = m;
  m.addPoint(1, {0, 0, 0}), m.addPoint(2, {1, 0, 0.2}), m.addPoint(3, {1, 1, 0});
  m.addPoint(4, {0, 1, 0.3});
  for (int i = 0; i < 4; ++i) m.addCurve(i + 1, CurveType::Line, {i + 1, (i + 1) % 4 + 1});
  m.addCurve(5, CurveType::Line, {3, 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addCurveLoop(2, {1, 2, 5});
  m.addSurfaceFilling(5, {1});
  m.addSurfaceFilling(6, {2});
  EXPECT_EQ(k.surfaceForm(5), SurfaceForm::Ruled);
  EXPECT_EQ(k.surfaceForm(6), SurfaceForm::Triangle);
  m.addPoint(10, {0, 0, 5}), m.addPoint(11, {0, 0, 6});
  m.addPolarSphere(1, 10, 11);
  m.addPoint(12, {0, 0, 0}), m.addPoint(13, {0.5, 0, 0}), m.addPoint(14, {0, 0.5, 0});
  m.addCurve(12, CurveType::Line, {12, 13}), m.addCurve(13, CurveType::Line, {13, 14});
  m.addCurve(14, CurveType::Line, {14, 12});
  m.addCurveLoop(3, {12, 13, 14});
  m.addPlaneSurface(7, {3});
  EXPECT_EQ(k.surfaceForm(7), SurfaceForm::OnSphere);
  EXPECT_FALSE(k.surfaceShape(7)->planar());
}
