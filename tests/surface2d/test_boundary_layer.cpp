// 2D boundary layers (BoundaryLayer Field): column heights in geometric series, element
// counts by type against Gmsh 4.8.4's on small cases (the counts in comments are
// Gmsh's), quadrangles with Quads = 1 and their split without, fans, an embedded layer
// curve, and the mesh invariants (conforming, nothing inverted, the surface's area).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "surface2d/mesh_check.h"

using namespace geovm;
using test::Vec;

namespace {

// The unit square, a layer on its bottom side y = 0 (10 segments of 0.1).
const char* kSquare = R"(
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].Size = 0.01;
Field[1].Ratio = 1.3;
Field[1].Thickness = 0.05;
BoundaryLayer Field = 1;
)";

// A square hole with a layer around it and a fan at its corner 6 (0.2, -0.2).
const char* kHole = R"(
Point(1) = {-1, -1, 0, 0.2}; Point(2) = {1, -1, 0, 0.2}; Point(3) = {1, 1, 0, 0.2}; Point(4) = {-1, 1, 0, 0.2};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {-0.2, -0.2, 0, 0.05}; Point(6) = {0.2, -0.2, 0, 0.05}; Point(7) = {0.2, 0.2, 0, 0.05};
Point(8) = {-0.2, 0.2, 0, 0.05};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(1) = {1, 2};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {5, 6, 7, 8};
Field[1].Size = 0.005;
Field[1].Ratio = 1.5;
Field[1].Thickness = 0.04;
Field[1].FanPointsList = {6};
Field[1].Quads = 1;
Mesh.BoundaryLayerFanElements = 6;
BoundaryLayer Field = 1;
)";

Vec up(const Vec&) { return {0, 0, 1}; }

// The elements of type `type` of surface s using node t.
size_t elementsAt(const mesh::Mesh& m, int s, int type, mesh::Tag t) {
  size_t n = 0;
  for (const auto& b : m.find(2, s)->blocks) {
    if (b.type != type) continue;
    const size_t k = b.nodes.size() / b.size();
    for (size_t e = 0; e < b.size(); ++e)
      for (size_t i = 0; i < k; ++i) n += b.nodes[k * e + i] == t;
  }
  return n;
}

// The heights (y, times `scale`, rounded) of the quadrangles' nodes of surface 1 at x.
std::set<long> columnHeights(const mesh::Mesh& m, double x, double scale) {
  std::set<long> heights;
  const auto xyz = test::nodeCoordinates(m);
  for (const auto& b : m.find(2, 1)->blocks)
    if (b.type == 3)
      for (mesh::Tag t : b.nodes)
        if (std::abs(xyz.at(t)[0] - x) < 1e-9) heights.insert(std::lround(xyz.at(t)[1] * scale));
  return heights;
}

}  // namespace

TEST(BoundaryLayer, ColumnHeightsAreAGeometricSeries) {
  mesh::Mesh m = test::meshScript(std::string(kSquare) + "Field[1].Quads = 1;\n");
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.0, 1e-9);
  // Heights 0.01, 0.01 + 0.013, + 0.0169 (the next, 0.0619, is beyond 0.05): three layers
  // of quadrangles over the 10 segments (Gmsh: 30 quadrangles, 220 triangles).
  EXPECT_EQ(st.quads, 30u);
  EXPECT_GT(st.triangles, 165u);
  EXPECT_LT(st.triangles, 275u);
  // The column at x = 0.5: the wall node and the three heights.
  EXPECT_EQ(columnHeights(m, 0.5, 1e6), (std::set<long>{0, 10000, 23000, 39900}));
  // The 1D mesh is unchanged: 10 segments on each side.
  for (int c = 1; c <= 4; ++c) EXPECT_EQ(m.find(1, c)->numElements(), 10u) << "curve " << c;
}

TEST(BoundaryLayer, WithoutQuadsEachQuadrangleIsSplit) {
  mesh::Mesh m = test::meshScript(kSquare);
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.0, 1e-9);
  EXPECT_EQ(st.quads, 0u);
  // The wall node at (0.5, 0) is in the split quadrangles of its two neighbouring columns.
  mesh::Tag wall = 0;
  const auto xyz = test::nodeCoordinates(m);
  for (mesh::Tag t : m.find(1, 1)->nodeTags)
    if (std::abs(xyz.at(t)[0] - 0.5) < 1e-9) wall = t;
  ASSERT_NE(wall, 0);
  EXPECT_GE(elementsAt(m, 1, 2, wall), 2u);
  EXPECT_LE(elementsAt(m, 1, 2, wall), 4u);
}

TEST(BoundaryLayer, FanAtAConvexCorner) {
  mesh::Mesh m = test::meshScript(kHole);
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 4.0 - 0.16, 1e-9);
  // 32 segments x 3 layers, and the fan: a quarter turn of 6 per half turn gives 3 inner
  // columns, 4 sectors of one triangle and 2 quadrangles (Gmsh: 104 quadrangles, 656
  // triangles, 4 triangles at point 6).
  EXPECT_EQ(st.quads, 104u);
  EXPECT_EQ(elementsAt(m, 1, 2, m.find(0, 6)->nodeTags[0]), 4u);
  EXPECT_GT(st.triangles, 490u);
  EXPECT_LT(st.triangles, 820u);
}

