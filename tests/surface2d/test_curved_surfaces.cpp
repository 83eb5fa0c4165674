// 2D meshes of curved surfaces: filled 3- and 4-sided surfaces (Coons patches), `In
// Sphere` fillings, surfaces of revolution made by Extrude (with a side collapsed to a
// point for a cone) and plane surfaces drawn on a PolarSphere. Each mesh must pass the
// invariant checker, cover the surface's area (analytic, or Gmsh 4.8.4's on the same
// script), be oriented as Gmsh orients it and have about as many triangles as Gmsh makes.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/model_sync.h"
#include "mesh/surface_mesher.h"
#include "surface2d/mesh_check.h"

using namespace geovm;
using test::Vec;

namespace {

// Between 0.7x and 1.4x Gmsh's count.
void expectCountNear(size_t n, size_t gmsh) {
  EXPECT_GT(double(n), 0.7 * gmsh);
  EXPECT_LT(double(n), 1.4 * gmsh);
}

}  // namespace

TEST(CurvedSurfaces, SphereOctantInSphere) {
  mesh::Mesh m = test::meshScript(R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={0,1,0,0.1}; Point(4)={0,0,1,0.1};
Circle(1)={2,1,3}; Circle(2)={3,1,4}; Circle(3)={4,1,2};
Curve Loop(1)={1,2,3}; Surface(1)={1} In Sphere{1};
)");
  // Outward, as Gmsh orients it (du x dv of the 3-sided filling).
  test::SurfaceStats st = test::checkSurface(m, 1, [](const Vec& p) { return p; });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 4 * M_PI / 8, 0.01 * 4 * M_PI / 8);
  expectCountNear(st.triangles, 398);  // gmsh -2: 398 triangles
  EXPECT_GT(st.minQuality, 0.5);
  // Every node of the surface is on the sphere.
  const mesh::MeshEntity* e = m.find(2, 1);
  ASSERT_GT(e->numNodes(), 100u);
  for (size_t i = 0; i < e->numNodes(); ++i)
    EXPECT_NEAR(test::norm({e->xyz[3 * i], e->xyz[3 * i + 1], e->xyz[3 * i + 2]}), 1.0, 1e-12);
}

TEST(CurvedSurfaces, SphereOfEightOctants) {
  // The example in the repository: 8 patches, 4 pi r^2 within 1%.
  mesh::Mesh m =
      test::meshScript(test::readFile(std::string(GEOVM_SOURCE_DIR) + "/examples/sphere.geo"));
  double area = 0;
  size_t tris = 0;
  for (int s = 14; s <= 28; s += 2) {
    test::SurfaceStats st = test::checkSurface(m, s, [](const Vec& p) { return p; });
    EXPECT_EQ(st.problems, "") << "surface " << s;
    area += st.area;
    tris += st.triangles;
  }
  EXPECT_NEAR(area, 4 * M_PI, 0.01 * 4 * M_PI);
  expectCountNear(tris, 1540);  // gmsh -2: 1540 triangles
}

TEST(CurvedSurfaces, CylinderByRotation) {
  mesh::Mesh m = test::meshScript(R"(
Point(1)={1,0,0,0.1}; Point(2)={1,0,2,0.1}; Line(1)={1,2};
c = 1;
For i In {1:4}
  out[] = Extrude {{0,0,1},{0,0,0},Pi/2} { Curve{c}; };
  c = out[0];
EndFor
)");
  double area = 0;
  for (int s : {5, 9, 13, 17}) {
    // Inward, as Gmsh (du x dv of the extrusion: along the line, then around).
    test::SurfaceStats st = test::checkSurface(m, s, [](const Vec& p) {
      return Vec{-p[0], -p[1], 0};
    });
    EXPECT_EQ(st.problems, "") << "surface " << s;
    expectCountNear(st.triangles, 742);  // gmsh -2: 742 per quarter
    EXPECT_GT(st.minQuality, 0.6);
    area += st.area;
  }
  EXPECT_NEAR(area, 2 * M_PI * 2, 0.01 * 4 * M_PI);
  // Interior nodes lie on the cylinder.
  const mesh::MeshEntity* e = m.find(2, 9);
  for (size_t i = 0; i < e->numNodes(); ++i)
    EXPECT_NEAR(std::hypot(e->xyz[3 * i], e->xyz[3 * i + 1]), 1.0, 1e-9);
}

