// Transfinite volumes: a unit cube block (node and element counts, exact volume,
// positive Jacobians, boundary faces identical to the surfaces' elements) meshed into
// hexahedra (recombined faces) or six tetrahedra per cell (triangle faces, as Gmsh not
// matched to the faces' diagonals), a curved
// block's volume, and the errors (a face with unmatched node counts, wrong corners).
#include "structured/structured_fixture.h"

#include <algorithm>
#include <iterator>
#include <set>

#include "common/source_loc.h"

using namespace structured_test;

namespace {

// A block with corners pts[0..7] (points 1..8: bottom 1-4, top 5-8), lines 1-4 bottom,
// 5-8 top, 9-12 vertical; with `arcs`, curves 2, 4, 6, 8 are circle arcs around the
// z axis (centres: points 9 at z = 0, 10 at z = 1) and surfaces 4, 6 filled.
geo::Model block(const std::vector<geo::Vec3>& pts, std::array<int, 3> n, bool recombine,
                 bool arcs = false) {
  geo::Model m;
  for (int i = 0; i < 8; ++i) m.addPoint(i + 1, pts[i], 1.);
  if (arcs) m.addPoint(9, {0, 0, 0}, 1.), m.addPoint(10, {0, 0, 1}, 1.);
  const int ends[12][2] = {{1, 2}, {2, 3}, {3, 4}, {4, 1}, {5, 6}, {6, 7},
                           {7, 8}, {8, 5}, {1, 5}, {2, 6}, {3, 7}, {4, 8}};
  for (int c = 0; c < 12; ++c) {
    const bool arc = arcs && (c == 1 || c == 3 || c == 5 || c == 7);
    if (arc)
      m.addCircleArc(c + 1, ends[c][0], c < 4 ? 9 : 10, ends[c][1]);
    else
      m.addCurve(c + 1, geo::CurveType::Line, {ends[c][0], ends[c][1]});
  }
  const std::vector<std::vector<int>> loops = {{1, 2, 3, 4},     {5, 6, 7, 8},     {1, 10, -5, -9},
                                               {2, 11, -6, -10}, {3, 12, -7, -11}, {4, 9, -8, -12}};
  for (int s = 0; s < 6; ++s) {
    m.addCurveLoop(s + 1, loops[s]);
    if (arcs && (s == 3 || s == 5))
      m.addSurfaceFilling(s + 1, {s + 1});
    else
      m.addPlaneSurface(s + 1, {s + 1});
    m.tables().mesh.setTransfiniteSurface(m, s + 1, "Left", {});
    if (recombine) m.tables().mesh.setRecombine(m, 2, s + 1, true);
  }
  m.tables().mesh.setTransfiniteCurve(m, {1, 3, 5, 7}, n[0], 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {2, 4, 6, 8}, n[1], 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {9, 10, 11, 12}, n[2], 1, 1.);
  m.addSurfaceLoop(1, {1, 2, 3, 4, 5, 6});
  m.addVolume(1, {1});
  m.tables().mesh.setTransfiniteVolume(m, 1, {});
  return m;
}

const std::vector<geo::Vec3> kUnitCube = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

double det(V3 a, V3 b, V3 c) { return dot(a, cross(b, c)); }

// Signed volume of a tetrahedron.
double tetVolume(const Meshed& r, const mesh::Tag* v) {
  return det(sub(r.at(v[1]), r.at(v[0])), sub(r.at(v[2]), r.at(v[0])),
             sub(r.at(v[3]), r.at(v[0]))) /
         6.;
}

// A hexahedron's volume (six tetrahedra around its 0-6 diagonal); every corner's
// Jacobian (its three edges' triple product) is checked positive.
double hexVolume(const Meshed& r, const mesh::Tag* v) {
  const int around[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                            {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  for (int c = 0; c < 8; ++c) {
    const V3 o = r.at(v[c]);
    EXPECT_GT(det(sub(r.at(v[around[c][0]]), o), sub(r.at(v[around[c][1]]), o),
                  sub(r.at(v[around[c][2]]), o)),
              0)
        << "corner " << c;
  }
  const int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6},
                          {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double total = 0;
  for (const auto& t : tets) {
    const mesh::Tag q[4] = {v[t[0]], v[t[1]], v[t[2]], v[t[3]]};
    total += tetVolume(r, q);
  }
  return total;
}

using Face = std::vector<mesh::Tag>;  // sorted node tags

// The faces of the volume's elements that belong to one element only.
std::set<Face> outerFaces(const mesh::ElementBlock& b) {
  const std::vector<std::vector<int>> hex = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const std::vector<std::vector<int>> tet = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}};
  const auto& faces = b.type == 5 ? hex : tet;
  const size_t n = b.type == 5 ? 8 : 4;
  std::map<Face, int> count;
  for (size_t e = 0; e < b.size(); ++e)
    for (const auto& f : faces) {
      Face k;
      for (int c : f) k.push_back(b.nodes[e * n + c]);
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  std::set<Face> out;
  for (const auto& [k, c] : count) {
    EXPECT_LE(c, 2);
    if (c == 1) out.insert(k);
  }
  return out;
}

// The elements of the six surfaces as sorted node lists.
std::set<Face> surfaceFaces(const Meshed& r) {
  std::set<Face> out;
  for (int s = 1; s <= 6; ++s)
    for (const auto& b : r.mesh.find(2, s)->blocks) {
      const size_t n = b.type == 2 ? 3 : 4;
      for (size_t e = 0; e < b.size(); ++e) {
        Face k(b.nodes.begin() + e * n, b.nodes.begin() + (e + 1) * n);
        std::sort(k.begin(), k.end());
        out.insert(k);
      }
    }
  return out;
}

TEST(TransfiniteVolume, UnitCubeGivesHexahedra) {
  Meshed r = meshModel(block(kUnitCube, {4, 5, 6}, true), 3);
  EXPECT_EQ(r.mesh.numNodes(), 4u * 5u * 6u);
  EXPECT_EQ(r.mesh.find(3, 1)->numNodes(), 2u * 3u * 4u);
  const mesh::ElementBlock* h = r.block(3, 1, 5);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->size(), 3u * 4u * 5u);
  EXPECT_EQ(r.mesh.find(3, 1)->numElements(), 60u);
  double volume = 0;
  for (size_t e = 0; e < h->size(); ++e) volume += hexVolume(r, &h->nodes[8 * e]);
  EXPECT_NEAR(volume, 1.0, 1e-12);
  // The block's outer faces are the surfaces' quadrangles, node for node.
  EXPECT_EQ(outerFaces(*h), surfaceFaces(r));
  // Interior nodes on the regular grid: x in thirds, y in quarters, z in fifths.
  for (mesh::Tag t : r.mesh.find(3, 1)->nodeTags) {
    const V3 p = r.at(t);
    EXPECT_NEAR(p[0] * 3, std::round(p[0] * 3), 1e-12);
    EXPECT_NEAR(p[1] * 4, std::round(p[1] * 4), 1e-12);
    EXPECT_NEAR(p[2] * 5, std::round(p[2] * 5), 1e-12);
  }
}

TEST(TransfiniteVolume, TriangleFacesGiveSixTetrahedraPerCellAsGmsh) {
  Meshed r = meshModel(block(kUnitCube, {3, 4, 5}, false), 3);
  EXPECT_EQ(r.mesh.numNodes(), 3u * 4u * 5u);
  const mesh::ElementBlock* t = r.block(3, 1, 4);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), 6u * 2u * 3u * 4u);
  double volume = 0;
  for (size_t e = 0; e < t->size(); ++e) {
    const double v = tetVolume(r, &t->nodes[4 * e]);
    EXPECT_GT(v, 0) << "tetrahedron " << t->tags[e];
    volume += v;
  }
  EXPECT_NEAR(volume, 1.0, 1e-12);
  // As Gmsh's, the cells' diagonals are not matched to the faces' triangles: Gmsh 4.8.4
  // gives the same 104 outer triangles, 64 of them the surfaces' ones, on this block.
  const std::set<Face> outer = outerFaces(*t), faces = surfaceFaces(r);
  EXPECT_EQ(outer.size(), 104u);
  EXPECT_EQ(faces.size(), 104u);
  std::vector<Face> common;
  std::set_intersection(outer.begin(), outer.end(), faces.begin(), faces.end(),
                        std::back_inserter(common));
  EXPECT_EQ(common.size(), 64u);
}

