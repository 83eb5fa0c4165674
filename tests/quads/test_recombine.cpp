// Recombination, full-quad meshes, refinement and second order on meshes made from the
// model: counts, conformity (every interior edge shared by two elements, boundary edges
// the 1D mesh), orientation kept from the triangles, total area, nodes snapped to curves.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/element_types.h"
#include "mesh/high_order.h"
#include "mesh/quad/recombine.h"
#include "mesh/quality.h"
#include "mesh/surface_mesher.h"
#include "mesh/surface_parts.h"

using namespace geovm;

namespace {

using Xyz = std::map<mesh::Tag, std::array<double, 3>>;

void square(geo::Model& m, double lc) {
  m.addPoint(1, {0, 0, 0}, lc);
  m.addPoint(2, {1, 0, 0}, lc);
  m.addPoint(3, {1, 1, 0}, lc);
  m.addPoint(4, {0, 1, 0}, lc / 3);
  for (int i = 0; i < 4; ++i) m.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % 4 + 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
}

void disk(geo::Model& m, double r, double lc) {
  m.addPoint(1, {0, 0, 0}, lc);
  m.addPoint(2, {r, 0, 0}, lc);
  m.addPoint(3, {0, r, 0}, lc);
  m.addPoint(4, {-r, 0, 0}, lc);
  m.addPoint(5, {0, -r, 0}, lc);
  for (int i = 0; i < 4; ++i) m.addCircleArc(i + 1, i + 2, 1, (i + 1) % 4 + 2);
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addPlaneSurface(1, {1});
}

struct Job {
  geo::Model model;
  mesh::Mesh mesh;
  Log log;
  Job() { log.setVerbosity(0); }
  void mesh2D(const mesh::SurfaceMeshSettings& s, bool recombine, double angle = 45) {
    if (recombine) model.tables().mesh.setRecombine(model, 2, 1, true, angle);
    mesh::CurveMeshSettings ms;
    ms.recombinationAlgorithm = s.recombinationAlgorithm;
    mesh::syncEntities(model, model.tables(), mesh);
    mesh::meshCurves(model, model.attributes(), mesh, ms, log);
    mesh::meshSurfaces(model, model.attributes(), mesh, s, log);
  }
  Xyz xyz() const {
    Xyz r;
    for (const auto& e : mesh.entities())
      for (size_t i = 0; i < e.nodeTags.size(); ++i)
        r[e.nodeTags[i]] = {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
    return r;
  }
  size_t count(int dim, int type) const {
    size_t n = 0;
    for (const auto& e : mesh.entities())
      for (const auto& b : e.blocks)
        if (e.dim == dim && b.type == type) n += b.size();
    return n;
  }
};

// Checks the surface mesh of entity (2, 1) (first-order triangles and quadrangles):
// conforming, boundary edges = the curves' lines, every element turning like `sign`
// (+1 counter-clockwise seen from +z) at every corner; returns the total area.
double checkSurface(const Job& r, int sign) {
  const Xyz x = r.xyz();
  std::map<std::pair<mesh::Tag, mesh::Tag>, int> edges;
  double area = 0;
  for (const auto& b : r.mesh.find(2, 1)->blocks) {
    const size_t m = b.type == 2 ? 3 : 4;
    EXPECT_TRUE(b.type == 2 || b.type == 3);
    for (size_t i = 0; i < b.size(); ++i) {
      const mesh::Tag* v = &b.nodes[m * i];
      for (size_t k = 0; k < m; ++k) {
        auto p = x.at(v[k]), q = x.at(v[(k + 1) % m]), o = x.at(v[(k + m - 1) % m]);
        double turn = (q[0] - p[0]) * (o[1] - p[1]) - (q[1] - p[1]) * (o[0] - p[0]);
        EXPECT_GT(turn * sign, 0) << "element " << b.tags[i] << " corner " << k;
        area += 0.5 * (p[0] * q[1] - q[0] * p[1]) * sign;
        edges[{std::min(v[k], v[(k + 1) % m]), std::max(v[k], v[(k + 1) % m])}]++;
      }
    }
  }
  std::map<std::pair<mesh::Tag, mesh::Tag>, int> boundary;
  for (int c = 1; c <= 4; ++c)
    for (const auto& b : r.mesh.find(1, c)->blocks)
      for (size_t i = 0; i < b.size(); ++i) {
        mesh::Tag a = b.nodes[size_t(b.nodesPerElement()) * i],
                  d = b.nodes[size_t(b.nodesPerElement()) * i + 1];
        boundary[{std::min(a, d), std::max(a, d)}]++;
      }
  for (const auto& [e, n] : edges) EXPECT_EQ(n, boundary.count(e) ? 1 : 2);
  for (const auto& [e, n] : boundary) EXPECT_EQ(edges.count(e), 1u);
  return area;
}

int triangleSign(double lc) {
  Job r;
  square(r.model, lc);
  r.mesh2D({}, false);
  const Xyz x = r.xyz();
  const auto& b = r.mesh.find(2, 1)->blocks.at(0);
  auto a = x.at(b.nodes[0]), p = x.at(b.nodes[1]), c = x.at(b.nodes[2]);
  return (p[0] - a[0]) * (c[1] - a[1]) - (p[1] - a[1]) * (c[0] - a[0]) > 0 ? 1 : -1;
}

}  // namespace

TEST(Recombine, BlossomMakesQuadrangles) {
  const int sign = triangleSign(0.1);
  Job r;
  square(r.model, 0.1);
  r.mesh2D({}, true);
  const size_t quads = r.count(2, 3), tris = r.count(2, 2);
  EXPECT_GT(quads, 100u);
  EXPECT_EQ(tris, 0u);               // a perfect matching: all quadrangles, as Gmsh on this square
  EXPECT_EQ(r.count(1, 1) % 2, 0u);  // the curves were given an even number of lines
  EXPECT_NEAR(checkSurface(r, sign), 1.0, 1e-12);
}

TEST(Recombine, SimpleKeepsTriangles) {
  Job r;
  square(r.model, 0.1);
  mesh::SurfaceMeshSettings s;
  s.recombinationAlgorithm = 0;
  r.mesh2D(s, true);
  EXPECT_GT(r.count(2, 3), 20u);
  EXPECT_GT(r.count(2, 2), 0u);
  EXPECT_NEAR(checkSurface(r, triangleSign(0.1)), 1.0, 1e-12);
}

TEST(Recombine, SimpleHonoursTheAngle) {
  // Only quadrangles whose corners are within `angle` of 90 degrees: none at 1 degree
  // on a frontal mesh, more at 80 than at 30.
  std::map<double, size_t> quads;
  for (double angle : {1.0, 30.0, 80.0}) {
    Job r;
    square(r.model, 0.1);
    mesh::SurfaceMeshSettings s;
    s.recombinationAlgorithm = 0;
    r.mesh2D(s, true, angle);
    quads[angle] = r.count(2, 3);
  }
  EXPECT_EQ(quads[1.0], 0u);
  EXPECT_GT(quads[30.0], 0u);
  EXPECT_GT(quads[80.0], quads[30.0]);
}

TEST(Recombine, RecombineAllWithoutAttribute) {
  Job r;
  square(r.model, 0.2);
  mesh::SurfaceMeshSettings s;
  s.recombineAll = true;
  r.mesh2D(s, false);
  EXPECT_GT(r.count(2, 3), 10u);
}

TEST(Recombine, FullQuadAlgorithmsGiveOnlyQuadrangles) {
  for (int algo : {2, 3}) {
    Job r;
    square(r.model, 0.1);
    mesh::SurfaceMeshSettings s;
    s.recombinationAlgorithm = algo;
    r.mesh2D(s, true);
    EXPECT_EQ(r.count(2, 2), 0u) << "algorithm " << algo;
    EXPECT_GT(r.count(2, 3), 50u);
    EXPECT_NEAR(checkSurface(r, triangleSign(0.1)), 1.0, 1e-12) << "algorithm " << algo;
    // Every quadrangle is valid.
    mesh::QualityReport q = mesh::meshQuality(r.mesh, 2);
    EXPECT_GT(q.sicn.min, 0.0);
  }
}

TEST(RefineMesh, SplitsEveryElement) {
  Job r;
  square(r.model, 0.2);
  r.mesh2D({}, false);
  const size_t tris = r.count(2, 2), lines = r.count(1, 1), nodes = r.mesh.numNodes();
  mesh::refineMesh(&r.model, &r.model.attributes(), r.mesh, false, false, r.log);
  EXPECT_EQ(r.count(2, 2), 4 * tris);
  EXPECT_EQ(r.count(1, 1), 2 * lines);
  // New nodes: one per edge (E = (3 T + B) / 2).
  EXPECT_EQ(r.mesh.numNodes(), nodes + (3 * tris + lines) / 2);
  EXPECT_NEAR(checkSurface(r, triangleSign(0.2)), 1.0, 1e-12);
  EXPECT_EQ(r.mesh.maxElementTag(), r.mesh.numElements());  // renumbered densely
}

TEST(RefineMesh, SubdivisionIntoQuadrangles) {
  Job r;
  square(r.model, 0.2);
  r.mesh2D({}, true);
  const size_t tris = r.count(2, 2), quads = r.count(2, 3), lines = r.count(1, 1);
  mesh::refineMesh(&r.model, &r.model.attributes(), r.mesh, true, false, r.log);
  EXPECT_EQ(r.count(2, 2), 0u);
  EXPECT_EQ(r.count(2, 3), 3 * tris + 4 * quads);
  EXPECT_EQ(r.count(1, 1), 2 * lines);
  EXPECT_NEAR(checkSurface(r, triangleSign(0.2)), 1.0, 1e-12);
}

TEST(Order, SecondOrderNodesOnTheCircle) {
  const double radius = 2.0;
  Job r;
  disk(r.model, radius, 0.4);
  r.mesh2D({}, false);
  const size_t tris = r.count(2, 2);
  mesh::setOrder(&r.model, &r.model.attributes(), r.mesh, {2, false, false}, r.log);
  EXPECT_EQ(r.count(2, 9), tris);
  EXPECT_EQ(r.count(2, 2), 0u);
  const Xyz x = r.xyz();
  size_t checked = 0;
  for (int c = 1; c <= 4; ++c)
    for (const auto& b : r.mesh.find(1, c)->blocks) {
      ASSERT_EQ(b.type, 8);
      for (size_t i = 0; i < b.size(); ++i) {
        auto p = x.at(b.nodes[3 * i + 2]);
        EXPECT_NEAR(std::hypot(p[0], p[1]), radius, 1e-12);
        ++checked;
      }
    }
  EXPECT_GT(checked, 20u);
  // Triangles on the boundary use the curves' mid nodes (conforming second order mesh).
  std::set<mesh::Tag> lineMids;
  for (int c = 1; c <= 4; ++c)
    for (const auto& b : r.mesh.find(1, c)->blocks)
      for (size_t i = 0; i < b.size(); ++i) lineMids.insert(b.nodes[3 * i + 2]);
  size_t used = 0;
  for (const auto& b : r.mesh.find(2, 1)->blocks)
    for (size_t i = 0; i < b.size(); ++i)
      for (int k = 3; k < 6; ++k) used += lineMids.count(b.nodes[6 * i + size_t(k)]);
  EXPECT_EQ(used, lineMids.size());
  // Back to first order: the mid nodes go away.
  const size_t nodes2 = r.mesh.numNodes();
  mesh::setOrder(&r.model, &r.model.attributes(), r.mesh, {1, false, false}, r.log);
  EXPECT_EQ(r.count(2, 2), tris);
  EXPECT_LT(r.mesh.numNodes(), nodes2);
}

TEST(Order, LinearAndIncomplete) {
  Job r;
  disk(r.model, 1.0, 0.3);
  r.mesh2D({}, true);
  mesh::setOrder(&r.model, &r.model.attributes(), r.mesh, {2, true, true}, r.log);
  EXPECT_GT(r.count(2, 16), 0u);  // 8-node quadrangles
  EXPECT_EQ(r.count(2, 10), 0u);
  const Xyz x = r.xyz();
  for (const auto& b : r.mesh.find(1, 1)->blocks)
    for (size_t i = 0; i < b.size(); ++i) {
      auto p = x.at(b.nodes[3 * i + 2]), a = x.at(b.nodes[3 * i]), c = x.at(b.nodes[3 * i + 1]);
      EXPECT_NEAR(p[0], 0.5 * (a[0] + c[0]), 1e-15);  // straight: the chord's midpoint
      EXPECT_LT(std::hypot(p[0], p[1]), 1.0 - 1e-6);
    }
  EXPECT_THROW(mesh::setOrder(&r.model, &r.model.attributes(), r.mesh, {3, false, false}, r.log),
               ScriptError);
}

TEST(Order, VolumeElementsShareEdgeAndFaceNodes) {
  // A unit cube (hexahedron) and a prism on its face x = 1, straight-sided (no model):
  // 10 corners + 17 edges + 8 quadrangular faces + the hexahedron's centre = 36 nodes,
  // as Gmsh makes them.
  mesh::Mesh m;
  mesh::MeshEntity& v = m.entity(3, 1);
  const double p[10][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1},
                           {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {2, 0, 0}, {2, 0, 1}};
  for (int i = 0; i < 10; ++i) v.addNode(mesh::Tag(i + 1), p[i][0], p[i][1], p[i][2]);
  v.block(5) = {5, {1}, {1, 2, 3, 4, 5, 6, 7, 8}};
  v.block(6) = {6, {2}, {2, 9, 3, 6, 10, 7}};
  Log log;
  log.setVerbosity(0);
  mesh::setOrder(nullptr, nullptr, m, {2, false, false}, log);
  EXPECT_EQ(m.numNodes(), 36u);
  const auto& hex = v.blocks[0];
  ASSERT_EQ(hex.type, 12);
  ASSERT_EQ(hex.nodes.size(), 27u);
  std::map<mesh::Tag, std::array<double, 3>> x;
  for (size_t i = 0; i < v.nodeTags.size(); ++i)
    x[v.nodeTags[i]] = {v.xyz[3 * i], v.xyz[3 * i + 1], v.xyz[3 * i + 2]};
  auto at = [&](size_t k) { return x.at(hex.nodes[k]); };
  EXPECT_EQ(at(8), (std::array<double, 3>{0.5, 0, 0}));     // edge 0-1
  EXPECT_EQ(at(9), (std::array<double, 3>{0, 0.5, 0}));     // edge 0-3
  EXPECT_EQ(at(20), (std::array<double, 3>{0.5, 0.5, 0}));  // face 0-3-2-1
  EXPECT_EQ(at(26), (std::array<double, 3>{0.5, 0.5, 0.5}));
  const auto& prism = v.blocks[1];
  ASSERT_EQ(prism.type, 13);
  // The prism's face 0-3-5-2 is the hexahedron's face 1-2-6-5: one shared node.
  EXPECT_EQ(prism.nodes[16], hex.nodes[23]);
  mesh::setOrder(nullptr, nullptr, m, {2, true, false}, log);
  EXPECT_EQ(v.blocks[0].type, 17);
  EXPECT_EQ(v.blocks[1].type, 18);
  EXPECT_EQ(m.numNodes(), 27u);
}

TEST(Report, ProgressAndSummaryLines) {
  geo::Model k;  // a plane surface 12 and a 4-sided filling 13
  k.addPoint(1, {0, 0, 0}), k.addPoint(2, {1, 0, 0}), k.addPoint(3, {1, 1, 0});
  k.addPoint(4, {0, 1, 0.5});
  for (int i = 0; i < 4; ++i) k.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % 4 + 1});
  k.addCurve(5, geo::CurveType::Line, {3, 1});
  k.addCurveLoop(1, {1, 2, 5}), k.addCurveLoop(2, {1, 2, 3, 4});
  k.addPlaneSurface(12, {1});
  k.addSurfaceFilling(13, {2});
  const int s = 12;
  geo::SurfaceAttributes a;
  mesh::SurfaceMeshSettings settings;
  settings.algorithm = 5;
  EXPECT_EQ(mesh::surfaceProgress(k, s, a, settings, 2, 5),
            "[ 40%] Meshing surface 12 (Plane, Delaunay)");
  EXPECT_EQ(mesh::surfaceProgress(k, s, a, settings, 0, 1), "Meshing surface 12 (Plane, Delaunay)");
  EXPECT_EQ(mesh::surfaceProgress(k, 13, a, settings, 0, 1),
            "Meshing surface 13 (Surface, Delaunay)");
  // Gmsh's progress meter: gmsh 4.8.4 prints t1's 4 curves at 0, 30, 50 and 80%, t2's
  // 14 surfaces at 0 10 20 30 30 40 50 50 60 70 80 80 90 100%.
  const char* t1[] = {"[  0%] ", "[ 30%] ", "[ 50%] ", "[ 80%] "};
  for (size_t i = 0; i < 4; i++) EXPECT_EQ(mesh::progressPrefix(i, 4), t1[i]) << i;
  const int t2[] = {0, 10, 20, 30, 30, 40, 50, 50, 60, 70, 80, 80, 90, 100};
  for (size_t i = 0; i < 14; i++)
    EXPECT_EQ(mesh::progressPrefix(i, 14), fmt::format("[{:3d}%] ", t2[i])) << i;
  a.meshAlgorithm = 8;
  EXPECT_EQ(mesh::surfaceProgress(k, s, a, settings, 0, 1),
            "Meshing surface 12 (Plane, Frontal-Delaunay for Quads)");
  Job r;
  square(r.model, 0.2);
  r.mesh2D({}, true);
  const std::string line = mesh::meshReport(r.mesh, 2, 0.5);
  mesh::QualityReport q = mesh::meshQuality(r.mesh, 2);
  EXPECT_EQ(line.rfind(fmt::format("2D mesh: {} nodes", r.mesh.numNodes()), 0), 0u) << line;
  EXPECT_NE(line.find(fmt::format("{} quadrangles", r.count(2, 3))), std::string::npos) << line;
  EXPECT_NE(line.find(fmt::format("gamma min {:.4g} mean {:.4g}", q.gamma.min, q.gamma.mean())),
            std::string::npos)
      << line;
  EXPECT_NE(line.find("(Wall 0.5s)"), std::string::npos) << line;
  EXPECT_GT(q.gamma.min, 0.0);
  EXPECT_LE(q.gamma.mean(), 1.0);
}

