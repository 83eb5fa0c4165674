// Test domains for the 2D kernel: polygons (square, L, circle, holes) as Tri2DInput, and
// their exact-enough areas.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "mesh/tri2d/delaunay2d.h"

namespace geovm::test {

// Appends a closed polygon loop through the corners, each side cut into n segments.
inline void addLoop(mesh::Tri2DInput& in, const std::vector<std::array<double, 2>>& corners,
                    int n) {
  const int first = int(in.xy.size() / 2);
  const int m = int(corners.size());
  for (int s = 0; s < m; ++s) {
    const auto& a = corners[s];
    const auto& b = corners[(s + 1) % m];
    for (int i = 0; i < n; ++i) {
      const double t = double(i) / n;
      in.xy.push_back(a[0] + t * (b[0] - a[0]));
      in.xy.push_back(a[1] + t * (b[1] - a[1]));
    }
  }
  const int count = m * n;
  for (int i = 0; i < count; ++i) {
    in.segments.push_back(first + i);
    in.segments.push_back(first + (i + 1) % count);
  }
}

// A circle of n points (a regular polygon), counter-clockwise.
inline void addCircle(mesh::Tri2DInput& in, double cx, double cy, double r, int n) {
  const int first = int(in.xy.size() / 2);
  for (int i = 0; i < n; ++i) {
    in.xy.push_back(cx + r * std::cos(2 * M_PI * i / n));
    in.xy.push_back(cy + r * std::sin(2 * M_PI * i / n));
  }
  for (int i = 0; i < n; ++i) {
    in.segments.push_back(first + i);
    in.segments.push_back(first + (i + 1) % n);
  }
}

// Signed area enclosed by the boundary segments (sum of the loops' shoelace terms; holes
// given clockwise or counter-clockwise are handled by the caller's expectation).
inline double loopArea(const mesh::Tri2DInput& in, size_t firstSeg, size_t endSeg) {
  double a = 0;
  for (size_t s = firstSeg; s < endSeg; ++s) {
    const int i = in.segments[2 * s], j = in.segments[2 * s + 1];
    a += 0.5 * (in.xy[2 * i] * in.xy[2 * j + 1] - in.xy[2 * j] * in.xy[2 * i + 1]);
  }
  return a;
}

inline mesh::CheckSpec specFor(const mesh::Tri2DInput& in, double area, bool delaunay) {
  mesh::CheckSpec s;
  s.boundary = in.segments;
  s.embedded = in.embeddedSegments;
  s.expectedArea = area;
  s.delaunay = delaunay;
  return s;
}

// A 3 x 2 rectangle (30 segments a side) with a circular hole of 20 segments, an embedded
// segment and an embedded point (input points first .. first + 2); *area: the domain's.
inline mesh::Tri2DInput rectangleWithHoleAndEmbedded(double* area, int* first) {
  mesh::Tri2DInput in;
  addLoop(in, {{0, 0}, {3, 0}, {3, 2}, {0, 2}}, 30);
  const size_t outer = in.segments.size() / 2;
  addCircle(in, 0.7, 1.0, 0.3, 20);
  *area = 6.0 - loopArea(in, outer, outer + 20);
  *first = int(in.xy.size() / 2);
  in.xy.insert(in.xy.end(), {2.0, 0.5, 2.5, 1.5, 1.5, 1.8});
  in.embeddedSegments = {*first, *first + 1};
  return in;
}

// A random star-shaped wavy polygon of n points (with noise) and a random circular hole.
inline mesh::Tri2DInput randomWavyPolygon(std::mt19937_64& rng, int trial, int n, double* area) {
  std::uniform_real_distribution<double> u(0, 1);
  mesh::Tri2DInput in;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double r = 1.0 + 0.3 * std::sin(3 * a + trial) + 0.2 * u(rng) / n;
    in.xy.insert(in.xy.end(), {r * std::cos(a), r * std::sin(a)});
    in.segments.insert(in.segments.end(), {i, (i + 1) % n});
  }
  const size_t outer = in.segments.size() / 2;
  addCircle(in, 0.1 * u(rng), 0.1 * u(rng), 0.2 + 0.3 * u(rng), 10 + int(u(rng) * 30));
  *area = loopArea(in, 0, outer) - loopArea(in, outer, in.segments.size() / 2);
  return in;
}

// The input points are the first output points, unchanged.
inline void expectInputKept(const mesh::Tri2DInput& in, const mesh::Tri2DMesh& m) {
  ASSERT_GE(m.xy.size(), in.xy.size());
  for (size_t i = 0; i < in.xy.size(); ++i) ASSERT_EQ(m.xy[i], in.xy[i]) << i;
}

}  // namespace geovm::test
