// MeshAdapt (Tri2DAlgorithm::MeshAdapt): every result passes the invariant checker
// (conforming, counter-clockwise, boundary kept, area), the mean edge length follows a
// constant size within 20%, the minimum gamma stays above 0.3 on simple domains, and graded,
// anisotropic and embedded cases keep the boundary and follow the size.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "delaunay/shapes.h"
#include "mesh/tri2d/delaunay2d.h"

using namespace geovm::mesh;
using namespace geovm::test;

namespace {

Tri2DOptions adaptOptions(std::function<double(double, double)> size = {}) {
  Tri2DOptions opt;
  opt.algorithm = Tri2DAlgorithm::MeshAdapt;
  opt.extendFromBoundary = !size;
  opt.size = std::move(size);
  return opt;
}

// Mean length of the mesh's edges (each counted once) inside the box, optionally measured
// in a metric diag(mx, my).
double meanEdgeLength(const Tri2DMesh& m, double x0, double x1, double mx = 1, double my = 1) {
  std::set<std::pair<int, int>> seen;
  double sum = 0;
  int n = 0;
  for (size_t t = 0; t < m.tris.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      int a = m.tris[t + i], b = m.tris[t + (i + 1) % 3];
      if (a > b) std::swap(a, b);
      if (!seen.insert({a, b}).second) continue;
      const double cx = 0.5 * (m.xy[2 * a] + m.xy[2 * b]);
      if (cx < x0 || cx > x1) continue;
      const double dx = m.xy[2 * a] - m.xy[2 * b], dy = m.xy[2 * a + 1] - m.xy[2 * b + 1];
      sum += std::sqrt(mx * dx * dx + my * dy * dy);
      ++n;
    }
  return n ? sum / n : 0;
}

}  // namespace

TEST(Adapt, SquareConstantSizeFromTheCallback) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 25);  // boundary spacing 0.04 = the size
  const Tri2DMesh m = triangulate2D(in, adaptOptions([](double, double) { return 0.04; }));
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  expectInputKept(in, m);
  EXPECT_NEAR(meanEdgeLength(m, -1, 2), 0.04, 0.2 * 0.04);
  const double expected = 1.0 / (std::sqrt(3.0) / 4 * 0.04 * 0.04);
  EXPECT_NEAR(double(m.tris.size() / 3), expected, 0.25 * expected);
  const QualityStats q = qualityStats(m.xy, m.tris);
  EXPECT_GT(q.minGamma, 0.3);
  EXPECT_GT(q.meanGamma, 0.9);
}

TEST(Adapt, SquareSizeExtendedFromTheBoundary) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 40);  // spacing 0.05
  const Tri2DMesh m = triangulate2D(in, adaptOptions());
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 4.0, false)), "");
  EXPECT_NEAR(meanEdgeLength(m, -1, 3), 0.05, 0.2 * 0.05);
  EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.3);
  EXPECT_FALSE(m.hitPointLimit);
}

TEST(Adapt, GradedSizeFollowed) {
  // Size 0.02 on the left, 0.08 on the right: edges are 4 times longer on the right. The
  // boundary follows the same size (as its 1D mesh would).
  auto h = [](double x, double) { return 0.02 + 0.06 * x; };
  Tri2DInput in;
  std::vector<double> xs{0.0};
  while (xs.back() + h(xs.back(), 0) < 1.0 - 0.5 * h(1.0, 0))
    xs.push_back(xs.back() + h(xs.back(), 0));
  xs.push_back(1.0);
  const int nx = int(xs.size()), ny = int(std::lround(1.0 / h(1.0, 0)));
  for (int i = 0; i + 1 < nx; ++i) in.xy.insert(in.xy.end(), {xs[i], 0.0});  // bottom
  for (int i = 0; i < ny; ++i) in.xy.insert(in.xy.end(), {1.0, double(i) / ny});
  for (int i = nx - 1; i > 0; --i) in.xy.insert(in.xy.end(), {xs[i], 1.0});  // top
  for (int i = 50; i > 0; --i) in.xy.insert(in.xy.end(), {0.0, i / 50.0});
  const int np = int(in.xy.size() / 2);
  for (int i = 0; i < np; ++i) in.segments.insert(in.segments.end(), {i, (i + 1) % np});
  const Tri2DMesh m = triangulate2D(in, adaptOptions(h));
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  const double left = meanEdgeLength(m, 0.0, 0.15), right = meanEdgeLength(m, 0.85, 1.0);
  EXPECT_NEAR(left, h(0.075, 0), 0.2 * h(0.075, 0));
  EXPECT_NEAR(right, h(0.925, 0), 0.2 * h(0.925, 0));
  EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.3);
}

TEST(Adapt, HolesAndEmbeddedConstraintsKept) {
  double area;
  int first;
  const Tri2DInput in = rectangleWithHoleAndEmbedded(&area, &first);
  const Tri2DMesh m = triangulate2D(in, adaptOptions());
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, false)), "");
  expectInputKept(in, m);
  std::set<int> used(m.tris.begin(), m.tris.end());
  EXPECT_TRUE(used.count(first + 2));  // the embedded point is a mesh node
  EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.3);
}

TEST(Adapt, AnisotropicMetricLengths) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 10);
  Tri2DOptions opt = adaptOptions();
  // Sizes 0.1 along x and 0.025 along y.
  opt.metric = [](double, double, double m[3]) {
    m[0] = 100.0;
    m[1] = 0.0;
    m[2] = 1600.0;
  };
  const Tri2DMesh m = triangulate2D(in, opt);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
  // Edges have about unit length in the metric.
  EXPECT_NEAR(meanEdgeLength(m, -1, 2, 100.0, 1600.0), 1.0, 0.2);
  const double expected = 1.0 / (std::sqrt(3.0) / 4 * 0.1 * 0.025);
  EXPECT_NEAR(double(m.tris.size() / 3), expected, 0.35 * expected);
}

// Random wavy polygons with a hole: the invariants hold and no triangle is very poor.
TEST(Adapt, RandomPolygonsRobustness) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 8; ++trial) {
    double area;
    const Tri2DInput in = randomWavyPolygon(rng, trial, 50 + int(u(rng) * 200), &area);
    const double h = 0.03 + 0.05 * u(rng);
    const Tri2DMesh m = triangulate2D(
        in, adaptOptions([h](double x, double y) { return h * (1 + 0.2 * (x + y)); }));
    ASSERT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, false)), "") << trial;
    expectInputKept(in, m);
    EXPECT_GT(qualityStats(m.xy, m.tris).minGamma, 0.2) << trial;
  }
}

TEST(Adapt, PointLimitIsReported) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 4);
  Tri2DOptions opt = adaptOptions([](double, double) { return 0.001; });
  opt.maxPoints = 3000;
  const Tri2DMesh m = triangulate2D(in, opt);
  EXPECT_TRUE(m.hitPointLimit);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, false)), "");
}
