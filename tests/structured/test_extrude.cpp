// Layered extrusions: surfaces swept from curves (layer heights, quadrangles or
// triangles, no duplicated nodes, orientation, rotations collapsing on the axis), top
// surfaces copying their source, and volumes (hexahedra, prisms; positive volumes that
// sum to the volume; the error for volumes not extruded).
#include "structured/structured_fixture.h"

#include <algorithm>

#include "common/source_loc.h"

using namespace structured_test;

namespace {

geo::ExtrudeLayers layers(std::vector<int> n, std::vector<double> h, bool recombine) {
  geo::ExtrudeLayers l;
  l.enabled = true;
  l.numElements = std::move(n);
  l.heights = std::move(h);
  l.recombine = recombine;
  return l;
}

// A quarter turn about `axis` through the origin.
geo::ExtrudeTransform quarterTurn(geo::Vec3 axis) {
  geo::ExtrudeTransform t;
  t.kind = geo::ExtrudeKind::Rotate;
  t.axis = axis;
  t.point = {0, 0, 0};
  t.angle = M_PI / 2;
  return t;
}

geo::ExtrudeTransform translation(geo::Vec3 v) {
  geo::ExtrudeTransform t;
  t.kind = geo::ExtrudeKind::Translate;
  t.translation = v;
  return t;
}

// Extrudes `ents` and returns the new entities (top, body, laterals).
std::vector<geo::DimTag> extrude(geo::Model& m, std::vector<geo::DimTag> ents,
                                 const geo::ExtrudeTransform& t, const geo::ExtrudeLayers& l) {
  Log log;
  log.setVerbosity(0);
  return m.extrude(ents, t, &l, geo::GeoSettings(), log);
}

// Line (0,0,0)-(1,0,0) with 4 segments.
geo::Model segment() {
  geo::Model m;
  m.addPoint(1, {0, 0, 0});
  m.addPoint(2, {1, 0, 0});
  m.addCurve(1, geo::CurveType::Line, {1, 2});
  m.tables().mesh.setTransfiniteCurve(m, {1}, 5, 1, 1.);
  return m;
}

TEST(ExtrudeSurface, LayersOfQuadranglesAtTheGivenHeights) {
  geo::Model m = segment();
  auto out = extrude(m, {{1, 1}}, translation({0, 0, 2}), layers({2, 3}, {0.3, 1}, true));
  const int s = out[1].tag;
  ASSERT_EQ(out[1].dim, 2);
  Meshed r = meshModel(m, 2);
  EXPECT_EQ(r.count(2, s, 3), 4u * 5u);
  EXPECT_EQ(r.count(2, s, 2), 0u);
  // Only the source's 3 interior nodes are swept (the lateral and top curves carry the
  // others), at the 4 inner layer boundaries z = 0.3, 0.6, 1.0667, 1.5333 (x 2).
  const mesh::MeshEntity* e = r.mesh.find(2, s);
  ASSERT_EQ(e->numNodes(), 3u * 4u);
  const double z[4] = {0.3, 0.6, 0.6 + 1.4 / 3, 0.6 + 2.8 / 3};
  for (size_t k = 0; k < e->numNodes(); ++k) {
    EXPECT_NEAR(e->xyz[3 * k], 0.25 * (1 + k / 4), 1e-12) << "node " << k;
    EXPECT_NEAR(e->xyz[3 * k + 2], z[k % 4], 1e-12) << "node " << k;
  }
  // Oriented along (source direction) x (extrusion) = -y, covering 1 x 2.
  EXPECT_NEAR(areaAlong(r, *r.block(2, s, 3), {0, -1, 0}), 2.0, 1e-12);
}

TEST(ExtrudeSurface, WithoutRecombineEachCellGivesTwoTriangles) {
  geo::Model m = segment();
  auto out = extrude(m, {{1, 1}}, translation({0, 0, 1}), layers({3}, {1}, false));
  Meshed r = meshModel(m, 2);
  const mesh::ElementBlock* t = r.block(2, out[1].tag, 2);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), 2u * 4u * 3u);
  EXPECT_NEAR(areaAlong(r, *t, {0, -1, 0}), 1.0, 1e-12);
  // Gmsh's split of the first cell: (a, b, b') and (a, b', a'), the diagonal from the
  // bottom of the source's begin side to the top of its end side.
  const V3 expected[6] = {{0, 0, 0}, {0.25, 0, 0},      {0.25, 0, 1. / 3},
                          {0, 0, 0}, {0.25, 0, 1. / 3}, {0, 0, 1. / 3}};
  for (int k = 0; k < 6; ++k)
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(r.at(t->nodes[k])[d], expected[k][d], 1e-12) << "node " << k;
}