TEST(CurvedSurfaces, ConeWithCollapsedSide) {
  // A line from the axis, revolved: a 3-sided surface whose fourth side is its apex.
  mesh::Mesh m = test::meshScript(R"(
Point(1)={0,0,1,0.1}; Point(2)={1,0,0,0.1}; Line(1)={1,2};
Extrude {{0,0,1},{0,0,0},Pi/2} { Curve{1}; }
)");
  test::SurfaceStats st = test::checkSurface(m, 4, [](const Vec& p) {
    return Vec{p[0], p[1], std::hypot(p[0], p[1])};
  });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, M_PI * std::sqrt(2.0) / 4,
              0.01 * M_PI * std::sqrt(2.0) / 4);  // gmsh: 1.10898
  expectCountNear(st.triangles, 296);             // gmsh -2: 296 triangles
}

TEST(CurvedSurfaces, CoonsPatchLikeGmsh) {
  mesh::Mesh m = test::meshScript(R"(
Point(1)={0,0,0,0.08}; Point(2)={1,0,0.2,0.08}; Point(3)={1,1,0,0.08}; Point(4)={0,1,0.3,0.08};
Point(5)={0.5,-0.2,0.3,0.08}; Point(6)={1.2,0.5,0.1,0.08};
Spline(1)={1,5,2}; Spline(2)={2,6,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Surface(1)={1};
)");
  test::SurfaceStats st = test::checkSurface(m, 1, [](const Vec&) { return Vec{0, 0, 1}; });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.28901, 0.002 * 1.28901);  // gmsh -2: 1.28901
  expectCountNear(st.triangles, 529);              // gmsh -2: 529 triangles
  EXPECT_GT(st.minQuality, 0.6);
}

TEST(CurvedSurfaces, ReverseMeshTurnsTheTriangles) {
  mesh::Mesh m = test::meshScript(R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={0,1,0,0.1}; Point(4)={0,0,1,0.1};
Circle(1)={2,1,3}; Circle(2)={3,1,4}; Circle(3)={4,1,2};
Curve Loop(1)={1,2,3}; Surface(1)={1} In Sphere{1};
Reverse Surface{1};
)");
  test::SurfaceStats st = test::checkSurface(m, 1, [](const Vec& p) {
    return Vec{-p[0], -p[1], -p[2]};
  });
  EXPECT_EQ(st.problems, "");
}

TEST(CurvedSurfaces, MeshSizeFactorAppliesOnce) {
  const std::string geo = R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0.2,0.1}; Point(3)={1,1,0,0.1}; Point(4)={0,1,0.3,0.1};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Surface(1)={1};
Point(11)={2,0,0,0.1}; Point(12)={3,0,0,0.1}; Point(13)={3,1,0,0.1}; Point(14)={2,1,0,0.1};
Line(11)={11,12}; Line(12)={12,13}; Line(13)={13,14}; Line(14)={14,11};
Curve Loop(11)={11,12,13,14}; Plane Surface(11)={11};
)";
  mesh::Mesh a = test::meshScript(geo), b = test::meshScript(geo, "-clscale 0.5");
  for (int s : {1, 11}) {
    const double na = double(test::checkSurface(a, s).triangles);
    const test::SurfaceStats sb = test::checkSurface(b, s);
    EXPECT_EQ(sb.problems, "");
    // Half the size, four times the triangles (gmsh: 246 -> 936 on the plane square).
    EXPECT_GT(sb.triangles, 3.3 * na) << "surface " << s;
    EXPECT_LT(sb.triangles, 4.7 * na) << "surface " << s;
  }
}

// In-process: a plane surface drawn on a PolarSphere, and the size field callback and
// the stored (u, v) on a Coons patch.
namespace {

struct InProcess {
  geo::Model model;
  mesh::Mesh mesh;
  Log log;
  InProcess() { log.setVerbosity(0); }
  void run(const mesh::SurfaceMeshSettings& s = {}) {
    mesh::syncEntities(model, model.tables(), mesh);
    mesh::meshCurves(model, model.attributes(), mesh, mesh::CurveMeshSettings(), log);
    mesh::meshSurfaces(model, model.attributes(), mesh, s, log);
  }
};

void coonsPatch(geo::Model& m) {
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {1, 0, 0.2}, 0.1);
  m.addPoint(3, {1, 1, 0}, 0.1);
  m.addPoint(4, {0, 1, 0.3}, 0.1);
  for (int i = 0; i < 4; ++i) m.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % 4 + 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addSurfaceFilling(1, {1});
}

}  // namespace

