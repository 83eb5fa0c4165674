// Delaunay triangulation of point sets: random, grid (massively cocircular), duplicates,
// degenerate input; checked for conformity, orientation, area and the empty circle.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/delaunay2d.h"

using namespace geovm::mesh;

namespace {

// Boundary of a triangulation: the edges used once (for the checker's boundary input).
std::vector<int> boundaryEdges(const Tri2DMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (size_t t = 0; t < m.tris.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      int a = m.tris[t + i], b = m.tris[t + (i + 1) % 3];
      if (a > b) std::swap(a, b);
      ++count[{a, b}];
    }
  std::vector<int> out;
  for (auto& [e, n] : count)
    if (n == 1) out.insert(out.end(), {e.first, e.second});
  return out;
}

}  // namespace

TEST(Delaunay2D, RandomPoints) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> xy;
  for (int i = 0; i < 100000; ++i) xy.push_back(u(rng));
  // Corners make the hull (and its area) known exactly.
  for (double c : {0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0}) xy.push_back(c);
  const Tri2DMesh m = delaunay2D(xy);
  const int n = int(xy.size() / 2);
  // Euler: a triangulation of n points with h on the hull has 2n - 2 - h triangles.
  const std::vector<int> bnd = boundaryEdges(m);
  EXPECT_EQ(m.tris.size() / 3, size_t(2 * n - 2 - int(bnd.size() / 2)));
  CheckSpec spec;
  spec.boundary = bnd;
  spec.expectedArea = 1.0;
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, spec), "");
  EXPECT_EQ(m.xy, xy);  // the points are unchanged, in order
}

TEST(Delaunay2D, SmallSetBruteForceEmptyCircles) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> xy;
  for (int i = 0; i < 800; ++i) xy.push_back(u(rng) * 1e6);  // 400 points
  const Tri2DMesh m = delaunay2D(xy);
  int checked = 0;
  for (size_t t = 0; t < m.tris.size(); t += 3) {
    const double* a = &m.xy[2 * m.tris[t]];
    const double* b = &m.xy[2 * m.tris[t + 1]];
    const double* c = &m.xy[2 * m.tris[t + 2]];
    ASSERT_GT(geovm::numerics::orient2d(a, b, c), 0);
    for (int v = 0; v < 400; ++v) {
      ASSERT_LE(geovm::numerics::incircle(a, b, c, &m.xy[2 * v]), 0)
          << "triangle " << t / 3 << " point " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200000);
}

// A 200 x 200 grid: every cell's 4 corners are cocircular; points on the hull are collinear.
TEST(Delaunay2D, GridPointsCocircular) {
  std::vector<double> xy;
  const int k = 200;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      xy.push_back(0.1 * i);
      xy.push_back(0.1 * j);
    }
  const Tri2DMesh m = delaunay2D(xy);
  EXPECT_EQ(m.tris.size() / 3, size_t(2 * (k - 1) * (k - 1)));
  CheckSpec spec;
  spec.boundary = boundaryEdges(m);
  EXPECT_EQ(spec.boundary.size() / 2, size_t(4 * (k - 1)));
  spec.expectedArea = (0.1 * (k - 1)) * (0.1 * (k - 1));
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, spec), "");
}

TEST(Delaunay2D, DuplicatesAndLargeCoordinates) {
  std::vector<double> xy = {1e15, 1e15,     1e15 + 4, 1e15,     1e15 + 4, 1e15 + 4,
                            1e15, 1e15 + 4, 1e15 + 2, 1e15 + 2, 1e15 + 2, 1e15 + 2};
  const Tri2DMesh m = delaunay2D(xy);
  EXPECT_EQ(m.tris.size() / 3, 4u);
  ASSERT_EQ(m.duplicateOf.size(), 6u);
  EXPECT_TRUE((m.duplicateOf[4] == 5 && m.duplicateOf[5] == -1) ||
              (m.duplicateOf[5] == 4 && m.duplicateOf[4] == -1));
  CheckSpec spec;
  spec.boundary = boundaryEdges(m);
  spec.expectedArea = 16;
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, spec), "");
}

TEST(Delaunay2D, CollinearPointsAreAnError) {
  std::vector<double> xy;
  for (int i = 0; i < 10; ++i) xy.insert(xy.end(), {double(i), 2.0 * i});
  EXPECT_THROW(delaunay2D(xy), Tri2DError);
}

TEST(Delaunay2D, CheckerFindsProblems) {
  // Two triangles of a square with the non-Delaunay diagonal of a kite.
  const std::vector<double> xy = {0, 0, 4, 0, 5, 3, 0, 1};
  const std::vector<int> tris = {0, 1, 2, 0, 2, 3};
  CheckSpec spec;
  spec.boundary = {0, 1, 1, 2, 2, 3, 3, 0};
  EXPECT_NE(checkTriangulation(xy, tris, spec).find("not locally Delaunay"), std::string::npos);
  spec.delaunay = false;
  spec.expectedArea = 1.0;
  EXPECT_NE(checkTriangulation(xy, tris, spec).find("area"), std::string::npos);
  const std::vector<int> flipped = {0, 2, 1, 0, 2, 3};
  spec.expectedArea = -1;
  EXPECT_NE(checkTriangulation(xy, flipped, spec).find("counter-clockwise"), std::string::npos);
}