TEST(Order, ProjectNearOnACurvedPatch) {
  // A 4-sided filling through a skew quadrilateral (a hyperbolic paraboloid patch).
  geo::Model m;
  m.addPoint(1, {0, 0, 0}, 1);
  m.addPoint(2, {1, 0, 0.3}, 1);
  m.addPoint(3, {1, 1, 0}, 1);
  m.addPoint(4, {0, 1, 0.4}, 1);
  for (int i = 0; i < 4; ++i) m.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % 4 + 1});
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addSurfaceFilling(1, {1});
  geo::SurfaceGeom g = m.surfaceGeom(1);
  const geo::Vec3 p = g.point(0.3, 0.6) + 1e-3 * g.normal(0.3, 0.6);
  EXPECT_EQ(m.surfaceForm(1), geo::SurfaceForm::Ruled);
  Eigen::Vector2d uv = mesh::projectNear(g, m.surfaceForm(1), p, {0.5, 0.5});
  EXPECT_NEAR(uv.x(), 0.3, 1e-9);
  EXPECT_NEAR(uv.y(), 0.6, 1e-9);
  Eigen::Vector2d full = g.project(p);
  EXPECT_NEAR(full.x(), uv.x(), 1e-9);
  EXPECT_NEAR(full.y(), uv.y(), 1e-9);
}

