// Surface evaluation tests: positions against the mesh nodes gmsh 4.8.4 places on
// the same surfaces (u, v and x, y, z read from `gmsh surf.geo -2` with
// Mesh.SaveParametric), normals and derivatives against closed forms and finite
// differences, projections back to (u, v).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/model.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

struct SurfaceNode {
  int surface;
  double u, v, x, y, z;
};

// surf.geo (every surface Transfinite, every curve Transfinite = 4):
//  1: Point(1..4) = {0,0,2},{3,0,2},{3,2,2.5},{0,2,2.5}; Line(1..4); Plane Surface(1)
//  2: Point(11..15) = {10,0,0},{12,0,0.5},{12.5,2,0},{10,2,1},{11,-0.5,0.3};
//     Spline(11)={11,15,12}; Line(12)={12,13}; Line(13)={13,14}; Line(14)={14,11};
//     Surface(2) = {2}   (4-sided filling)
//  3: Point(21..23) = {20,0,0},{22,0,0.4},{21,2,1}; Line(21..23); Surface(3) (3 sides)
//  4: Point(30..33) = {30,0,0},{31,0,0},{30,1,0},{30,0,1}; Circle(31)={31,30,32};
//     Circle(32)={32,30,33}; Circle(33)={33,30,31}; Surface(4) (sphere octant)
//  5: Point(41)={41,0,0}; Point(42)={42,0,1}; Line(41)={41,42};
//     e[] = Extrude {{0,0,1},{40,0,0},Pi/3} { Curve{41}; };    -> 42 45
//  6: Point(51)={51,0,0}; Point(52)={52,0,0}; Line(51)={51,52};
//     f[] = Extrude {{0,0,2},{0,0,1},{50,0,0},Pi/4} { Curve{51}; };  -> 52 55
void surfGeo(Model& m, std::vector<DimTag>& e, std::vector<DimTag>& f) {
  GeoSettings s;
  Log log;
  auto pt = [&](int t, double x, double y, double z) { m.addPoint(t, {x, y, z}, 1.); };
  pt(1, 0, 0, 2), pt(2, 3, 0, 2), pt(3, 3, 2, 2.5), pt(4, 0, 2, 2.5);
  for (int i = 0; i < 4; i++) m.addCurve(1 + i, CurveType::Line, {1 + i, 1 + (i + 1) % 4});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  pt(11, 10, 0, 0), pt(12, 12, 0, 0.5), pt(13, 12.5, 2, 0), pt(14, 10, 2, 1), pt(15, 11, -0.5, 0.3);
  m.addCurve(11, CurveType::Spline, {11, 15, 12});
  m.addCurve(12, CurveType::Line, {12, 13});
  m.addCurve(13, CurveType::Line, {13, 14});
  m.addCurve(14, CurveType::Line, {14, 11});
  m.addCurveLoop(2, {11, 12, 13, 14});
  m.addSurfaceFilling(2, {2});
  pt(21, 20, 0, 0), pt(22, 22, 0, 0.4), pt(23, 21, 2, 1);
  for (int i = 0; i < 3; i++) m.addCurve(21 + i, CurveType::Line, {21 + i, 21 + (i + 1) % 3});
  m.addCurveLoop(3, {21, 22, 23});
  m.addSurfaceFilling(3, {3});
  pt(30, 30, 0, 0), pt(31, 31, 0, 0), pt(32, 30, 1, 0), pt(33, 30, 0, 1);
  m.addCircleArc(31, 31, 30, 32);
  m.addCircleArc(32, 32, 30, 33);
  m.addCircleArc(33, 33, 30, 31);
  m.addCurveLoop(4, {31, 32, 33});
  m.addSurfaceFilling(4, {4});
  pt(41, 41, 0, 0), pt(42, 42, 0, 1);
  m.addCurve(41, CurveType::Line, {41, 42});
  ExtrudeTransform rot;
  rot.kind = ExtrudeKind::Rotate;
  rot.axis = {0, 0, 1};
  rot.point = {40, 0, 0};
  rot.angle = M_PI / 3;
  e = m.extrude({{1, 41}}, rot, nullptr, s, log);
  pt(51, 51, 0, 0), pt(52, 52, 0, 0);
  m.addCurve(51, CurveType::Line, {51, 52});
  ExtrudeTransform twist;
  twist.kind = ExtrudeKind::TranslateRotate;
  twist.translation = {0, 0, 2};
  twist.axis = {0, 0, 1};
  twist.point = {50, 0, 0};
  twist.angle = M_PI / 4;
  f = m.extrude({{1, 51}}, twist, nullptr, s, log);
}

