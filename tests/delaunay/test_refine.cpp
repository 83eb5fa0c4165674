// Refinement to a size field (Frontal-Delaunay and Delaunay): triangle counts against the
// area / (sqrt(3)/4 h^2) scale, quality thresholds, boundary kept, graded and anisotropic
// sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "delaunay/shapes.h"
#include "mesh/tri2d/delaunay2d.h"

using namespace geovm::mesh;
using namespace geovm::test;

namespace {

double equilateralCount(double area, double h) { return area / (std::sqrt(3.0) / 4 * h * h); }

Tri2DMesh mesh(const Tri2DInput& in, Tri2DAlgorithm algo,
               std::function<double(double, double)> size = {}) {
  Tri2DOptions opt;
  opt.algorithm = algo;
  opt.extendFromBoundary = !size;  // a given size field alone decides
  opt.size = std::move(size);
  return triangulate2D(in, opt);
}

}  // namespace

TEST(Refine, FrontalSquareConstantSize) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 50);  // h = 0.02 from the boundary
  const Tri2DMesh m = mesh(in, Tri2DAlgorithm::Frontal);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  expectInputKept(in, m);
  const double expected = equilateralCount(1.0, 0.02);
  EXPECT_NEAR(double(m.tris.size() / 3), expected, 0.05 * expected);
  const QualityStats q = qualityStats(m.xy, m.tris);
  EXPECT_GT(q.minGamma, 0.85);  // Gmsh 4.8.4's Frontal-Delaunay: 0.85 and 0.9995
  EXPECT_GT(q.meanGamma, 0.99);
}

TEST(Refine, DelaunaySquareConstantSize) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 50);
  const Tri2DMesh m = mesh(in, Tri2DAlgorithm::Delaunay);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  expectInputKept(in, m);
  const double expected = equilateralCount(1.0, 0.02);
  EXPECT_NEAR(double(m.tris.size() / 3), 1.1 * expected, 0.12 * expected);
  const QualityStats q = qualityStats(m.xy, m.tris);
  EXPECT_GT(q.minGamma, 0.6);  // Gmsh 4.8.4's Delaunay: 0.49 and 0.945
  EXPECT_GT(q.meanGamma, 0.94);
}

TEST(Refine, NoSmoothingKeepsConstrainedDelaunay) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 20);
  for (Tri2DAlgorithm algo : {Tri2DAlgorithm::Frontal, Tri2DAlgorithm::Delaunay}) {
    Tri2DOptions opt;
    opt.algorithm = algo;
    opt.smoothingSteps = 0;
    opt.optimizeSwaps = false;
    const Tri2DMesh m = triangulate2D(in, opt);
    EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 3.0, true)), "");
    // Boundary spacings are 0.1 and 0.05.
    EXPECT_GT(m.tris.size() / 3, size_t(equilateralCount(3.0, 0.1)));
    EXPECT_LT(m.tris.size() / 3, size_t(equilateralCount(3.0, 0.05)));
  }
}

TEST(Refine, GradedSizeCallback) {
  auto h = [](double x, double) { return 0.01 + 0.05 * x; };
  // A boundary graded like the size: steps of h(x) along the bottom and top sides.
  std::vector<double> xs{0.0};
  while (xs.back() < 1.0) xs.push_back(xs.back() + h(xs.back() + 0.5 * h(xs.back(), 0), 0));
  for (double& x : xs) x /= xs.back();
  const int nx = int(xs.size()) - 1, nr = 17, nl = 100;
  Tri2DInput in;
  for (int i = 0; i < nx; ++i) in.xy.insert(in.xy.end(), {xs[i], 0.0});
  for (int i = 0; i < nr; ++i) in.xy.insert(in.xy.end(), {1.0, double(i) / nr});
  for (int i = nx; i > 0; --i) in.xy.insert(in.xy.end(), {xs[i], 1.0});
  for (int i = nl; i > 0; --i) in.xy.insert(in.xy.end(), {0.0, double(i) / nl});
  const int n = int(in.xy.size() / 2);
  for (int i = 0; i < n; ++i) in.segments.insert(in.segments.end(), {i, (i + 1) % n});
  // Expected count: the integral of 1 / (sqrt(3)/4 h^2) over the square.
  double expected = 0;
  for (int i = 0; i < 1000; ++i) expected += 0.001 * equilateralCount(1.0, h((i + 0.5) / 1000, 0));
  for (Tri2DAlgorithm algo : {Tri2DAlgorithm::Frontal, Tri2DAlgorithm::Delaunay}) {
    const Tri2DMesh m = mesh(in, algo, h);
    EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
    expectInputKept(in, m);
    const double scale = algo == Tri2DAlgorithm::Frontal ? 1.0 : 1.1;
    EXPECT_NEAR(double(m.tris.size() / 3), scale * expected, 0.15 * expected);
    const QualityStats q = qualityStats(m.xy, m.tris);
    EXPECT_GT(q.minGamma, 0.5);
    EXPECT_GT(q.meanGamma, 0.9);
  }
}

