// Constrained Delaunay triangulation of domains: boundary segments kept exactly, holes
// removed, embedded points and segments kept, invalid input rejected.
#include <gtest/gtest.h>

#include <set>

#include "delaunay/shapes.h"
#include "mesh/tri2d/delaunay2d.h"

using namespace geovm::mesh;
using namespace geovm::test;

namespace {

Tri2DMesh cdt(const Tri2DInput& in) {
  Tri2DOptions opt;
  opt.refine = false;
  return triangulate2D(in, opt);
}

}  // namespace

TEST(ConstrainedDelaunay, Square) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 25);
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 1.0, true)), "");
  EXPECT_EQ(m.tris.size() / 3, size_t(100 - 2));  // a polygon of n nodes: n - 2 triangles
  EXPECT_EQ(m.xy, in.xy);
}

TEST(ConstrainedDelaunay, LShapeClockwiseInput) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {0, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 0}}, 7);  // clockwise loop
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 3.0, true)), "");
  EXPECT_EQ(m.tris.size() / 3, size_t(42 - 2));
}

TEST(ConstrainedDelaunay, SquareWithManyHoles) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 40);
  const size_t outerSegs = in.segments.size() / 2;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) addCircle(in, 1.0 + 1.15 * i, 1.0 + 1.15 * j, 0.4, 24);
  const double holes = loopArea(in, outerSegs, in.segments.size() / 2);
  const double area = 100.0 - holes;
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, area, true)), "");
  // Euler for a polygon with h holes and n nodes, all on the boundary: n + 2h - 2 triangles.
  EXPECT_EQ(m.tris.size() / 3, size_t(160 + 64 * 24 + 2 * 64 - 2));
}

TEST(ConstrainedDelaunay, Circle20000BoundaryPoints) {
  Tri2DInput in;
  addCircle(in, 0.5, -0.25, 3.0, 20000);
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, loopArea(in, 0, 20000), true)), "");
  EXPECT_EQ(m.tris.size() / 3, size_t(20000 - 2));
}

TEST(ConstrainedDelaunay, EmbeddedPointsAndSegments) {
  Tri2DInput in;
  addLoop(in, {{0, 0}, {4, 0}, {4, 3}, {0, 3}}, 4);
  const int first = int(in.xy.size() / 2);
  // Embedded points, and an embedded polyline crossing many Delaunay edges.
  for (double p : {1.0, 1.0, 3.0, 2.0, 2.5, 0.5}) in.xy.push_back(p);
  in.xy.insert(in.xy.end(), {0.3, 1.5, 3.7, 1.6, 2.0, 2.7});
  in.embeddedSegments = {first + 3, first + 4, first + 4, first + 5};
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 12.0, true)), "");
  std::set<int> used(m.tris.begin(), m.tris.end());
  for (int v = 0; v < first + 6; ++v) EXPECT_TRUE(used.count(v)) << v;
}

TEST(ConstrainedDelaunay, SegmentRecoveryThroughManyPoints) {
  // A thin rectangle with dense points on both sides of a long constraint.
  Tri2DInput in;
  addLoop(in, {{0, 0}, {10, 0}, {10, 1}, {0, 1}}, 50);
  const int first = int(in.xy.size() / 2);
  for (int i = 1; i < 200; ++i) {
    in.xy.insert(in.xy.end(), {0.05 * i, 0.5 + ((i % 2) ? 0.01 : -0.01)});
  }
  in.xy.insert(in.xy.end(), {0.02, 0.5, 9.98, 0.5});
  const int a = first + 199, b = first + 200;
  in.embeddedSegments = {a, b};
  const Tri2DMesh m = cdt(in);
  EXPECT_EQ(checkTriangulation(m.xy, m.tris, specFor(in, 10.0, true)), "");
}

TEST(ConstrainedDelaunay, InvalidInput) {
  Tri2DInput crossing;
  addLoop(crossing, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1);
  crossing.embeddedSegments = {0, 2, 1, 3};
  EXPECT_THROW(cdt(crossing), Tri2DError);
  Tri2DInput onSegment;
  addLoop(onSegment, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 1);
  onSegment.xy.insert(onSegment.xy.end(), {1.0, 0.0});
  try {
    cdt(onSegment);
    FAIL() << "no error";
  } catch (const Tri2DError& e) {
    EXPECT_NE(std::string(e.what()).find("lies on the segment"), std::string::npos) << e.what();
  }
  Tri2DInput open;
  addLoop(open, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 2);
  open.segments.resize(open.segments.size() - 2);
  EXPECT_THROW(cdt(open), Tri2DError);
}
