// Boundary-layer extrusions (`Extrude { Curve|Surface{..}; Layers{..}; ... }` without a
// transform): nodes at the layer heights along the normals averaged from the source
// mesh (a corner node between two sources takes the bisector), one field per index
// (opposite normals for a reversed source), element counts and areas, the top curves
// and surfaces, volumes of hexahedra and prisms, ScaleLastLayer, the points moved and
// the errors for what is not implemented.
#include <cmath>

#include "common/source_loc.h"
#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/high_order.h"
#include "structured/structured_fixture.h"

using namespace structured_test;

namespace {

geo::ExtrudeLayers layers(std::vector<int> n, std::vector<double> h, bool recombine,
                          int index = 0) {
  geo::ExtrudeLayers l;
  l.enabled = true;
  l.numElements = std::move(n);
  l.heights = std::move(h);
  l.recombine = recombine;
  l.boundaryLayerIndex = index;
  return l;
}

// Extrudes `ents` as a boundary layer; returns the new entities (top, body, laterals).
std::vector<geo::DimTag> extrudeLayer(geo::Model& m, std::vector<geo::DimTag> ents,
                                      const geo::ExtrudeLayers& l) {
  Log log;
  log.setVerbosity(0);
  geo::ExtrudeTransform t;
  t.kind = geo::ExtrudeKind::BoundaryLayer;
  return m.extrude(ents, t, &l, geo::GeoSettings(), log);
}

// The nodes of curve c's mesh (its end points included), from its begin to its end.
std::vector<V3> curveNodes(const Meshed& r, int c) {
  const mesh::ElementBlock* b = r.block(1, c, 1);
  std::vector<V3> out;
  if (!b) return out;
  out.push_back(r.at(b->nodes[0]));
  for (size_t i = 0; i < b->size(); ++i) out.push_back(r.at(b->nodes[2 * i + 1]));
  return out;
}

double sumOfAreas(const Meshed& m, int dim, int tag) {
  double total = 0;
  for (int type : {2, 3})
    if (const mesh::ElementBlock* b = m.block(dim, tag, type)) {
      const int n = type == 2 ? 3 : 4;
      for (size_t i = 0; i < b->size(); ++i) {
        V3 a = vectorArea(m, &b->nodes[n * i], n);
        total += std::sqrt(dot(a, a));
      }
    }
  return total;
}

// Sum of the volumes of hexahedra (5 tetrahedra each) or prisms (3 each).
double sumOfVolumes(const Meshed& m, int tag) {
  auto tet = [&](mesh::Tag a, mesh::Tag b, mesh::Tag c, mesh::Tag d) {
    return std::abs(
               dot(cross(sub(m.at(b), m.at(a)), sub(m.at(c), m.at(a))), sub(m.at(d), m.at(a)))) /
           6;
  };
  double total = 0;
  if (const mesh::ElementBlock* b = m.block(3, tag, 5))
    for (size_t i = 0; i < b->size(); ++i) {
      const mesh::Tag* v = &b->nodes[8 * i];
      total += tet(v[0], v[1], v[3], v[4]) + tet(v[1], v[2], v[3], v[6]) +
               tet(v[1], v[4], v[5], v[6]) + tet(v[3], v[4], v[6], v[7]) +
               tet(v[1], v[3], v[4], v[6]);
    }
  if (const mesh::ElementBlock* b = m.block(3, tag, 6))
    for (size_t i = 0; i < b->size(); ++i) {
      const mesh::Tag* v = &b->nodes[6 * i];
      total +=
          tet(v[0], v[1], v[2], v[3]) + tet(v[1], v[2], v[3], v[4]) + tet(v[2], v[3], v[4], v[5]);
    }
  return total;
}

// Polyline (0,0)-(1,0)-(1,1): lines 1 and 2 with 4 segments each.
geo::Model corner() {
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {1, 0, 0});
  m.addPoint(3, {1, 1, 0});
  m.addCurve(1, geo::CurveType::Line, {1, 2});
  m.addCurve(2, geo::CurveType::Line, {2, 3});
  m.tables().mesh.setTransfiniteCurve(m, {1, 2}, 5, 1, 1.);
  return m;
}

// The unit square in z = 0 (loop counter-clockwise), 4 x 4 transfinite.
geo::Model square(bool recombine) {
  geo::Model m;
  rectangle(m, 1, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 5, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  if (recombine) m.tables().mesh.setRecombine(m, 2, 1, true);
  return m;
}

void expectNear(V3 a, V3 b, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12) << what << " coordinate " << k;
}