TEST(ExtrudeSurface, RotationAboutAnAxisThroughAnEndCollapsesToTriangles) {
  // Rotating the segment a quarter turn about z through its begin point: a quarter
  // disc, whose cells at the centre are single triangles.
  geo::Model m = segment();
  auto out = extrude(m, {{1, 1}}, quarterTurn({0, 0, 1}), layers({6}, {1}, true));
  const int s = out[1].tag;
  Meshed r = meshModel(m, 2);
  EXPECT_EQ(r.count(2, s, 2), 6u);       // the cells touching the axis
  EXPECT_EQ(r.count(2, s, 3), 3u * 6u);  // the others
  double area =
      areaAlong(r, *r.block(2, s, 2), {0, 0, 1}) + areaAlong(r, *r.block(2, s, 3), {0, 0, 1});
  // The polygonal quarter disc of 6 sectors, radius 1.
  EXPECT_NEAR(area, 6 * 0.5 * std::sin(M_PI / 12), 1e-12);
}

TEST(ExtrudeSurface, TopSurfaceCopiesItsSource) {
  geo::Model m;
  rectangle(m, 1, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Right", {});
  auto out = extrude(m, {{2, 1}}, translation({0, 0, 1}), layers({2}, {1}, false));
  const int top = out[0].tag;
  ASSERT_EQ(out[0].dim, 2);
  Meshed r = meshModel(m, 2);
  const mesh::MeshEntity *src = r.mesh.find(2, 1), *dst = r.mesh.find(2, top);
  ASSERT_EQ(dst->numNodes(), src->numNodes());
  for (size_t k = 0; k < src->numNodes(); ++k) {
    EXPECT_NEAR(dst->xyz[3 * k], src->xyz[3 * k], 1e-12);
    EXPECT_NEAR(dst->xyz[3 * k + 2], 1., 1e-12);
  }
  EXPECT_EQ(r.count(2, top, 2), r.count(2, 1, 2));
  // Each lateral surface: 3 x 2 cells, 2 triangles each.
  for (size_t i = 2; i < out.size(); ++i)
    EXPECT_EQ(r.count(2, out[i].tag, 2), 12u) << "lateral " << out[i].tag;
}

// Volume of a hexahedron, prism, pyramid or tetrahedron split into tetrahedra from
// node 0 (signed: negative for an inverted element).
double signedVolume(const Meshed& r, const mesh::ElementBlock& b, size_t i) {
  const int n = b.nodesPerElement();
  const mesh::Tag* v = &b.nodes[n * i];
  auto tet = [&](int a, int c, int d, int e) {
    return dot(cross(sub(r.at(v[c]), r.at(v[a])), sub(r.at(v[d]), r.at(v[a]))),
               sub(r.at(v[e]), r.at(v[a]))) /
           6;
  };
  if (b.type == 4) return tet(0, 1, 2, 3);
  if (b.type == 6) return tet(0, 1, 2, 3) + tet(1, 2, 3, 4) + tet(2, 3, 4, 5);
  if (b.type == 7) return tet(0, 1, 2, 4) + tet(0, 2, 3, 4);
  return tet(0, 1, 3, 4) + tet(1, 2, 3, 6) + tet(1, 4, 5, 6) + tet(3, 6, 7, 4) + tet(1, 3, 4, 6);
}

TEST(ExtrudeVolume, RecombinedLayersGiveHexahedra) {
  geo::Model m;
  rectangle(m, 1, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 5, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  m.tables().mesh.setRecombine(m, 2, 1, true);
  auto out = extrude(m, {{2, 1}}, translation({0, 0, 2}), layers({2, 2}, {0.25, 1}, true));
  ASSERT_EQ(out[1].dim, 3);
  Meshed r = meshModel(m, 3);
  const mesh::ElementBlock* h = r.block(3, out[1].tag, 5);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->size(), 16u * 4u);
  // Interior nodes: the source's 3 x 3 at the 3 inner layer boundaries.
  EXPECT_EQ(r.mesh.find(3, out[1].tag)->numNodes(), 9u * 3u);
  double vol = 0;
  for (size_t i = 0; i < h->size(); ++i) {
    const double v = signedVolume(r, *h, i);
    EXPECT_GT(v, 0) << "hexahedron " << h->tags[i];
    vol += v;
  }
  EXPECT_NEAR(vol, 2.0, 1e-12);
}

// As benchmarks/3d/hexaprism.geo: the curves of a recombined surface get an odd number
// of nodes (one midpoint for a unit side of size 1); the top curves copy their sources'
// meshes, so they must be copies of those parity-adjusted meshes (the lateral surfaces
// and the volume then find every extruded node).
TEST(ExtrudeVolume, TopCurvesCopyTheParityAdjustedMeshOfRecombinedSources) {
  geo::Model m;
  polygon(m, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  m.setMeshSize({1, 2, 3, 4}, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  m.tables().mesh.setRecombine(m, 2, 1, true);
  auto out = extrude(m, {{2, 1}}, translation({0, 0, 1}), layers({1}, {}, true));
  ASSERT_EQ(out[1].dim, 3);
  Meshed r = meshModel(m, 3);
  for (int c = 1; c <= 4; ++c) EXPECT_EQ(r.mesh.find(1, c)->numNodes(), 1u) << "curve " << c;
  const geo::Surface& top = m.surface(out[0].tag);
  for (int c : top.curves)
    EXPECT_EQ(r.mesh.find(1, std::abs(c))->numNodes(), 1u) << "top curve " << c;
  EXPECT_EQ(r.count(2, out[0].tag, 3), 4u);
  const mesh::ElementBlock* h = r.block(3, out[1].tag, 5);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->size(), 4u);
  double vol = 0;
  for (size_t i = 0; i < h->size(); ++i) vol += signedVolume(r, *h, i);
  EXPECT_NEAR(vol, 1.0, 1e-12);
}

TEST(ExtrudeVolume, TrianglesGivePrismsAndTheAxisPyramids) {
  // A right triangle with a corner on the axis, rotated a quarter turn: prisms, and
  // pyramids/tetrahedra where the grid touches the axis; all positive.
  geo::Model m;
  polygon(m, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3}, 3, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  auto out = extrude(m, {{2, 1}}, quarterTurn({0, 1, 0}), layers({3}, {1}, true));
  Meshed r = meshModel(m, 3);
  const int v = out[1].tag;
  size_t total = 0;
  for (int type : {4, 6, 7}) {
    const mesh::ElementBlock* b = r.block(3, v, type);
    if (!b) continue;
    total += b->size();
    for (size_t i = 0; i < b->size(); ++i)
      EXPECT_GT(signedVolume(r, *b, i), 0) << "type " << type << " #" << i;
  }
  EXPECT_EQ(total, r.count(2, 1, 2) * 3);
  EXPECT_GT(r.count(3, v, 7) + r.count(3, v, 4), 0u);  // collapsed on the axis
  EXPECT_GT(r.count(3, v, 6), 0u);
}

TEST(ExtrudeVolume, WithoutRecombineTetrahedraConformToTheBoundary) {
  // A unit square of 3 x 3 cells split into triangles, extruded in 2 + 3 layers: each
  // prism gives 3 positive tetrahedra, every face of a tetrahedron is shared by two of
  // them or is a triangle of the boundary surfaces (re-triangulated laterals included).
  geo::Model m;
  rectangle(m, 1, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 4, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Alternate", {});
  auto out = extrude(m, {{2, 1}}, translation({0, 0, 1}), layers({2, 3}, {0.4, 1}, false));
  Meshed r = meshModel(m, 3);
  const int v = out[1].tag;
  const mesh::ElementBlock* t = r.block(3, v, 4);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), 18u * 5u * 3u);
  double vol = 0;
  std::map<std::array<mesh::Tag, 3>, int> faces;
  auto key = [](mesh::Tag a, mesh::Tag b, mesh::Tag c) {
    std::array<mesh::Tag, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (size_t i = 0; i < t->size(); ++i) {
    const double x = signedVolume(r, *t, i);
    EXPECT_GT(x, 0) << "tetrahedron " << t->tags[i];
    vol += x;
    const mesh::Tag* n = &t->nodes[4 * i];
    for (int f = 0; f < 4; ++f) faces[key(n[(f + 1) % 4], n[(f + 2) % 4], n[(f + 3) % 4])]++;
  }
  EXPECT_NEAR(vol, 1.0, 1e-12);
  std::map<std::array<mesh::Tag, 3>, int> boundary;
  for (const auto& d : out)
    if (d.dim == 2)
      if (const mesh::ElementBlock* b = r.block(2, d.tag, 2))
        for (size_t i = 0; i < b->size(); ++i)
          boundary[key(b->nodes[3 * i], b->nodes[3 * i + 1], b->nodes[3 * i + 2])]++;
  for (size_t i = 0; i < r.block(2, 1, 2)->size(); ++i) {
    const mesh::Tag* n = &r.block(2, 1, 2)->nodes[3 * i];
    boundary[key(n[0], n[1], n[2])]++;
  }
  EXPECT_EQ(boundary.size(), 2u * 18u + 4u * 2u * 3u * 5u);
  for (const auto& [f, n] : faces)
    EXPECT_EQ(n, boundary.count(f) ? 1 : 2) << "face " << f[0] << " " << f[1] << " " << f[2];
  for (const auto& [f, n] : boundary)
    EXPECT_EQ(faces.count(f), 1u) << "boundary triangle not a tetrahedron face";
}

TEST(ExtrudeVolume, WithoutLayersIsMeshedIntoTetrahedraAndPyramids) {
  geo::Model m;
  rectangle(m, 1, 1);
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4}, 3, 1, 1.);
  m.tables().mesh.setTransfiniteSurface(m, 1, "Left", {});
  m.tables().mesh.setRecombine(m, 2, 1, true);
  // Extruded without layers: the unstructured mesher fills it, with a pyramid on each
  // of the 6 x 4 quadrangles of its boundary.
  Log log;
  log.setVerbosity(0);
  auto out = m.extrude({{2, 1}}, translation({0, 0, 1}), nullptr, geo::GeoSettings(), log);
  m.tables().mesh.setTransfiniteCurve(m, m.tags(1), 3, 1, 1.);
  for (const auto& d : out)
    if (d.dim == 2)
      m.tables().mesh.setTransfiniteSurface(m, d.tag, "Left", {}),
          m.tables().mesh.setRecombine(m, 2, d.tag, true);
  const Meshed r = meshModel(m, 3);
  EXPECT_EQ(r.count(3, 1, 7), 24u);
  EXPECT_GT(r.count(3, 1, 4), 24u);
}

}  // namespace