// Generated from gmsh 4.8.4: surface tag, u, v, x, y, z of the mesh nodes of surf.geo.
const SurfaceNode kSurfaceNodes[] = {
    {1, 0.6871842709375341, 0.9999999999982848, 0.9999999999982848, 0.6666666666678863, 2.166666666666972},
    {1, 1.374368541873182, 1.000000000000544, 1.000000000000544, 1.333333333333943, 2.333333333333486},
    {1, 0.687184270936098, 1.999999999998087, 1.999999999998087, 0.6666666666664932, 2.166666666666623},
    {1, 1.374368541872014, 2.000000000000012, 2.000000000000012, 1.33333333333281, 2.333333333333203},
    {2, 0.3230570283037063, 0.3333333333339836, 10.69995689465814, 0.4020505078019548, 0.3597949492202698},
    {2, 0.3281951808185739, 0.6666666666669883, 10.76578875524339, 1.199261001243577, 0.515976309466583},
    {2, 0.6722127844211707, 0.3333333333332808, 11.45646103291252, 0.398799697873128, 0.3601200302126772},
    {2, 0.6694397255439806, 0.6666666666664129, 11.5620260262692, 1.19846031529382, 0.345434105698578},
    {3, 0.3333333333337001, 0.111111111111268, 20.55555555555613, 0.222222222222536, 0.2000000000002409},
    {3, 0.333333333334096, 0.2222222222227543, 20.44444444444544, 0.4444444444455087, 0.2666666666672911},
    {3, 0.6666666666669026, 0.2222222222220223, 21.11111111111178, 0.4444444444440445, 0.3999999999999744},
    {3, 0.6666666666671698, 0.4444444444444809, 20.88888888888986, 0.8888888888889619, 0.5333333333335565},
    {4, 0.3653721343035201, 0.1233153789537103, 30.88425417313002, 0.4081807679349603, 0.2268986954351322},
    {4, 0.3650938255754076, 0.2419819927166958, 30.88442703622842, 0.2265269405529715, 0.4080126993022648},
    {4, 0.6981228523511149, 0.2306144634505392, 30.52324900425798, 0.7424075089892554, 0.4183796961366528},
    {4, 0.6980282812870519, 0.4689696988827463, 30.52315765560805, 0.415816805246604, 0.7439102444873326},
    {45, 0.3333333333328253, 0.3333333350934333, 41.25292349354019, 0.4560268600767381, 0.3333333333328253},
    {45, 0.3333333333327338, 0.6666666697284497, 41.02139258807689, 0.8570501495232149, 0.3333333333327338},
    {45, 0.6666666666661374, 0.3333333355031818, 41.56615436668076, 0.5700335757679771, 0.6666666666661374},
    {45, 0.6666666666660479, 0.6666666695598483, 41.27674073528537, 1.071312686678683, 0.6666666666660479},
    {55, 0.3333333333330778, 0.3333289960918536, 51.28790227725386, 0.3450876729491175, 0.6666579921837072},
    {55, 0.3333333333328223, 0.6666710062119054, 51.15469826619153, 0.6666706021947375, 1.333342012423811},
    {55, 0.6666666666652832, 0.3333273388681337, 51.60987840801415, 0.4313574958001984, 0.6666546777362674},
    {55, 0.6666666666638998, 0.6666726635734013, 51.44337174798938, 0.833340131563721, 1.333345327146803},
};

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

struct Surfaces : ::testing::Test {
  Model m;
  std::vector<DimTag> e, f;
  void SetUp() override { surfGeo(m, e, f); }
};

}  // namespace

TEST_F(Surfaces, ExtrudeTags) {
  ASSERT_GE(e.size(), 2u);
  ASSERT_GE(f.size(), 2u);
  EXPECT_EQ(e[0].tag, 42);
  EXPECT_EQ(e[1].tag, 45);
  EXPECT_EQ(f[0].tag, 52);
  EXPECT_EQ(f[1].tag, 55);
}

TEST_F(Surfaces, PositionsMatchGmshNodes) {
  for (const SurfaceNode& n : kSurfaceNodes) {
    SCOPED_TRACE(::testing::Message() << "surface " << n.surface << " uv=" << n.u << "," << n.v);
    SurfaceGeom g = m.surfaceGeom(n.surface);
    expectNear(g.point(n.u, n.v), Vec3(n.x, n.y, n.z), 1e-9);
  }
}

