// Compound surfaces: the parametrisation of a triangulated patch (one to one onto the
// disk, or plane coordinates for a planar patch; closed and non-manifold patches refused)
// and `Compound Surface{...}` end to end, against Gmsh 4.8.4's results on the tutorial
// t12 and the compound benchmarks (entity counts, areas, element counts, physical groups,
// embedded curves across members, Mesh.CompoundClassify).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/tri2d/compound_param.h"
#include "surface2d/mesh_check.h"

using namespace geovm;
using mesh::CompoundParam;

namespace {

// An n x n grid of the unit square, bent (z = 0.3 sin(3x)) or flat in a tilted plane;
// every other triangle listed with the opposite orientation.
void sheet(int n, bool bent, std::vector<double>& xyz, std::vector<int>& tris) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      if (bent)
        xyz.insert(xyz.end(), {x, y, 0.3 * std::sin(3 * x)});
      else
        xyz.insert(xyz.end(), {x, 0.6 * y, 0.8 * y});  // the plane 4y - 3z = 0, isometric to (x, y)
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      tris.insert(tris.end(), {a, b, c});
      if ((i + j) % 2)
        tris.insert(tris.end(), {a, d, c});  // reversed
      else
        tris.insert(tris.end(), {a, c, d});
    }
}

double dist(const std::array<double, 3>& p, const double* q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

const char* kT12 = R"(
lc = 0.1;
Point(1) = {0, 0, 0, lc};       Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0.5, lc};     Point(4) = {0, 1, 0.4, lc};
Point(5) = {0.3, 0.2, 0, lc};   Point(6) = {0, 0.01, 0.01, lc};
Point(7) = {0, 0.02, 0.02, lc}; Point(8) = {1, 0.05, 0.02, lc};
Point(9) = {1, 0.32, 0.02, lc};
Line(1) = {1, 2}; Line(2) = {2, 8}; Line(3) = {8, 9};
Line(4) = {9, 3}; Line(5) = {3, 4}; Line(6) = {4, 7};
Line(7) = {7, 6}; Line(8) = {6, 1}; Spline(9) = {7, 5, 9};
Line(10) = {6, 8};
Curve Loop(11) = {5, 6, 9, 4};     Surface(1) = {11};
Curve Loop(13) = {-9, 3, 10, 7}; Surface(5) = {13};
Curve Loop(15) = {-10, 2, 1, 8}; Surface(10) = {15};
Compound Curve{2, 3, 4};
Compound Curve{6, 7, 8};
Compound Surface{1, 5, 10};
)";

size_t triangles(const mesh::Mesh& m, int s) {
  const mesh::MeshEntity* e = m.find(2, s);
  size_t n = 0;
  if (e)
    for (const auto& b : e->blocks) n += b.type == 2 ? b.size() : 0;
  return n;
}

}  // namespace