TEST(Recombine, TwoTrianglesMakeOneQuadrangle) {
  // Triangles (1, 2, 3) and (1, 3, 4) of the unit square, counter-clockwise.
  mesh::MeshEntity e;
  e.dim = 2;
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i) e.addNode(mesh::Tag(i + 1), p[i][0], p[i][1], p[i][2]);
  e.block(2) = {2, {7, 8}, {1, 2, 3, 1, 3, 4}};
  mesh::NodeCoords coords = [&](mesh::Tag t) { return &e.xyz[3 * (t - 1)]; };
  mesh::Tag next = 9;
  mesh::RecombineStats st = mesh::recombineTriangles(e, coords, nullptr, 1, 45, next);
  EXPECT_EQ(st.quads, 1u);
  EXPECT_EQ(st.triangles, 0u);
  EXPECT_EQ(st.internalEdges, 1u);
  // Gmsh's "closed" count: boundary nodes whose two boundary edges are on different
  // triangles (1 and 3 here; 2 and 4 have both on one triangle).
  EXPECT_EQ(st.boundaryEdges, 2u);
  EXPECT_EQ(mesh::blossomReport(st), "Blossom: 1 internal 2 closed");
  ASSERT_EQ(e.blocks.size(), 1u);
  EXPECT_EQ(e.blocks[0].type, 3);
  EXPECT_EQ(e.blocks[0].tags, std::vector<mesh::Tag>{7});  // the lowest old tag, reused
  EXPECT_EQ(next, 8u);
  EXPECT_EQ(e.blocks[0].nodes, (std::vector<mesh::Tag>{3, 4, 1, 2}));  // counter-clockwise
  // An embedded curve along the diagonal keeps the triangles.
  e.blocks = {{2, {7, 8}, {1, 2, 3, 1, 3, 4}}};
  st = mesh::recombineTriangles(
      e, coords, [](mesh::Tag a, mesh::Tag b) { return a + b == 4; }, 1, 45, next);
  EXPECT_EQ(st.quads, 0u);
  EXPECT_EQ(st.triangles, 2u);
}