TEST(BoundaryLayer, EmbeddedCurveAndFansAsGmshBL2) {
  // benchmarks/2d/BL2.geo: a layer on both sides of an embedded curve, fans at a free
  // end and at the leading edge, three layer edges meeting at the trailing edge.
  const char* bl2 = R"(
l = .2;
Point(1) = {-1.1, -0.3, 0, l}; Point(2) = {-0.3, -0, 0, l}; Point(3) = {1, -0.3, 0, l};
Point(4) = {-0.3, -0.6, 0, l}; Point(5) = {0.7, -0.2, 0, l}; Point(6) = {0.7, -0.4, 0, l};
Spline(1) = {1, 4, 6, 3}; Spline(11) = {3 , 5 , 2 , 1};
Point(7) = {-1.4, .5, 0, l}; Point(8) = {-1.4, -1.1, 0, l}; Point(9) = {3.4, -1.1, 0, l};
Point(10) = {3.4, .5, 0, l};
Line(2) = {7, 10}; Line(3) = {9, 10}; Line(4) = {9, 8}; Line(5) = {8, 7};
Line Loop(6) = {2, -3, 4, 5}; Line Loop(7) = {1, 11}; Plane Surface(8) = {6, 7};
Point(11) = {2.2, -0.3, 0, l}; Line(9) = {3, 11}; Line {9} In Surface {8};
Field[1] = BoundaryLayer; Field[1].CurvesList = {1, 11, 9}; Field[1].SizeFar = 0.1;
Field[1].Size = 0.01; Field[1].Thickness = 0.1; Field[1].Ratio = 1.4;
Field[1].FanPointsList = {1, 11}; Field[1].FanPointsSizesList = {5, 4}; Field[1].Quads = 1;
BoundaryLayer Field = 1;
)";
  mesh::Mesh m = test::meshScript(bl2);
  // The outer loop turns clockwise: Gmsh orients the surface's elements along -z.
  const test::SurfaceStats st = test::checkSurface(m, 8,
                                                   [](const Vec&) {
                                                     return Vec{0, 0, -1};
                                                   },
                                                   {9});
  EXPECT_EQ(st.problems, "");
  EXPECT_EQ(st.quads, 166u);  // Gmsh: 166 quadrangles, 564 triangles
  EXPECT_GT(st.triangles, 420u);
  EXPECT_LT(st.triangles, 710u);
  EXPECT_NEAR(st.area, 6.928717267, 2e-3);  // Gmsh's area
}

TEST(BoundaryLayer, MeshAdaptOnlyTriangulatesTheRest) {
  // As Gmsh 4.8 (which refines before building the layer): the region outside the layer
  // is the constrained triangulation of its front and the outer square (Gmsh: 80).
  mesh::Mesh m = test::meshScript(std::string(kHole) + "Mesh.Algorithm = 1;\n");
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_EQ(st.quads, 104u);
  EXPECT_EQ(st.triangles, 80u);
  EXPECT_NEAR(st.area, 4.0 - 0.16, 1e-9);
}

TEST(BoundaryLayer, ClosedLayerWithCornersAndSizesList) {
  // All four sides: bisector columns at the corners, 40 segments x 3 layers; as Gmsh 4.8,
  // SizesList does not change the heights (Gmsh: 120 quadrangles, 220 triangles).
  std::string geo = kSquare;
  geo.replace(geo.find("CurvesList = {1}"), 16, "CurvesList = {1, 2, 3, 4}");
  mesh::Mesh m =
      test::meshScript(geo + "Field[1].Quads = 1; Field[1].SizesList = {0.002, 0.02};\n");
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.area, 1.0, 1e-9);
  EXPECT_EQ(st.quads, 120u);
  // The corner column at (0, 0) runs along the bisector (Gmsh weighs one normal by 1.01),
  // its nodes at distances 0.01, 0.023, 0.0399 from the sides (their geometric mean).
  const auto xyz = test::nodeCoordinates(m);
  std::set<long> diagonal;
  for (const auto& b : m.find(2, 1)->blocks)
    if (b.type == 3)
      for (mesh::Tag t : b.nodes) {
        const Vec& p = xyz.at(t);
        if (std::abs(p[0] - p[1]) <= 0.02 * p[0] && p[0] < 0.1)
          diagonal.insert(std::lround(std::sqrt(p[0] * p[1]) * 1e5));
      }
  EXPECT_EQ(diagonal, (std::set<long>{0, 1000, 2300, 3990}));
  EXPECT_GT(st.triangles, 165u);
  EXPECT_LT(st.triangles, 275u);
}

TEST(BoundaryLayer, BetaLawHeightsAndGmshsPrintout) {
  // NbLayers heights Size t_i / t_0 of the beta law; Gmsh 4.8 prints the t_i for each
  // column it grows (9 here: the layer's ends take the side curves' nodes).
  std::string log;
  mesh::Mesh m = test::meshScript(std::string(kSquare) +
                                      "Field[1].Quads = 1; Field[1].BetaLaw = 1; Field[1].NbLayers "
                                      "= 4; Field[1].Beta = 1.05;\n",
                                  "", &log);
  const test::SurfaceStats st = test::checkSurface(m, 1, up);
  EXPECT_EQ(st.problems, "");
  EXPECT_EQ(st.quads, 40u);  // Gmsh: 40 quadrangles, 206 triangles
  EXPECT_EQ(columnHeights(m, 0.5, 1e5), (std::set<long>{0, 1000, 3242, 7559, 13875}));
  const std::string line = "T =  7.20737E-02  2.33664E-01  5.44827E-01  1.00000E+00 \n";
  size_t count = 0;
  for (size_t p = log.find(line); p != std::string::npos; p = log.find(line, p + 1)) ++count;
  EXPECT_EQ(count, 9u);
}