TEST(TransfiniteVolume, GivenCornersOrientTheBlock) {
  geo::Model m = block(kUnitCube, {3, 4, 5}, true);
  // Corners from point 2: the block's i runs along y (curve 2, 4 nodes), j along -x.
  m.tables().mesh.setTransfiniteVolume(m, 1, {2, 3, 4, 1, 6, 7, 8, 5});
  Meshed r = meshModel(m, 3);
  const mesh::ElementBlock* h = r.block(3, 1, 5);
  ASSERT_NE(h, nullptr);
  ASSERT_EQ(h->size(), 2u * 3u * 4u);
  double volume = 0;
  for (size_t e = 0; e < h->size(); ++e) volume += hexVolume(r, &h->nodes[8 * e]);
  EXPECT_NEAR(volume, 1.0, 1e-12);
  // First hexahedron: from point 2 along y, then -x, then z.
  const V3 a = r.at(h->nodes[0]), b = r.at(h->nodes[1]), d = r.at(h->nodes[3]),
           e = r.at(h->nodes[4]);
  EXPECT_EQ(a, (V3{1, 0, 0}));
  EXPECT_NEAR(b[1], 1. / 3., 1e-12);
  EXPECT_NEAR(d[0], 0.5, 1e-12);
  EXPECT_NEAR(e[2], 0.25, 1e-12);
  EXPECT_EQ(outerFaces(*h), surfaceFaces(r));
}

