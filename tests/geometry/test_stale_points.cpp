// Tests of Gmsh's second model as Model::synchronize keeps it (geometry/stale_points.cpp).
// The expected point and curve tags are those Gmsh 4.8.4 writes for the same scripts
// (a Color command synchronises, then Coherence deletes duplicates, then the output).
#include <gtest/gtest.h>

#include "geometry/model.h"

namespace geovm::geo {
namespace {

std::vector<int> staleTags(const Model& m) {
  std::vector<int> out;
  for (const auto& [t, p] : m.stalePoints()) out.push_back(t);
  return out;
}

// Points 1..4, Line(1) = {1,2}, Line(2) = {3,4}, point 3 at point 1's place.
void twoLines(Model& m) {
  m.addPoint(1, {1, 0, 0}, 0.1);
  m.addPoint(2, {2, 1, 0}, 0.1);
  m.addPoint(3, {1, 0, 0}, 0.1);
  m.addPoint(4, {2, -1, 0}, 0.1);
  m.addCurve(1, CurveType::Line, {1, 2});
  m.addCurve(2, CurveType::Line, {3, 4});
}

TEST(GmshSync, PointOfAReplacedCurveEndStaysUntilTheNextSync) {
  GeoSettings s;
  Model m;
  twoLines(m);
  m.synchronize();  // Color ... {Point{2};}
  m.coherence(s);   // 3 merged into 1: Line 2 = {1, 4}
  EXPECT_EQ(m.tags(0), (std::vector<int>{1, 2, 4}));
  m.synchronize();  // the output: gmsh writes points 1 2 3 4
  EXPECT_EQ(staleTags(m), (std::vector<int>{3}));
  EXPECT_DOUBLE_EQ(m.stalePoints().at(3).x.x(), 1.0);
  m.synchronize();  // a later synchronisation drops it (gmsh: 1 2 4)
  EXPECT_TRUE(m.stalePoints().empty());
}

TEST(GmshSync, UnusedOrUnsyncedPointsGoAtOnce) {
  GeoSettings s;
  Model m;
  twoLines(m);
  m.addPoint(5, {1, 0, 0}, 0.1);  // unused duplicate
  m.synchronize();
  m.addPoint(6, {2, 1, 0}, 0.1);  // created after the synchronisation
  m.coherence(s);
  m.synchronize();  // gmsh: 1 2 3 4
  EXPECT_EQ(staleTags(m), (std::vector<int>{3}));
}

TEST(GmshSync, NoSynchronisationBeforeCoherenceNoStalePoint) {
  GeoSettings s;
  Model m;
  twoLines(m);
  m.coherence(s);
  m.synchronize();  // gmsh: 1 2 4
  EXPECT_TRUE(m.stalePoints().empty());
}

// Two squares sharing a side drawn twice: Coherence removes points 5, 6 and Line 5
// after a synchronisation; Line 5 stays in Gmsh's model while surface 2 lists it, so
// its points stay to the end (gmsh: points 1..8, curves 1 2 3 4 6 7 8).
TEST(GmshSync, PointsOfADeletedCurveStayWhileASurfaceListsIt) {
  GeoSettings s;
  Model m;
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {1, 0, 0}, 0.1);
  m.addPoint(3, {1, 1, 0}, 0.1);
  m.addPoint(4, {0, 1, 0}, 0.1);
  for (int i = 1; i <= 4; ++i) m.addCurve(i, CurveType::Line, {i, i % 4 + 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
  m.addPoint(5, {1, 0, 0}, 0.1);
  m.addPoint(6, {1, 1, 0}, 0.1);
  m.addPoint(7, {2, 0, 0}, 0.1);
  m.addPoint(8, {2, 1, 0}, 0.1);
  m.addCurve(5, CurveType::Line, {5, 6});
  m.addCurve(6, CurveType::Line, {5, 7});
  m.addCurve(7, CurveType::Line, {7, 8});
  m.addCurve(8, CurveType::Line, {8, 6});
  m.addCurveLoop(2, {6, 7, 8, -5});
  m.addPlaneSurface(2, {2});
  m.synchronize();  // Color Red {Surface{1};}
  m.coherence(s);
  EXPECT_EQ(m.tags(1), (std::vector<int>{1, 2, 3, 4, 6, 7, 8}));
  m.synchronize();  // Color Red {Surface{2};}
  m.synchronize();  // the output
  EXPECT_EQ(staleTags(m), (std::vector<int>{5, 6}));
  m.addPoint(9, {5, 5, 0}, 0.1);
  m.synchronize();  // once Line 5 has left Gmsh's model, they go too
  EXPECT_TRUE(m.stalePoints().empty());
}

}  // namespace
}  // namespace geovm::geo