TEST(CompoundParam, BentSheetMapsOntoTheDiskOneToOne) {
  std::vector<double> xyz;
  std::vector<int> tris;
  sheet(8, true, xyz, tris);
  CompoundParam p(xyz, tris);
  EXPECT_FALSE(p.planar());
  EXPECT_EQ(p.numBoundaryLoops(), 1);
  // The reversed triangles were turned to agree with the first one.
  for (size_t t = 0; t < p.numTriangles(); ++t)
    EXPECT_EQ(p.flipped(t), t % 2 == 1 && (t / 2 + t / 16) % 2 == 1);
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) {
      const int v = j * 9 + i;
      const auto uv = p.nodeParam(v);
      const double r = std::hypot(uv[0], uv[1]);
      if (i == 0 || j == 0 || i == 8 || j == 8)
        EXPECT_NEAR(r, 1.0, 1e-12) << "boundary node " << v;
      else
        EXPECT_LT(r, 0.999) << "interior node " << v;
      // Located back at its own place.
      EXPECT_LT(dist(p.point(p.locate(uv[0], uv[1])), &xyz[3 * v]), 1e-9) << "node " << v;
    }
  // Inside a triangle the map is linear: g gives the 3D length of a parameter step.
  const auto a = p.nodeParam(10), b = p.nodeParam(11), c = p.nodeParam(20);
  const double u = (a[0] + b[0] + c[0]) / 3, v = (a[1] + b[1] + c[1]) / 3, du = 1e-4, dv = -2e-4;
  const CompoundParam::Location l0 = p.locate(u, v), l1 = p.locate(u + du, v + dv);
  ASSERT_EQ(l0.tri, l1.tri);
  const double* g = p.firstForm(l0.tri);
  const std::array<double, 3> x0 = p.point(l0), x1 = p.point(l1);
  EXPECT_NEAR(dist(x0, x1.data()), std::sqrt(g[0] * du * du + 2 * g[1] * du * dv + g[2] * dv * dv),
              1e-12);
  // The closest boundary point of a 3D point beside the sheet's edge y = 0 is on that edge.
  const double beside[3] = {0.5, -0.1, 0.3 * std::sin(1.5)};
  const auto q = p.boundaryParam(beside);
  EXPECT_LT(dist(p.point(p.locate(q[0], q[1])), (const double[3]){0.5, 0, 0.3 * std::sin(1.5)}),
            1e-2);
}

TEST(CompoundParam, PlanarPatchUsesPlaneCoordinates) {
  std::vector<double> xyz;
  std::vector<int> tris;
  sheet(5, false, xyz, tris);
  CompoundParam p(xyz, tris);
  ASSERT_TRUE(p.planar());
  // Plane coordinates: distances are kept.
  for (int v : {7, 20, 35}) {
    const auto a = p.nodeParam(0), b = p.nodeParam(v);
    EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1]), dist({xyz[0], xyz[1], xyz[2]}, &xyz[3 * v]),
                1e-12);
  }
  const double* g = p.firstForm(3);
  EXPECT_NEAR(g[0], 1, 1e-12);
  EXPECT_NEAR(g[1], 0, 1e-12);
  EXPECT_NEAR(g[2], 1, 1e-12);
}

TEST(CompoundParam, ClosedAndNonManifoldPatchesAreRefused) {
  const std::vector<double> tet = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  try {
    CompoundParam p(tet, {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2});
    ADD_FAILURE() << "a closed patch was parametrised";
  } catch (const CompoundParam::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
  const std::vector<double> fin = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  try {
    CompoundParam p(fin, {0, 1, 2, 1, 0, 3, 0, 1, 4});
    ADD_FAILURE() << "a non-manifold patch was parametrised";
  } catch (const CompoundParam::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold"), std::string::npos) << e.what();
  }
}

TEST(CompoundSurface, T12MeshedAsOneSurfaceLikeGmsh) {
  // Without reclassification the discrete surface 100001 holds the compound's mesh: a
  // valid mesh of the union bounded by curves 1, 5 and the compound curves.
  mesh::Mesh raw = test::meshScript(std::string(kT12) + "Mesh.CompoundClassify = 0;\n");
  ASSERT_TRUE(raw.find(2, 100001));
  EXPECT_EQ(raw.find(2, 100001)->boundary, (std::vector<int>{1, 5, 100002, 100006}));
  const test::SurfaceStats st = test::checkSurface(raw, 100001);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.12182217, 0.01 * 1.12182217);  // Gmsh 4.8.4's area
  EXPECT_GT(st.triangles, 154u);                        // Gmsh: 308 triangles
  EXPECT_LT(st.triangles, 616u);
  EXPECT_GT(st.minQuality, 0.3);
  // The members keep their own (finer: Mesh.CompoundMeshSizeFactor = 0.5) meshes.
  EXPECT_GT(triangles(raw, 1) + triangles(raw, 5) + triangles(raw, 10), 2 * st.triangles);

  // Reclassified (the default): the same triangles, now on the members; 100001 is empty.
  mesh::Mesh m = test::meshScript(kT12);
  EXPECT_EQ(m.numEntities(2), 4);
  EXPECT_EQ(triangles(m, 100001), 0u);
  EXPECT_EQ(triangles(m, 1) + triangles(m, 5) + triangles(m, 10), st.triangles);
  double area = 0;
  for (int s : {1, 5, 10}) area += test::checkSurface(m, s).area;
  EXPECT_NEAR(area, st.area, 1e-9);
  // Dense node tags (the members' first meshes are gone).
  EXPECT_EQ(m.maxNodeTag(), m.numNodes());
}

