// Test domains for the 2D kernel: polygons (square, L, circle, holes) as Tri2DInput, and
// their exact-enough areas.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "mesh/delaunay2d.h"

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

}  // namespace geovm::test