TEST(TransfiniteVolume, LeftHandedCornersGivePositiveElementsAsGmsh) {
  // Corners 1 4 3 2 5 8 7 6: the block's (i, j, k) frame is left-handed. gmsh 4.8.4 -3
  // reverses such elements (GModel::setAllVolumesPositive after meshing): on this cube
  // with 4 nodes per curve its 27 hexahedra (162 tetrahedra without Recombine) are all
  // positive, and its $Elements section is the same as geovm's.
  geo::Model m = block(kUnitCube, {3, 4, 5}, true);
  m.tables().mesh.setTransfiniteVolume(m, 1, {1, 4, 3, 2, 5, 8, 7, 6});
  Meshed r = meshModel(m, 3);
  const mesh::ElementBlock* h = r.block(3, 1, 5);
  ASSERT_NE(h, nullptr);
  ASSERT_EQ(h->size(), 2u * 3u * 4u);
  double volume = 0;
  for (size_t e = 0; e < h->size(); ++e) volume += hexVolume(r, &h->nodes[8 * e]);
  EXPECT_NEAR(volume, 1.0, 1e-12);
  // Without Recombine: six tetrahedra per cell, each reversed (nodes 0 and 1 swapped).
  geo::Model t = block(kUnitCube, {3, 4, 5}, false);
  t.tables().mesh.setTransfiniteVolume(t, 1, {1, 4, 3, 2, 5, 8, 7, 6});
  Meshed q = meshModel(t, 3);
  const mesh::ElementBlock* k = q.block(3, 1, 4);
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->size(), 6u * 2u * 3u * 4u);
  double tv = 0;
  for (size_t e = 0; e < k->size(); ++e) {
    const double v = tetVolume(q, &k->nodes[4 * e]);
    EXPECT_GT(v, 0) << "tetrahedron " << k->tags[e];
    tv += v;
  }
  EXPECT_NEAR(tv, 1.0, 1e-12);
}

TEST(TransfiniteVolume, CurvedBlockVolume) {
  // A quarter of the annulus 1 < r < 2, height 1: volume 3 pi / 4.
  const std::vector<geo::Vec3> pts = {{1, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 1, 0},
                                      {1, 0, 1}, {2, 0, 1}, {0, 2, 1}, {0, 1, 1}};
  Meshed r = meshModel(block(pts, {5, 21, 4}, true, true), 3);
  const mesh::ElementBlock* h = r.block(3, 1, 5);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->size(), 4u * 20u * 3u);
  double volume = 0;
  for (size_t e = 0; e < h->size(); ++e) volume += hexVolume(r, &h->nodes[8 * e]);
  const double exact = 3 * M_PI / 4;
  EXPECT_NEAR(volume, exact, 0.005 * exact);
  EXPECT_LT(volume, exact);  // polygonal arcs lie inside
  // Interior nodes between the two cylinders.
  for (mesh::Tag t : r.mesh.find(3, 1)->nodeTags) {
    const V3 p = r.at(t);
    const double rad = std::hypot(p[0], p[1]);
    EXPECT_GT(rad, 1.0);
    EXPECT_LT(rad, 2.0);
  }
}