TEST(CurvedSurfaces, PlaneSurfaceOnPolarSphere) {
  InProcess p;
  geo::Model& m = p.model;
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {0, 0, 1}, 0.1);
  m.addPolarSphere(1, 1, 2);
  m.addPoint(3, {-0.4, -0.4, 0}, 0.1);
  m.addPoint(4, {0.4, -0.4, 0}, 0.1);
  m.addPoint(5, {0.4, 0.4, 0}, 0.1);
  m.addPoint(6, {-0.4, 0.4, 0}, 0.1);
  for (int i = 0; i < 4; ++i) m.addCurve(i + 1, geo::CurveType::Line, {i + 3, (i + 1) % 4 + 3});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  ASSERT_EQ(m.surfaceGeom(1).kind, geo::SurfaceGeom::Kind::OnSphere);
  p.run();
  // du x dv of the stereographic map points outward.
  test::SurfaceStats st = test::checkSurface(p.mesh, 1, [](const Vec& x) { return x; });
  EXPECT_EQ(st.problems, "");
  // The area of the square [-0.4, 0.4]^2 of the map: 4 / (1 + u^2 + v^2)^2 du dv.
  double exact = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = -0.4 + 0.8 * (i + 0.5) / n, v = -0.4 + 0.8 * (j + 0.5) / n;
      exact += 4 / std::pow(1 + u * u + v * v, 2) * (0.8 / n) * (0.8 / n);
    }
  EXPECT_NEAR(st.area, exact, 0.01 * exact);
  // About area / (sqrt(3)/4 h^2) triangles of size 0.1.
  expectCountNear(st.triangles, size_t(exact / (std::sqrt(3.0) / 4 * 0.01)));
  const mesh::MeshEntity* e = p.mesh.find(2, 1);
  for (size_t i = 0; i < e->numNodes(); ++i)
    EXPECT_NEAR(test::norm({e->xyz[3 * i], e->xyz[3 * i + 1], e->xyz[3 * i + 2]}), 1.0, 1e-12);
}

TEST(CurvedSurfaces, NodesKeepTheirParameters) {
  InProcess p;
  coonsPatch(p.model);
  p.run();
  const geo::SurfaceGeom g = p.model.surfaceGeom(1);
  const mesh::MeshEntity* e = p.mesh.find(2, 1);
  ASSERT_TRUE(e->hasParams);
  ASSERT_GT(e->numNodes(), 50u);
  for (size_t i = 0; i < e->numNodes(); ++i) {
    const double u = e->params[2 * i], v = e->params[2 * i + 1];
    EXPECT_GE(u, 0.0);
    EXPECT_LE(u, 1.0);
    const geo::Vec3 x = g.point(u, v);
    EXPECT_NEAR(x.x(), e->xyz[3 * i], 1e-12);
    EXPECT_NEAR(x.y(), e->xyz[3 * i + 1], 1e-12);
    EXPECT_NEAR(x.z(), e->xyz[3 * i + 2], 1e-12);
  }
}

TEST(CurvedSurfaces, SizeFieldIsHonoured) {
  // A field of 0.025 on the right half: there, about area / (sqrt(3)/4 0.025^2) triangles;
  // on the left, where the boundary's 0.1 rules, far fewer (some grading near x = 0.5).
  InProcess p;
  coonsPatch(p.model);
  mesh::SurfaceMeshSettings s;
  s.field = [](int, double x, double, double) { return x > 0.5 ? 0.025 : 1e22; };
  p.run(s);
  test::SurfaceStats st = test::checkSurface(p.mesh, 1);
  EXPECT_EQ(st.problems, "");
  const auto xyz = test::nodeCoordinates(p.mesh);
  double left = 0, right = 0;
  for (const auto& b : p.mesh.find(2, 1)->blocks)
    for (size_t t = 0; t < b.size(); ++t) {
      const double cx = (xyz.at(b.nodes[3 * t])[0] + xyz.at(b.nodes[3 * t + 1])[0] +
                         xyz.at(b.nodes[3 * t + 2])[0]) /
                        3;
      if (cx > 0.55)
        ++right;
      else if (cx < 0.45)
        ++left;
    }
  const double fine = 0.45 / (std::sqrt(3.0) / 4 * 0.025 * 0.025);
  const double coarse = 0.45 / (std::sqrt(3.0) / 4 * 0.1 * 0.1);
  EXPECT_NEAR(right, fine, 0.35 * fine);
  EXPECT_GT(left, 0.7 * coarse);
  EXPECT_LT(left, 3 * coarse);
}