TEST(Recombine, BadQuadranglesAreSplitAgain) {
  // A square (kept) and a dart (non-convex, eta 0: split along the diagonal that does not
  // fold, 6-8, into two counter-clockwise triangles; the second takes the next tag).
  mesh::MeshEntity e;
  e.dim = 2;
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},     {0, 1, 0},
                          {2, 0, 0}, {3, 0, 0}, {2.5, 0.3, 0}, {2.5, 1, 0}};
  for (int i = 0; i < 8; ++i) e.addNode(mesh::Tag(i + 1), p[i][0], p[i][1], p[i][2]);
  e.block(3) = {3, {10, 11}, {1, 2, 3, 4, 5, 6, 8, 7}};
  mesh::NodeCoords coords = [&](mesh::Tag t) { return &e.xyz[3 * (t - 1)]; };
  mesh::Tag next = 12;
  // Dart 5-6-8-7: the corner at 7 is reflex.
  EXPECT_EQ(mesh::splitBadQuads(e, coords, mesh::kMinQuadEta, next), 1u);
  EXPECT_EQ(next, 13u);
  const mesh::ElementBlock *quads = nullptr, *tris = nullptr;
  for (const auto& b : e.blocks) (b.type == 3 ? quads : tris) = &b;
  ASSERT_TRUE(quads && tris);
  EXPECT_EQ(quads->tags, std::vector<mesh::Tag>{10});
  EXPECT_EQ(tris->tags, (std::vector<mesh::Tag>{11, 12}));
  for (size_t i = 0; i < 2; ++i) {
    const double *a = coords(tris->nodes[3 * i]), *b = coords(tris->nodes[3 * i + 1]),
                 *c = coords(tris->nodes[3 * i + 2]);
    EXPECT_GT((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]), 0) << i;
  }
  // The diagonal is 6-7 (through the reflex corner), not 5-8 (which would fold).
  EXPECT_EQ(tris->nodes, (std::vector<mesh::Tag>{6, 8, 7, 7, 5, 6}));
  EXPECT_EQ(mesh::splitBadQuads(e, coords, mesh::kMinQuadEta, next), 0u);
}