TEST(CompoundSurface, PlanarCompoundUsesTheCompoundCurvesNodes) {
  // benchmarks/2d/compound_with_physicals.geo: Gmsh makes 6 triangles on 12 nodes of
  // area 229.782355298 (the polygon of the compound curves' 8 boundary nodes).
  const std::string geo =
      test::readFile(std::string(GEOVM_SHARED_DIR) +
                     "/conformance/corpus/benchmarks/2d/compound_with_physicals.geo");
  ASSERT_FALSE(geo.empty());
  std::string log;
  mesh::Mesh m = test::meshScript(geo, "", &log);
  EXPECT_NE(log.find("Discrete surface 100001 is planar, simplifying parametrization"),
            std::string::npos);
  // (We add 2 inside nodes near the short left side: points near boundary segments are
  // kept, as on Gmsh's other surfaces; Gmsh's compound mesh has none.)
  const size_t tris = triangles(m, 1) + triangles(m, 2) + triangles(m, 3);
  EXPECT_GE(tris, 6u);
  EXPECT_LE(tris, 12u);
  EXPECT_EQ(m.numNodes(), 12u + (tris - 6) / 2);
  double area = 0;
  for (int s : {1, 2, 3}) area += test::checkSurface(m, s).area;
  EXPECT_NEAR(area, 229.782355298, 1e-6);
  for (const auto& g : m.physicalGroups())
    if (g.dim == 2) {
      EXPECT_EQ(g.entities, (std::vector<int>{1, 2, 3}));
    }
  // Not reclassified, the physical group goes to the discrete surface.
  mesh::Mesh raw = test::meshScript(geo + "Mesh.CompoundClassify = 0;\n");
  for (const auto& g : raw.physicalGroups())
    if (g.dim == 2) {
      EXPECT_EQ(g.entities, (std::vector<int>{100001}));
    }
  EXPECT_EQ(triangles(raw, 100001), tris);
}

TEST(CompoundSurface, EmbeddedCurveAcrossMembers) {
  // benchmarks/2d/embedded_compound.geo: curve 11 crosses the members' common boundary;
  // it is embedded in the compound's mesh (Gmsh: area 1.006811341, 958 triangles).
  const std::string geo = test::readFile(std::string(GEOVM_SHARED_DIR) +
                                         "/conformance/corpus/benchmarks/2d/embedded_compound.geo");
  ASSERT_FALSE(geo.empty());
  mesh::Mesh raw = test::meshScript(geo + "Mesh.CompoundClassify = 0;\n");
  const test::SurfaceStats st = test::checkSurface(raw, 100001, nullptr, {11});
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.006811341, 0.01);
  EXPECT_GT(st.triangles, 479u);
  EXPECT_LT(st.triangles, 1916u);
}

TEST(CompoundSurface, ClosedCompoundStopsWithAClearError) {
  const std::string dir = test::tempDir();
  {
    std::ofstream(dir + "/s.geo") << "Point(1)={0,0,0,0.5}; Extrude{1,0,0}{Point{1};}\n"
                                     "Extrude{0,1,0}{Curve{1};} Extrude{0,0,1}{Surface{5};}\n"
                                     "Compound Surface{5, 14, 18, 22, 26, 27};\n";
  }
  const test::RunResult r = test::run(test::geovmBin() + " s.geo -2 -o s.msh", dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(
      r.err.find("Compound Surface 5: cannot parametrise the union of its members' meshes: the "
                 "triangulation is closed (no boundary)"),
      std::string::npos)
      << r.out << r.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}