TEST(BoundaryLayer2D, NodesAlongTheAveragedNormalsAtTheLayerHeights) {
  geo::Model m = corner();
  // Layers {2, 2} up to 0.02 then 0.1: boundaries at 0.01, 0.02, 0.06, 0.1.
  auto out = extrudeLayer(m, {{1, 1}, {1, 2}}, layers({2, 2}, {0.02, 0.1}, true));
  // Per curve: top, lateral surface, then the 2 lateral curves.
  ASSERT_EQ(out.size(), 8u);
  const int top1 = out[0].tag, s1 = out[1].tag, top2 = out[4].tag, s2 = out[5].tag;
  Meshed r = meshModel(m, 2);
  // Tangent x z: -y along line 1, +x along line 2; the corner takes the bisector.
  const double c = 0.1 / std::sqrt(2.);
  std::vector<V3> t1 = curveNodes(r, top1), t2 = curveNodes(r, top2);
  ASSERT_EQ(t1.size(), 5u);
  ASSERT_EQ(t2.size(), 5u);
  for (int i = 0; i < 4; ++i) expectNear(t1[i], {0.25 * i, -0.1, 0}, "top of line 1");
  expectNear(t1[4], {1 + c, -c, 0}, "corner");
  expectNear(t2[0], {1 + c, -c, 0}, "corner");
  for (int i = 1; i < 5; ++i) expectNear(t2[i], {1.1, 0.25 * i, 0}, "top of line 2");
  // The lateral curve from point 1: its nodes at the four layer boundaries.
  const int h[5] = {0, 1, 2, 6, 10};
  bool found = false;
  for (const auto& [tag, cv] : m.curves()) {
    if (!cv.boundaryLayer || !cv.extrude || cv.extrude->mode != geo::ExtrusionInfo::Extruded ||
        cv.extrude->source != 1)
      continue;
    found = true;
    std::vector<V3> n = curveNodes(r, tag);
    ASSERT_EQ(n.size(), 5u);
    for (int i = 0; i < 5; ++i) expectNear(n[i], {0, -0.01 * h[i], 0}, "lateral curve");
  }
  EXPECT_TRUE(found);
  // 4 segments x 4 layers of quadrangles on each lateral surface; line 1's covers 1 x 0.1
  // but for the corner cell, (0.75,0) (1,0) (1+c,-c) (0.75,-0.1).
  EXPECT_EQ(r.count(2, s1, 3), 16u);
  EXPECT_EQ(r.count(2, s1, 2), 0u);
  EXPECT_NEAR(sumOfAreas(r, 2, s1), 0.075 + 0.0125 + 0.175 * c, 1e-12);
  EXPECT_NEAR(sumOfAreas(r, 2, s2), sumOfAreas(r, 2, s1), 1e-12);
  // As Gmsh, the boundary-layer points moved; the model follows (movedBoundaryLayerPoints).
  auto moved = mesh::movedBoundaryLayerPoints(m, r.mesh);
  EXPECT_EQ(moved.size(), 3u);
}

TEST(BoundaryLayer2D, UsingViewMinus3SnapsTheNormalsToTheAxes) {
  geo::Model m = corner();
  geo::ExtrudeLayers l = layers({2}, {0.1}, true);
  l.viewIndex = -3;
  auto out = extrudeLayer(m, {{1, 1}, {1, 2}}, l);
  Meshed r = meshModel(m, 2);
  // The corner's bisector (1, -1) / sqrt 2 becomes (1, -1): the corner goes to (1.1, -0.1).
  std::vector<V3> t1 = curveNodes(r, out[0].tag);
  ASSERT_EQ(t1.size(), 5u);
  expectNear(t1[1], {0.25, -0.1, 0}, "top of line 1");
  expectNear(t1[4], {1.1, -0.1, 0}, "corner");
}

TEST(BoundaryLayer2D, EachIndexHasItsOwnNormalsAndTrianglesWithoutRecombine) {
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {2, 0, 0});
  m.addCurve(1, geo::CurveType::Line, {1, 2});
  m.tables().mesh.setTransfiniteCurve(m, {1}, 5, 1, 1.);
  auto below = extrudeLayer(m, {{1, 1}}, layers({3}, {0.3}, false, 0));
  auto above = extrudeLayer(m, {{1, -1}}, layers({3}, {0.3}, true, 1));
  Meshed r = meshModel(m, 2);
  for (const V3& p : curveNodes(r, below[0].tag)) EXPECT_NEAR(p[1], -0.3, 1e-12);
  for (const V3& p : curveNodes(r, above[0].tag)) EXPECT_NEAR(p[1], 0.3, 1e-12);
  EXPECT_EQ(r.count(2, below[1].tag, 2), 4u * 3u * 2u);
  EXPECT_EQ(r.count(2, above[1].tag, 3), 4u * 3u);
  EXPECT_NEAR(sumOfAreas(r, 2, below[1].tag), 0.6, 1e-12);
  EXPECT_NEAR(sumOfAreas(r, 2, above[1].tag), 0.6, 1e-12);
}