namespace {

// A surface entity holding `own` nodes (tags from 1) and the coordinates of every node.
struct Patch {
  mesh::MeshEntity e;
  std::map<mesh::Tag, std::array<double, 3>> all;
  Patch(const std::vector<std::array<double, 3>>& p, size_t own) {
    e.dim = 2;
    for (size_t i = 0; i < p.size(); ++i) {
      all[i + 1] = p[i];
      if (i < own) e.addNode(mesh::Tag(i + 1), p[i][0], p[i][1], p[i][2]);
    }
  }
  // Own nodes from the entity (they move), the others from `all`.
  mesh::NodeCoords coords() {
    return [this](mesh::Tag t) -> const double* {
      for (size_t i = 0; i < e.nodeTags.size(); ++i)
        if (e.nodeTags[i] == t) return &e.xyz[3 * i];
      return all.at(t).data();
    };
  }
};

}  // namespace

TEST(RecombineTopology, TwoQuadrangleNodeIsRemoved) {
  // Node 1 (interior) is shared by quadrangles (1, 4, 5, 2) and (1, 2, 3, 4) only: they
  // become the quadrangle (4, 5, 2, 3) of the boundary nodes, turning the same way.
  Patch p({{1, 1, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 0}}, 1);
  p.e.block(3) = {3, {7, 8}, {1, 4, 5, 2, 1, 2, 3, 4}};
  EXPECT_EQ(mesh::removeTwoQuadNodes(p.e), 1u);
  EXPECT_TRUE(p.e.nodeTags.empty());
  ASSERT_EQ(p.e.blocks.size(), 1u);
  EXPECT_EQ(p.e.blocks[0].nodes, (std::vector<mesh::Tag>{4, 5, 2, 3}));
  EXPECT_EQ(p.e.blocks[0].tags, std::vector<mesh::Tag>{7});
  // A triangle at the node keeps it.
  Patch t({{1, 1, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 0}}, 1);
  t.e.block(3) = {3, {7, 8}, {1, 4, 5, 2, 1, 2, 3, 4}};
  t.e.block(2) = {2, {9}, {1, 5, 4}};
  EXPECT_EQ(mesh::removeTwoQuadNodes(t.e), 0u);
  EXPECT_EQ(t.e.nodeTags.size(), 1u);
}