TEST(Refine, SizeExtendedFromGradedBoundary) {
  // Boundary spacing 0.05 on the outer square, 0.01 on a small inner hole: the size
  // interpolates between them, so there are many more triangles than with 0.05 alone.
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 20);
  addCircle(in, 0.5, 0.5, 0.1, 63);
  const double area = 1.0 - loopArea(in, 80, 80 + 63);
  const Tri2DMesh m = mesh(in, Tri2DAlgorithm::Frontal);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, false)), "");
  EXPECT_GT(double(m.tris.size() / 3), 1.5 * equilateralCount(area, 0.05));
  EXPECT_LT(double(m.tris.size() / 3), equilateralCount(area, 0.01));
  EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.5);
}

TEST(Refine, HolesEmbeddedPointsAndSegmentsStay) {
  double area;
  int first;
  const Tri2DInput in = rectangleWithHoleAndEmbedded(&area, &first);
  const Tri2DMesh m = mesh(in, Tri2DAlgorithm::Frontal);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, false)), "");
  expectInputKept(in, m);
  std::set<int> used(m.tris.begin(), m.tris.end());
  EXPECT_TRUE(used.count(first + 2));
}

TEST(Refine, AnisotropicMetric) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 10);
  Tri2DOptions opt;
  // Sizes 0.1 along x and 0.02 along y: M = diag(1/0.1^2, 1/0.02^2).
  opt.metric = [](double, double, double m[3]) {
    m[0] = 100.0;
    m[1] = 0.0;
    m[2] = 2500.0;
  };
  const Tri2DMesh m = triangulate2D(in, opt);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  const double expected = 1.0 / (std::sqrt(3.0) / 4 * 0.1 * 0.02);
  EXPECT_NEAR(double(m.tris.size() / 3), expected, 0.35 * expected);
}

// Random star-shaped polygons (wavy, with noise) with random holes, refined by both
// algorithms: every result passes the invariant checker (boundary kept, area, orientation).
TEST(Refine, RandomPolygonsRobustness) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 12; ++trial) {
    double area;
    const Tri2DInput in = randomWavyPolygon(rng, trial, 50 + int(u(rng) * 300), &area);
    for (Tri2DAlgorithm algo : {Tri2DAlgorithm::Frontal, Tri2DAlgorithm::Delaunay}) {
      Tri2DOptions opt;
      opt.algorithm = algo;
      const double h = 0.02 + 0.05 * u(rng);
      opt.size = [h](double x, double y) { return h * (1.0 + 0.2 * (x + y)); };
      const Tri2DMesh m = triangulate2D(in, opt);
      ASSERT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, false)), "") << trial;
      expectInputKept(in, m);
      // The hole's boundary is much coarser than the size: some poorer triangles there.
      EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.25) << trial;
    }
  }
}

TEST(Refine, PointLimitStopsRefinement) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 4);
  Tri2DOptions opt;
  opt.size = [](double, double) { return 0.001; };
  opt.maxPoints = 5000;
  const Tri2DMesh m = triangulate2D(in, opt);
  EXPECT_TRUE(m.hitPointLimit);
  EXPECT_LE(m.xy.size() / 2, 5000u);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
}
