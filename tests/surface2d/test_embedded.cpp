// Embedded points and curves (`Point{..} In Surface{s}`, `Curve{..} In Surface{s}`) on
// plane and curved surfaces: the points are nodes of the surface's triangles, the curves'
// 1D meshes are interior edges, shared with the triangles on both sides; and the
// per-surface algorithm choice with its fallback warnings (printed once per run).
#include <gtest/gtest.h>

#include <cmath>

#include "surface2d/mesh_check.h"

using namespace geovm;
using test::Vec;

namespace {

const char* kEmbedded = R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={1,1,0,0.1}; Point(4)={0,1,0,0.1};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
Point(5)={0.3,0.3,0,0.01}; Point(6)={0.6,0.7,0,0.05}; Point(7)={0.8,0.2,0,0.05};
Line(5)={6,7};
Point{5} In Surface{1}; Curve{5} In Surface{1};
Point(11)={2,0,0,0.1}; Point(12)={3,0,0,0.1}; Point(13)={3,1,0,0.1}; Point(14)={2,1,0,0.1};
Line(11)={11,12}; Line(12)={12,13}; Line(13)={13,14}; Line(14)={14,11};
Curve Loop(11)={11,12,13,14}; Surface(11)={11};
Point(15)={2.5,0.5,0,0.02}; Point(16)={2.2,0.2,0,0.05}; Point(17)={2.7,0.8,0,0.05};
Line(15)={16,17};
Point{15} In Surface{11}; Curve{15} In Surface{11};
)";

// True when node `t` is a corner of a triangle of surface s.
bool usedBy(const mesh::Mesh& m, int s, mesh::Tag t) {
  for (const auto& b : m.find(2, s)->blocks)
    for (mesh::Tag n : b.nodes)
      if (n == t) return true;
  return false;
}

int countLines(const std::string& log, const std::string& what) {
  int n = 0;
  for (size_t p = log.find(what); p != std::string::npos; p = log.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(EmbeddedEntities, PointsAndCurvesInPlaneAndFilledSurfaces) {
  mesh::Mesh m = test::meshScript(kEmbedded);
  for (auto [s, c, p] : {std::tuple{1, 5, 5}, std::tuple{11, 15, 15}}) {
    test::SurfaceStats st = test::checkSurface(m, s, [](const Vec&) { return Vec{0, 0, 1}; }, {c});
    EXPECT_EQ(st.problems, "") << "surface " << s;
    EXPECT_NEAR(st.area, 1.0, 1e-9) << "surface " << s;
    // The embedded point is a mesh node, refined around (size 0.01 or 0.02 there).
    EXPECT_TRUE(usedBy(m, s, m.find(0, p)->nodeTags[0])) << "surface " << s;
    // The embedded curve's nodes are the surface's, not copies.
    for (mesh::Tag t : m.find(1, c)->nodeTags) EXPECT_TRUE(usedBy(m, s, t));
  }
  // The size 0.01 at point 5 refines: more triangles than the 0.1 square alone (~ 260).
  EXPECT_GT(test::checkSurface(m, 1).triangles, 400u);
}

TEST(EmbeddedEntities, DelaunayAlsoKeepsThem) {
  std::string geo = std::string(kEmbedded) + "Mesh.Algorithm = 5;\n";
  mesh::Mesh m = test::meshScript(geo);
  EXPECT_EQ(test::checkSurface(m, 1, nullptr, {5}).problems, "");
  EXPECT_EQ(test::checkSurface(m, 11, nullptr, {15}).problems, "");
}

TEST(SurfaceAlgorithms, UnimplementedValuesFallBackWithOneWarning) {
  // Two surfaces ask for 9 (packing of parallelograms), one of them then for 7 (BAMG):
  // one warning per value, not per surface.
  std::string log;
  mesh::Mesh m =
      test::meshScript(std::string(kEmbedded) +
                           "Mesh.Algorithm = 9;\nMeshAlgorithm Surface{11} = 7;\n"
                           "Point(21)={5,0,0,0.1}; Point(22)={6,0,0,0.1}; Point(23)={5,1,0,0.1};\n"
                           "Line(21)={21,22}; Line(22)={22,23}; Line(23)={23,21};\n"
                           "Curve Loop(21)={21,22,23}; Plane Surface(21)={21};\n",
                       "", &log);
  EXPECT_EQ(
      countLines(log,
                 "Warning : Mesh algorithm 9 (Packing of parallelograms) is not "
                 "implemented: surfaces that ask for it are meshed with Frontal-Delaunay (6)"),
      1)
      << log;
  EXPECT_EQ(countLines(log, "Warning : Mesh algorithm 7 (BAMG) is not implemented"), 1) << log;
  EXPECT_EQ(test::checkSurface(m, 1, nullptr, {5}).problems, "");
  EXPECT_EQ(test::checkSurface(m, 11, nullptr, {15}).problems, "");
  EXPECT_EQ(test::checkSurface(m, 21).problems, "");
}

TEST(SurfaceAlgorithms, AutomaticAndMeshAdaptNeedNoWarning) {
  // Automatic (2) is Delaunay on plane surfaces, MeshAdapt on curved ones; MeshAdapt (1)
  // is in the kernel: neither falls back.
  std::string log;
  mesh::Mesh m = test::meshScript(std::string(kEmbedded) + "Mesh.Algorithm = 2;\n", "", &log);
  EXPECT_EQ(countLines(log, "Warning"), 0) << log;
  EXPECT_EQ(test::checkSurface(m, 1, nullptr, {5}).problems, "");
  EXPECT_EQ(test::checkSurface(m, 11, nullptr, {15}).problems, "");
  // A plane surface alone asks for no warning.
  mesh::Mesh p = test::meshScript(R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={1,1,0,0.1};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,1};
Curve Loop(1)={1,2,3}; Plane Surface(1)={1};
Mesh.Algorithm = 2;
)",
                                  "", &log);
  EXPECT_EQ(countLines(log, "Warning"), 0) << log;
  EXPECT_EQ(test::checkSurface(p, 1).problems, "");
  mesh::Mesh a = test::meshScript(std::string(kEmbedded) + "Mesh.Algorithm = 1;\n", "", &log);
  EXPECT_EQ(countLines(log, "Warning"), 0) << log;
  EXPECT_EQ(test::checkSurface(a, 1, nullptr, {5}).problems, "");
  EXPECT_EQ(test::checkSurface(a, 11, nullptr, {15}).problems, "");
}