TEST(TransfiniteVolume, MixedRecombinationIsAnError) {
  geo::Model m = block(kUnitCube, {3, 3, 3}, true);
  m.tables().mesh.setRecombine(m, 2, 3, false);
  EXPECT_THROW(meshModel(m, 3), ScriptError);
}

TEST(TransfiniteVolume, WrongCornersAreAnError) {
  geo::Model m = block(kUnitCube, {3, 3, 3}, true);
  m.tables().mesh.setTransfiniteVolume(m, 1, {1, 2, 3, 4, 5, 6, 8, 7});
  try {
    meshModel(m, 3);
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("transfinite volume 1"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// A 5-surface block: the unit right prism over the triangle (0,0) (1,0) (0,1),
// degenerate along the edge of point 1 (corners 1..6 given), recombined sides and caps:
// prisms in the first column, hexahedra elsewhere, exact volume 1/2.
TEST(TransfiniteVolume, PrismaticBlock) {
  geo::Model m;
  const std::vector<geo::Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                      {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  for (int i = 0; i < 6; ++i) m.addPoint(i + 1, pts[i], 1.);
  const int ends[9][2] = {{1, 2}, {2, 3}, {3, 1}, {4, 5}, {5, 6}, {6, 4}, {1, 4}, {2, 5}, {3, 6}};
  for (int c = 0; c < 9; ++c) m.addCurve(c + 1, geo::CurveType::Line, {ends[c][0], ends[c][1]});
  const std::vector<std::vector<int>> loops = {
      {1, 2, 3}, {4, 5, 6}, {1, 8, -4, -7}, {2, 9, -5, -8}, {3, 7, -6, -9}};
  for (int s = 0; s < 5; ++s) {
    m.addCurveLoop(s + 1, loops[s]);
    m.addPlaneSurface(s + 1, {s + 1});
    m.tables().mesh.setTransfiniteSurface(m, s + 1, "Left",
                                          s == 0   ? std::vector<int>{1, 2, 3}
                                          : s == 1 ? std::vector<int>{4, 5, 6}
                                                   : std::vector<int>{});
    m.tables().mesh.setRecombine(m, 2, s + 1, true);
  }
  m.tables().mesh.setTransfiniteCurve(m, {1, 2, 3, 4, 5, 6}, 3, 1, 1.);
  m.tables().mesh.setTransfiniteCurve(m, {7, 8, 9}, 4, 1, 1.);
  m.addSurfaceLoop(1, {1, 2, 3, 4, 5});
  m.addVolume(1, {1});
  m.tables().mesh.setTransfiniteVolume(m, 1, {1, 2, 3, 4, 5, 6});
  Meshed r = meshModel(m, 3);
  const mesh::ElementBlock* p = r.block(3, 1, 6);
  const mesh::ElementBlock* h = r.block(3, 1, 5);
  ASSERT_NE(p, nullptr);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(p->size(), 2u * 3u);
  EXPECT_EQ(h->size(), 2u * 3u);
  double volume = 0;
  for (size_t e = 0; e < h->size(); ++e) volume += hexVolume(r, &h->nodes[8 * e]);
  for (size_t e = 0; e < p->size(); ++e) {
    const mesh::Tag* v = &p->nodes[6 * e];
    const mesh::Tag t[3][4] = {
        {v[0], v[1], v[2], v[3]}, {v[1], v[2], v[3], v[4]}, {v[2], v[3], v[4], v[5]}};
    for (const auto& q : t) {
      EXPECT_GT(tetVolume(r, q), 0);
      volume += tetVolume(r, q);
    }
  }
  EXPECT_NEAR(volume, 0.5, 1e-12);
}

}  // namespace