TEST(RecombineTopology, DiamondIsCollapsed) {
  // Diamond (a, x, b, y) = (1, 3, 2, 4) between four quadrangles: a and b belong to three
  // quadrangles each; collapsing them at (0, 0) raises the worst neighbour's eta.
  Patch p({{-1, 0, 0},
           {1, 0, 0},
           {0, -1, 0},
           {0, 1, 0},
           {-2, 0, 0},
           {-1.5, 1.5, 0},
           {-1.5, -1.5, 0},
           {2, 0, 0},
           {1.5, 1.5, 0},
           {1.5, -1.5, 0}},
          4);
  const std::vector<mesh::Tag> quads = {1, 3, 2, 4, 1, 4, 6, 5, 1,  5,
                                        7, 3, 2, 8, 9, 4, 2, 3, 10, 8};
  p.e.block(3) = {3, {1, 2, 3, 4, 5}, quads};
  mesh::NodeCoords c = p.coords();
  auto worstEta = [&](const mesh::ElementBlock& b, size_t from) {
    double w = 1, xyz[12];
    for (size_t i = from; i < b.size(); ++i) {
      for (int k = 0; k < 4; ++k) std::copy_n(c(b.nodes[4 * i + size_t(k)]), 3, xyz + 3 * k);
      w = std::min(w, mesh::quadEta(xyz));
    }
    return w;
  };
  const double before = worstEta(p.e.blocks[0], 1);
  EXPECT_EQ(mesh::removeDiamonds(p.e, c, nullptr), 1u);
  ASSERT_EQ(p.e.blocks[0].size(), 4u);
  EXPECT_EQ(p.e.blocks[0].tags, (std::vector<mesh::Tag>{2, 3, 4, 5}));
  EXPECT_EQ(p.e.blocks[0].nodes,
            (std::vector<mesh::Tag>{1, 4, 6, 5, 1, 5, 7, 3, 1, 8, 9, 4, 1, 3, 10, 8}));
  EXPECT_EQ(p.e.nodeTags, (std::vector<mesh::Tag>{1, 3, 4}));  // node 2 merged into 1
  EXPECT_NEAR(c(1)[0], 0, 1e-15);
  EXPECT_GT(worstEta(p.e.blocks[0], 0), before);
}