TEST(BoundaryLayer2D, SecondOrderNodesStayStraight) {
  // A quarter circle of radius 1 (8 segments), its layer 0.1 outwards: as Gmsh, the
  // second-order nodes of the top curve are the chords' midpoints (the curve's own
  // geometry still sits on the source).
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {1, 0, 0});
  m.addPoint(3, {0, 1, 0});
  m.addCircleArc(1, 2, 1, 3);
  m.tables().mesh.setTransfiniteCurve(m, {1}, 9, 1, 1.);
  const int top = extrudeLayer(m, {{1, 1}}, layers({2}, {0.1}, true))[0].tag;
  Meshed r = meshModel(m, 2);
  Log log;
  log.setVerbosity(0);
  mesh::setOrder(&m, &m.attributes(), r.mesh, mesh::OrderSettings{}, log);
  std::map<mesh::Tag, V3> at;
  for (const auto& e : r.mesh.entities())
    for (size_t k = 0; k < e.nodeTags.size(); ++k)
      at[e.nodeTags[k]] = {e.xyz[3 * k], e.xyz[3 * k + 1], e.xyz[3 * k + 2]};
  const mesh::ElementBlock* b = r.block(1, top, 8);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->size(), 8u);
  for (size_t i = 0; i < b->size(); ++i) {
    const V3 a = at.at(b->nodes[3 * i]), c = at.at(b->nodes[3 * i + 1]),
             mid = at.at(b->nodes[3 * i + 2]);
    expectNear(mid, {(a[0] + c[0]) / 2, (a[1] + c[1]) / 2, 0}, "second-order node");
    if (i > 0 && i < 7) {
      EXPECT_NEAR(std::hypot(mid[0], mid[1]), 1.1 * std::cos(M_PI / 32), 1e-12) << "line " << i;
    }
  }
}

TEST(BoundaryLayer3D, HexahedraAlongTheSurfaceNormal) {
  geo::Model m = square(true);
  auto out = extrudeLayer(m, {{2, 1}}, layers({3}, {0.3}, true));
  const int top = out[0].tag, v = out[1].tag;
  ASSERT_EQ(out[1].dim, 3);
  Meshed r = meshModel(m, 3);
  // The square's mesh is oriented along +z: every node of the top is 0.3 above.
  const mesh::MeshEntity* e = r.mesh.find(2, top);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->numNodes(), 9u);
  for (size_t i = 0; i < e->numNodes(); ++i) EXPECT_NEAR(e->xyz[3 * i + 2], 0.3, 1e-12);
  EXPECT_EQ(r.count(2, top, 3), 16u);
  EXPECT_EQ(r.count(3, v, 5), 16u * 3u);
  EXPECT_NEAR(sumOfVolumes(r, v), 0.3, 1e-12);
  // Each lateral surface: 4 x 3 quadrangles covering 1 x 0.3.
  for (size_t i = 2; i < out.size(); ++i) {
    EXPECT_EQ(r.count(2, out[i].tag, 3), 12u) << "lateral " << out[i].tag;
    EXPECT_NEAR(sumOfAreas(r, 2, out[i].tag), 0.3, 1e-12) << "lateral " << out[i].tag;
  }
}

TEST(BoundaryLayer3D, ReversedSourceAndScaleLastLayerWithPrisms) {
  geo::Model m = square(false);
  // The mean edge length of every source triangle is (2 + sqrt 2) / 12: the last layer
  // (0.1 .. 0.5) is scaled by it; a reversed source extrudes along -z.
  geo::ExtrudeLayers l = layers({1, 1}, {0.1, 0.5}, true);
  l.scaleLast = true;
  auto out = extrudeLayer(m, {{2, -1}}, l);
  Meshed r = meshModel(m, 3);
  const double scale = (2 + std::sqrt(2.)) / 12, height = 0.1 + 0.4 * scale;
  const mesh::MeshEntity* e = r.mesh.find(2, out[0].tag);
  ASSERT_TRUE(e);
  for (size_t i = 0; i < e->numNodes(); ++i) EXPECT_NEAR(e->xyz[3 * i + 2], -height, 1e-12);
  EXPECT_EQ(r.count(2, out[0].tag, 2), 32u);
  EXPECT_EQ(r.count(3, out[1].tag, 6), 32u * 2u);
  EXPECT_NEAR(sumOfVolumes(r, out[1].tag), height, 1e-12);
}