TEST(SurfaceAlgorithms, InitialMeshOnlyAddsNoNode) {
  mesh::Mesh m = test::meshScript(std::string(kEmbedded) + "Mesh.Algorithm = 3;\n");
  for (int s : {1, 11}) {
    test::SurfaceStats st = test::checkSurface(m, s, nullptr, {s == 1 ? 5 : 15});
    EXPECT_EQ(st.problems, "");
    EXPECT_EQ(m.find(2, s)->numNodes(), 0u);
    EXPECT_NEAR(st.area, 1.0, 1e-9);
  }
}

// A curve of the surface's own boundary (a point of it, a surface of a volume's boundary)
// named as embedded changes nothing: gmsh 4.8.4 gives the same counts with and without it
// (86 nodes, 172 elements in 2D; 142 nodes, 690 elements in 3D), where geovm stopped with
// "the boundary segments do not form closed loops" and TetGen crashed on the surface.
TEST(EmbeddedEntities, BoundaryEntitiesNamedAsEmbeddedChangeNothing) {
  const std::string tri = R"(
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={0,1,0,0.1};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,1};
Curve Loop(1)={1,2,3}; Plane Surface(1)={1};
)";
  const mesh::Mesh plain = test::meshScript(tri);
  const mesh::Mesh embedded =
      test::meshScript(tri + "Curve{1} In Surface{1}; Point{2} In Surface{1};");
  ASSERT_GT(plain.numNodes(), 50u);
  EXPECT_EQ(embedded.numNodes(), plain.numNodes());
  EXPECT_EQ(embedded.numElements(), plain.numElements());
  const std::string box = R"(
Point(1)={0,0,0,0.3}; Point(2)={1,0,0,0.3}; Point(3)={1,1,0,0.3}; Point(4)={0,1,0,0.3};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1}; Extrude{0,0,1}{Surface{1};}
)";
  const mesh::Mesh solid = test::meshScript(box, "-3");
  const mesh::Mesh inner =
      test::meshScript(box + "Surface{1} In Volume{1}; Curve{1} In Volume{1};", "-3");
  ASSERT_GT(solid.numNodes(), 100u);
  EXPECT_EQ(inner.numNodes(), solid.numNodes());
  EXPECT_EQ(inner.numElements(), solid.numElements());
}
