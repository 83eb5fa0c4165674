// Thin parts of a domain and coarse curved surfaces, refined as Gmsh refines them: the
// size at a boundary node is the shortest edge of the initial triangulation there (at
// least half its boundary segments), points near short boundary segments are kept, and
// the nodes of a one-node-wide strip survive the optimisation. Expected values are Gmsh
// 4.8.4's on the same scripts.
#include <gtest/gtest.h>

#include <cmath>

#include "surface2d/mesh_check.h"

using namespace geovm;

namespace {

size_t interiorNodes(const mesh::Mesh& m, int s) {
  const mesh::MeshEntity* e = m.find(2, s);
  return e ? e->numNodes() : 0;
}

}  // namespace

TEST(ThinParts, StripNarrowerThanTheSizeIsRefinedAcross) {
  // A 10 x 0.6 rectangle with size 1: Gmsh puts a row of 10 nodes along the middle
  // (40 triangles); the boundary triangulation alone has 20.
  mesh::Mesh m = test::meshScript(R"(
lc=1;
Point(1)={0,0,0,lc}; Point(2)={10,0,0,lc}; Point(3)={10,0.6,0,lc}; Point(4)={0,0.6,0,lc};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
)");
  const test::SurfaceStats st = test::checkSurface(m, 1, [](const test::Vec&) {
    return test::Vec{0, 0, 1};
  });
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 6.0, 1e-9);
  EXPECT_GE(interiorNodes(m, 1), 8u);
  EXPECT_GE(st.triangles, 36u);
  EXPECT_LE(st.triangles, 44u);
  EXPECT_GT(st.minQuality, 0.4);
}

TEST(ThinParts, QuarterCylinderOneElementWide) {
  // A quarter of a cylinder of radius 6e-3 whose arcs are one segment each (a resonator
  // of examples/simple_geo/antenna.geo): the nodes along the middle of the arc bring the
  // area near Gmsh's 3.2894e-3 (the flat strip of chords alone has 3.093e-3).
  mesh::Mesh m = test::meshScript(R"(
ll = 20.e-3; x=100; dx=0; e=0.01; rx=6e-3; sx=0.012; lx=749e-3/2-ll/2;
Point(x+01) = {dx, -e, -ll/2, sx}; Point(x+02) = {dx+rx, -e, -ll/2, sx};
Point(x+05) = {dx, -e-rx, -ll/2, sx}; Point(x+06) = {dx, -e, -ll/2-lx, sx};
Point(x+07) = {dx+rx, -e, -ll/2-lx, sx}; Point(x+10) = {dx, -e-rx, -ll/2-lx, sx};
Circle(x+04) = {x+05,x+01,x+02}; Circle(x+08) = {x+10,x+06,x+07}; Line(x+09) = {x+02,x+07};
Line(x+12) = {x+05,x+10};
Curve Loop(x+05) = {x+08,-(x+09),-(x+04),x+12}; Surface(x+25) = {x+05};
)");
  const test::SurfaceStats st = test::checkSurface(m, 125);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 3.2894e-3, 0.01 * 3.2894e-3);
  EXPECT_GE(interiorNodes(m, 125), 25u);  // Gmsh: 35
}

TEST(ThinParts, CoarseSphereOctantsAsGmsh) {
  // examples/simple_geo/sphere.geo: 8 octants with 3 segments per side; Gmsh: 114
  // triangles of total area 11.8645 (3 or 4 nodes inside each octant).
  const std::string geo = test::readFile(std::string(GEOVM_SHARED_DIR) +
                                         "/conformance/corpus/examples/simple_geo/sphere.geo");
  ASSERT_FALSE(geo.empty());
  mesh::Mesh m = test::meshScript(geo);
  double area = 0;
  size_t tris = 0;
  for (int s : {14, 16, 18, 20, 22, 24, 26, 28}) {
    const test::SurfaceStats st = test::checkSurface(m, s);
    EXPECT_EQ(st.problems, "") << "surface " << s;
    EXPECT_GE(interiorNodes(m, s), 3u) << "surface " << s;
    area += st.area;
    tris += st.triangles;
  }
  EXPECT_NEAR(area, 11.8645, 0.01 * 11.8645);
  EXPECT_GE(tris, 100u);
  EXPECT_LE(tris, 130u);
}