TEST(BoundaryLayer3D, ScaleLastLayerAveragesWithUnscaledNeighbours) {
  // Squares [0,1] x [0,1] (ScaleLastLayer) and [1,2] x [0,1] (not), 4 x 4 quadrangles
  // each, in the same layer index: the last layer (0.1 .. 0.5) scales by 0.25 on the
  // first, by 1 on the second and by their mean 0.625 on the shared edge.
  geo::Model m;
  polygon(m, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  m.addPoint(5, {2, 0, 0});
  m.addPoint(6, {2, 1, 0});
  m.addCurve(5, geo::CurveType::Line, {2, 5});
  m.addCurve(6, geo::CurveType::Line, {5, 6});
  m.addCurve(7, geo::CurveType::Line, {6, 3});
  m.addCurveLoop(2, {5, 6, 7, -2});
  m.addPlaneSurface(2, {2});
  m.tables().mesh.setTransfiniteCurve(m, m.tags(1), 5, 1, 1.);
  for (int s : {1, 2})
    m.tables().mesh.setTransfiniteSurface(m, s, "Left", {}),
        m.tables().mesh.setRecombine(m, 2, s, true);
  geo::ExtrudeLayers scaled = layers({1, 1}, {0.1, 0.5}, true);
  scaled.scaleLast = true;
  const int top1 = extrudeLayer(m, {{2, 1}}, scaled)[0].tag;
  const int top2 = extrudeLayer(m, {{2, 2}}, layers({1, 1}, {0.1, 0.5}, true))[0].tag;
  Meshed r = meshModel(m, 3);
  for (int top : {top1, top2}) {
    const mesh::MeshEntity* e = r.mesh.find(2, top);
    ASSERT_TRUE(e);
    for (size_t i = 0; i < e->numNodes(); ++i) {
      const double x = e->xyz[3 * i];
      EXPECT_NEAR(e->xyz[3 * i + 2], x < 1 ? 0.2 : 0.5, 1e-12)
          << "top " << top << " node at x = " << x;
    }
  }
  // The shared lateral curve from point 3 = (1, 1): 0.1, then 0.1 + 0.4 * 0.625 (as
  // gmsh 4.8.4 gives).
  int found = 0;
  for (const auto& [tag, c] : m.curves())
    if (c.boundaryLayer && c.extrude && c.extrude->mode == geo::ExtrusionInfo::Extruded &&
        c.extrude->source == 3) {
      std::vector<V3> n = curveNodes(r, tag);
      ASSERT_EQ(n.size(), 3u);
      expectNear(n[1], {1, 1, 0.1}, "inner layer");
      expectNear(n[2], {1, 1, 0.35}, "top");
      ++found;
    }
  EXPECT_EQ(found, 1);
}

// Meshing m up to dim stops with a ScriptError whose message contains `text`.
void expectMeshError(const geo::Model& m, int dim, const std::string& text) {
  try {
    meshModel(m, dim);
    ADD_FAILURE() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(BoundaryLayer, UsingViewBadIndicesAndMovedCurvesStopWithClearErrors) {
  geo::Model view = square(true);
  geo::ExtrudeLayers l = layers({2}, {0.1}, true);
  l.viewIndex = 0;
  extrudeLayer(view, {{2, 1}}, l);
  // No views in the session: the source surface is named.
  expectMeshError(view, 2,
                  "Boundary layer from surface 1: Using View[0]: no post-processing views");
  geo::Model index = square(true);
  extrudeLayer(index, {{2, 1}}, layers({2}, {0.1}, true, 2));
  expectMeshError(index, 2, "Boundary layer index should be 0 or 1 (Using Index[2])");
  // Gmsh knows View[-3] (normals snapped to the axes) and View[-5] (scaled by the
  // background field: tests/lang/meshstats/boundary_layer_field.geo) only.
  geo::Model unknown = square(true);
  l.viewIndex = -4;
  extrudeLayer(unknown, {{2, 1}}, l);
  expectMeshError(unknown, 2, ": unknown View[-4]");
  // A spline from a boundary-layer point would need its shape on the moved point (a
  // straight line is meshed again there: tests/lang/meshstats/boundary_layer_remesh.geo).
  geo::Model line = corner();
  auto out = extrudeLayer(line, {{1, 1}}, layers({2}, {0.1}, true));
  line.addPoint(10, {0, -1, 0});
  line.addPoint(11, {0.5, -2, 0});
  line.addCurve(10, geo::CurveType::Spline, {line.curveBegin(out[0].tag), 11, 10});
  expectMeshError(line, 2, "Curve 10 ends at a boundary layer point");
}

TEST(BoundaryLayer, OneDimensionalMeshLeavesTheLayerCurvesEmpty) {
  geo::Model m = corner();
  auto out = extrudeLayer(m, {{1, 1}}, layers({2}, {0.1}, true));
  Meshed r = meshModel(m, 1);
  EXPECT_EQ(r.count(1, out[0].tag, 1), 0u);
  EXPECT_EQ(r.count(1, 1, 1), 4u);
}

}  // namespace