TEST(CurvedSurfaces, PolarSphereScriptLikeGmsh) {
  // The same patch from a script (radius 1, square [-0.4, 0.4]^2 of the map, size 0.1).
  mesh::Mesh m = test::meshScript(R"(
Point(1)={0,0,0,0.1}; Point(2)={0,0,1,0.1};
PolarSphere(1)={1,2};
Point(3)={-0.4,-0.4,0,0.1}; Point(4)={0.4,-0.4,0,0.1}; Point(5)={0.4,0.4,0,0.1}; Point(6)={-0.4,0.4,0,0.1};
Line(1)={3,4}; Line(2)={4,5}; Line(3)={5,6}; Line(4)={6,3};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
)");
  test::SurfaceStats st = test::checkSurface(m, 1, [](const Vec& x) { return x; });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 2.11083, 0.002 * 2.11083);  // gmsh -2: 2.11083, outward
  expectCountNear(st.triangles, 576);              // gmsh -2: 576 triangles
}

TEST(CurvedSurfaces, OldRuledSurfaceTriangle) {
  // Geometry.OldRuledSurface = 1: the 3-sided filling's old formula on the unit square,
  // its side u = 0 collapsed to the first corner (not the triangle u >= v of the default
  // formula, whose area on this boundary is 0.851686 in gmsh -2).
  const std::string script = R"(
Geometry.OldRuledSurface = 1;
Point(1) = {0, 0, 0, 0.05}; Point(2) = {1, 0, 0, 0.05}; Point(3) = {0, 1, 0, 0.05};
Point(4) = {0.5, 0, 0.4, 0.05}; Point(5) = {0.5, 0.5, -0.3, 0.05}; Point(6) = {0, 0.5, 0.2, 0.05};
Spline(1) = {1, 4, 2}; Spline(2) = {2, 5, 3}; Spline(3) = {3, 6, 1};
Curve Loop(1) = {1, 2, 3};
Surface(1) = {1};
)";
  mesh::Mesh m = test::meshScript(script);
  test::SurfaceStats st = test::checkSurface(m, 1, [](const Vec&) { return Vec{0, 0, 1}; });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 0.822246, 0.002 * 0.822246);  // gmsh 4.8.4 -2: 0.822246
  expectCountNear(st.triangles, 810);                // gmsh -2: 810 triangles
}

TEST(CurvedSurfaces, InexactExtrusionAfterTranslation) {
  // Geometry.ExactExtrusion = 0: the surface of revolution is a filling of its curves, so
  // translating it after the extrusion keeps a quarter cylinder (gmsh 4.8.4 -2: 1.570317,
  // pi / 2, 382 triangles), where the exact formula would still turn about the old axis.
  mesh::Mesh m = test::meshScript(R"(
Point(1) = {1, 0, 0, 0.1}; Point(2) = {1, 0, 1, 0.1}; Line(1) = {1, 2};
e[] = Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Curve{1}; };
Geometry.ExactExtrusion = 0;
Translate {2, 0, 0} { Surface{e[1]}; }
)");
  test::SurfaceStats st = test::checkSurface(m, 5, [](const Vec& p) {
    return Vec{2 - p[0], -p[1], 0};
  });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.570317, 0.002 * 1.570317);
  expectCountNear(st.triangles, 382);
  // A cone (3 sides, the axis point collapsed): gmsh -2: 1.095141, 288 triangles.
  mesh::Mesh c = test::meshScript(R"(
Geometry.ExactExtrusion = 0;
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 1, 0.1}; Line(1) = {1, 2};
e[] = Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Curve{1}; };
)");
  test::SurfaceStats sc = test::checkSurface(c, 4, [](const Vec& p) {
    return Vec{-p[0], -p[1], std::hypot(p[0], p[1])};
  });
  EXPECT_EQ(sc.problems, "");
  EXPECT_NEAR(sc.area, 1.095141, 0.002 * 1.095141);
  expectCountNear(sc.triangles, 288);
}