TEST_F(Surfaces, ProjectionRecoversGmshParameters) {
  for (const SurfaceNode& n : kSurfaceNodes) {
    SCOPED_TRACE(::testing::Message() << "surface " << n.surface << " uv=" << n.u << "," << n.v);
    SurfaceGeom g = m.surfaceGeom(n.surface);
    Eigen::Vector2d uv = g.project(Vec3(n.x, n.y, n.z));
    EXPECT_NEAR(uv[0], n.u, 1e-6);
    EXPECT_NEAR(uv[1], n.v, 1e-6);
  }
}

// Plane Surface(1): Gmsh's frame has u along (0, 2, 0.5)/|.| and v along x, origin
// (0,0,2); its normal is perpendicular to both.
TEST_F(Surfaces, PlaneFrame) {
  SurfaceGeom g = m.surfaceGeom(1);
  expectNear(g.axisU, Vec3(0, 2, 0.5).normalized(), 1e-15);
  expectNear(g.axisV, Vec3(1, 0, 0), 1e-15);
  expectNear(g.origin, Vec3(0, 0, 2), 1e-15);
  expectNear(g.du(0.3, 0.2), g.axisU, 0);
  expectNear(g.normal(0.3, 0.2).cross(Vec3(0, -0.5, 2).normalized()), Vec3::Zero(), 1e-15);
  EXPECT_NEAR(g.u1 - g.u0, std::hypot(2, 0.5), 1e-12);
  EXPECT_NEAR(g.v1 - g.v0, 3, 1e-12);
}

// The octant filling lies on the unit sphere around (30,0,0); its normal is radial.
TEST_F(Surfaces, SpherePatch) {
  SurfaceGeom g = m.surfaceGeom(4);
  EXPECT_TRUE(g.sphere);
  for (double u : {0.2, 0.5, 0.8})
    for (double v : {0.1, 0.3 * u}) {
      Vec3 p = g.point(u, v);
      EXPECT_NEAR((p - Vec3(30, 0, 0)).norm(), 1., 1e-12);
      EXPECT_NEAR(std::abs(g.normal(u, v).dot((p - Vec3(30, 0, 0)).normalized())), 1., 1e-5);
    }
}

// The revolved line (surface 45) is exact: P(u, v) is the line point at u rotated by
// v Pi/3 about the axis x=40 (z direction); derivatives match closed forms.
TEST_F(Surfaces, RevolutionClosedForm) {
  SurfaceGeom g = m.surfaceGeom(45);
  for (double u : {0., 0.4, 1.})
    for (double v : {0., 0.5, 1.}) {
      const double a = v * M_PI / 3, r = 1 + u;
      Vec3 expected(40 + r * std::cos(a), r * std::sin(a), u);
      expectNear(g.point(u, v), expected, 1e-14);
      expectNear(g.du(u, v), Vec3(std::cos(a), std::sin(a), 1), 1e-6);
      expectNear(g.dv(u, v), Vec3(-r * std::sin(a), r * std::cos(a), 0) * M_PI / 3, 1e-6);
    }
  const Vec3 n = g.normal(0.4, 0.5), du = g.du(0.4, 0.5), dv = g.dv(0.4, 0.5);
  EXPECT_NEAR(n.norm(), 1., 1e-12);
  EXPECT_NEAR(n.dot(du), 0., 1e-9);
  EXPECT_NEAR(n.dot(dv), 0., 1e-9);
}

// Derivatives of the fillings agree with finite differences, and the areas are right.
TEST_F(Surfaces, FillingDerivativesAndArea) {
  for (int s : {2, 3, 55}) {
    SurfaceGeom g = m.surfaceGeom(s);
    const double h = 1e-4;
    for (double u : {0.3, 0.6}) {
      double v = 0.25;
      SCOPED_TRACE(::testing::Message() << "surface " << s << " u=" << u);
      expectNear(g.du(u, v), (g.point(u + h, v) - g.point(u - h, v)) / (2 * h), 1e-5);
      expectNear(g.dv(u, v), (g.point(u, v + h) - g.point(u, v - h)) / (2 * h), 1e-5);
    }
  }
  // Surface(3) is the flat triangle (20,0,0) (22,0,0.4) (21,2,1).
  const Vec3 a(20, 0, 0), b(22, 0, 0.4), c(21, 2, 1);
  EXPECT_NEAR(m.mass(2, 3), 0.5 * (b - a).cross(c - a).norm(), 1e-6);
  // The unit-sphere octant has area Pi/2.
  EXPECT_NEAR(m.mass(2, 4), M_PI / 2, 1e-4);
  // The tilted plane quad: 3 x |(0,2,0.5)|.
  EXPECT_NEAR(m.mass(2, 1), 3 * std::hypot(2, 0.5), 1e-9);
  Vec3 cm = m.centerOfMass(2, 1);
  expectNear(cm, Vec3(1.5, 1, 2.25), 1e-9);
}
