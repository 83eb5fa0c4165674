// Tests of the 1D mesher on analytic curves, against what Gmsh 4.8.4 gives for the same
// .geo script (`gmsh f.geo -1`, counting the line elements; node positions from its
// output file where stated).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "mesh/io/mesh_io.h"
#include "mesh/mesher1d.h"
#include "support/process.h"

namespace geovm::mesh {
namespace {

struct Segment : CurveEvaluator {
  Point3 a, b;
  Segment(Point3 p, Point3 q) : a(p), b(q) {}
  std::pair<double, double> range() const override { return {0, 1}; }
  Point3 point(double t) const override {
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
  }
  Point3 firstDerivative(double) const override { return {b[0] - a[0], b[1] - a[1], b[2] - a[2]}; }
};

struct Arc : CurveEvaluator {
  double r, a0, a1;
  Arc(double radius, double from, double to) : r(radius), a0(from), a1(to) {}
  std::pair<double, double> range() const override { return {a0, a1}; }
  Point3 point(double t) const override { return {r * std::cos(t), r * std::sin(t), 0}; }
  Point3 firstDerivative(double t) const override { return {-r * std::sin(t), r * std::cos(t), 0}; }
};

// Meshes a curve with Gmsh's size rule from its end point sizes.
size_t elements(const CurveEvaluator& c, CurveKind kind, double lc0, double lc1, double modelSize,
                double angle = 0) {
  CurveSizeModel size;
  size.modelSize = modelSize;
  size.beginSize = lc0;
  size.endSize = lc1;
  CurveMeshInput in;
  in.curve = &c;
  in.kind = kind;
  in.angle = angle;
  in.size = [&](double t, const Point3& p) { return size(c, t, p); };
  Mesh1DOptions opt;
  opt.modelSize = modelSize;
  return meshCurve(in, opt).numElements();
}

TEST(Mesher1D, StraightLineWithConstantSize) {
  // Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Line(1) = {1,2};  -> 10 lines
  Segment s({0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(elements(s, CurveKind::Line, 0.1, 0.1, 1), 10u);
  // Point(2) = {2,1,0,0.3} with 0.3 at both ends -> 8 lines
  Segment d({0, 0, 0}, {2, 1, 0});
  EXPECT_EQ(elements(d, CurveKind::Line, 0.3, 0.3, std::sqrt(5.0)), 8u);
}

TEST(Mesher1D, StraightLineWithLinearlyVaryingSize) {
  // sizes 0.1 -> 0.02 -> 21 lines
  Segment s({0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(elements(s, CurveKind::Line, 0.1, 0.02, 1), 21u);
  // size 0.5 at the first point only: the smoothing (Mesh.SmoothRatio) bounds the
  // growth of the size along the line -> 2 lines
  EXPECT_EQ(elements(s, CurveKind::Line, 0.5, kMaxSize, 1), 2u);
}

TEST(Mesher1D, CircleArcs) {
  // Circle(1) = {2,1,3}, quarter of the unit circle, lc 0.1 -> 16 lines
  Arc q(1, 0, M_PI / 2);
  EXPECT_EQ(elements(q, CurveKind::Circle, 0.1, 0.1, std::sqrt(2.0), M_PI / 2), 16u);
  // lc 10: Mesh.MinimumCircleNodes = 7 decides: 2 lines per quarter, 3 per half
  EXPECT_EQ(elements(q, CurveKind::Circle, 10, 10, std::sqrt(5.0), M_PI / 2), 2u);
  Arc h(1, 0, M_PI);
  EXPECT_EQ(elements(h, CurveKind::Circle, 10, 10, 2, M_PI), 3u);
  // a curve that is neither a line nor a circle gets Mesh.MinimumCurveNodes - 1 = 2
  EXPECT_EQ(elements(h, CurveKind::Other, 10, 10, 2), 2u);
  // a straight line only 1
  Segment s({0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(elements(s, CurveKind::Line, 10, 10, 1), 1u);
  // no size at either end: a tenth of the model size. Point(1) = {0,0,0}; Point(2) =
  // {1,1,1}; Line(1) = {1,2}; -> 10 lines; with Point(3) = {0,1,0} beside a unit line in
  // x (model diagonal sqrt 2) -> 8
  Segment diag({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(elements(diag, CurveKind::Line, kMaxSize, kMaxSize, std::sqrt(3.0)), 10u);
  EXPECT_EQ(elements(s, CurveKind::Line, kMaxSize, kMaxSize, std::sqrt(2.0)), 8u);
}

TEST(Mesher1D, SizeBoundsAndFactor) {
  // Mesh.MeshSizeMin = 0.3; Mesh.MeshSizeFactor = 0.5; lc 0.1 on a line of length 3 -> 20
  Segment s({0, 0, 0}, {3, 0, 0});
  CurveSizeModel size;
  size.modelSize = 3;
  size.beginSize = size.endSize = 0.1;
  size.minSize = 0.3;
  size.factor = 0.5;
  CurveMeshInput in;
  in.curve = &s;
  in.kind = CurveKind::Line;
  in.size = [&](double t, const Point3& p) { return size(s, t, p); };
  Mesh1DOptions opt;
  opt.modelSize = 3;
  EXPECT_EQ(meshCurve(in, opt).numElements(), 20u);
  // the curvature size of a circle of radius 2 with 20 elements per 2 pi: 2 pi / (0.5 * 20)
  Arc a(2, 0, M_PI / 2);
  CurveSizeModel c;
  c.modelSize = 10;
  c.fromCurvature = 20;
  EXPECT_NEAR(c(a, 0.3, a.point(0.3)), 2 * M_PI / 10, 1e-6);
}

// The counts above come from Gmsh 4.8.4; when gmsh is installed, check they still do.
TEST(Mesher1D, ReferenceCountsAreGmshs) {
  if (std::system("command -v gmsh >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gmsh is not on the PATH";
  struct Case {
    const char* geo;
    size_t lines;
  } cases[] = {
      {"Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Line(1) = {1,2};", 10},
      {"Point(1) = {0,0,0,0.3}; Point(2) = {2,1,0,0.3}; Line(1) = {1,2};", 8},
      {"Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.02}; Line(1) = {1,2};", 21},
      {"Point(1) = {0,0,0,0.5}; Point(2) = {1,0,0}; Line(1) = {1,2};", 2},
      {"Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {0,1,0,0.1}; Circle(1) = "
       "{2,1,3};",
       16},
      {"Point(1) = {0,0,0,10}; Point(2) = {1,0,0,10}; Point(3) = {0,1,0,10}; Circle(1) = {2,1,3};",
       2},
      {"Point(1) = {0,0,0,10}; Point(2) = {1,0,0,10}; Point(3) = {-1,0,0,10}; Circle(1) = {2,1,3};",
       3},
      {"Point(1) = {0,0,0,10}; Point(2) = {1,0,0,10}; Line(1) = {1,2};", 1},
      {"Point(1) = {0,0,0}; Point(2) = {1,1,1}; Line(1) = {1,2};", 10},
      {"Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {0,1,0}; Line(1) = {1,2};", 8},
      {"Mesh.MeshSizeMin = 0.3; Mesh.MeshSizeFactor = 0.5;"
       "Point(1) = {0,0,0,0.1}; Point(2) = {3,0,0,0.1}; Line(1) = {1,2};",
       20},
      {"Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Line(1) = {1,2};"
       "Transfinite Curve {1} = 11 Using Progression 1.2;",
       10},
  };
  std::string dir = geovm::test::tempDir();
  for (const Case& c : cases) {
    std::ofstream(dir + "/c.geo") << c.geo << "\n";
    auto r = geovm::test::run("gmsh c.geo -1 -o c.msh", dir);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    Mesh m;
    readMsh(m, dir + "/c.msh");
    size_t lines = 0;
    for (const MeshEntity& e : m.entities())
      if (e.dim == 1) lines += e.numElements();
    EXPECT_EQ(lines, c.lines) << c.geo;
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}

std::vector<double> transfinite(int n, int type, double coef) {
  Segment s({0, 0, 0}, {1, 0, 0});
  CurveMeshInput in;
  in.curve = &s;
  in.kind = CurveKind::Line;
  in.transfinite = TransfiniteCurve{n, type, coef};
  return meshCurve(in, Mesh1DOptions{}).params;
}

TEST(Mesher1D, TransfiniteProgressionAndBumpAsGmsh) {
  // node x coordinates in Gmsh's output for Transfinite Curve {1} = 11 Using Progression 1.2
  const double prog[] = {0.038522757498, 0.0847500658,   0.140222835416,
                         0.206790158917, 0.286670947887, 0.382527894327,
                         0.49755622961,  0.635590232015, 0.801231035302};
  std::vector<double> p = transfinite(11, 1, 1.2);
  ASSERT_EQ(p.size(), 9u);
  for (size_t i = 0; i < 9; i++) EXPECT_NEAR(p[i], prog[i], 1e-11) << i;
  // Transfinite Curve {-2} = 11 Using Progression 1.2: the reversed progression
  const double rev[] = {0.19876896438,  0.364409768395, 0.502443771295,
                        0.617472106898, 0.713329053525, 0.793209842586,
                        0.859777166109, 0.915249935697, 0.961477243938};
  std::vector<double> r = transfinite(11, -1, 1.2);
  for (size_t i = 0; i < 9; i++) EXPECT_NEAR(r[i], rev[i], 1e-11) << i;
  // Using Bump 0.2
  const double bump[] = {0.04195623408889219, 0.1090074482072667, 0.2088568939549753,
                         0.3429370196269558,  0.4999999999979542, 0.6570629803700989,
                         0.7911431060433483,  0.890992551791994,  0.9580437659108656};
  std::vector<double> b = transfinite(11, 2, 0.2);
  ASSERT_EQ(b.size(), 9u);
  for (size_t i = 0; i < 9; i++) EXPECT_NEAR(b[i], bump[i], 1e-11) << i;
  // = 7: uniform
  std::vector<double> u = transfinite(7, 1, 1.0);
  ASSERT_EQ(u.size(), 5u);
  for (size_t i = 0; i < 5; i++) EXPECT_NEAR(u[i], (i + 1) / 6.0, 1e-11);
}

TEST(Mesher1D, StoredInTheDataModel) {
  Segment s({0, 0, 0}, {1, 0, 0});
  CurveMeshInput in;
  in.curve = &s;
  in.kind = CurveKind::Line;
  in.transfinite = TransfiniteCurve{5, 1, 1.0};
  CurveMesh1D cm = meshCurve(in, Mesh1DOptions{});
  Mesh m;
  m.entity(0, 1).addNode(1, 0, 0, 0);
  m.entity(0, 2).addNode(2, 1, 0, 0);
  Tag node = 3, elem = 1;
  storeCurveMesh(m, 7, 1, 2, cm, node, elem);
  const MeshEntity& c = *m.find(1, 7);
  EXPECT_EQ(c.nodeTags, (std::vector<Tag>{3, 4, 5}));
  EXPECT_NEAR(c.params[1], 0.5, 1e-12);
  EXPECT_EQ(c.blocks[0].nodes, (std::vector<Tag>{1, 3, 3, 4, 4, 5, 5, 2}));
  EXPECT_EQ(node, 6u);
  EXPECT_EQ(elem, 5u);
}

TEST(Mesher1D, DegenerateAndClosedCurves) {
  Segment zero({1, 1, 1}, {1, 1, 1});
  CurveMeshInput in;
  in.curve = &zero;
  in.size = [](double, const Point3&) { return 0.1; };
  CurveMesh1D m = meshCurve(in, Mesh1DOptions{});
  EXPECT_EQ(m.length, 0.0);
  EXPECT_EQ(m.numElements(), 1u);  // Gmsh: one zero-length line
  in.degenerate = true;
  EXPECT_EQ(meshCurve(in, Mesh1DOptions{}).numElements(), 0u);
  // a closed full circle (OCC-style; the built-in kernel splits it: two half circles
  // with lc 0.5 give 7 + 7 in Gmsh): 2 pi / 0.5 = 12.57 -> (int)(12.57 + 1.99) - 1 = 13
  Arc full(1, 0, 2 * M_PI);
  EXPECT_EQ(elements(full, CurveKind::Circle, 0.5, 0.5, 2, 2 * M_PI), 13u);
  // recombination parity: an odd number of nodes
  CurveMeshInput odd;
  Segment s({0, 0, 0}, {1, 0, 0});
  odd.curve = &s;
  odd.size = [](double, const Point3&) { return 0.1; };
  odd.recombineParity = 1;
  EXPECT_EQ(meshCurve(odd, Mesh1DOptions{}).numElements(), 10u);
  odd.size = [](double, const Point3&) { return 1 / 10.5; };
  EXPECT_EQ(meshCurve(odd, Mesh1DOptions{}).numElements(), 12u);
}

}  // namespace
}  // namespace geovm::mesh
