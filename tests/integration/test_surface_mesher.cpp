// Tests of 2D meshing of plane surfaces from the model: the mesh conforms to the 1D
// mesh of the boundary, covers exactly the surface's area (holes removed), is oriented
// like the outer curve loop (as Gmsh orients it), and has about area / (sqrt(3)/4 h^2) triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/surface_mesher.h"

using namespace geovm;

namespace {
// A 2 x 1 rectangle (size 0.1) with a square hole of side 0.5 (size 0.05), in z = 0.
void plateWithHole(geo::Model& m) {
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {2, 0, 0}, 0.1);
  m.addPoint(3, {2, 1, 0}, 0.1);
  m.addPoint(4, {0, 1, 0}, 0.1);
  m.addPoint(5, {0.5, 0.25, 0}, 0.05);
  m.addPoint(6, {1.0, 0.25, 0}, 0.05);
  m.addPoint(7, {1.0, 0.75, 0}, 0.05);
  m.addPoint(8, {0.5, 0.75, 0}, 0.05);
  for (int i = 0; i < 4; ++i) {
    m.addCurve(i + 1, geo::CurveType::Line, {i + 1, (i + 1) % 4 + 1});
    m.addCurve(i + 5, geo::CurveType::Line, {i + 5, (i + 1) % 4 + 5});
  }
  m.addCurveLoop(1, {1, 2, 3, 4});
  m.addCurveLoop(2, {5, 6, 7, 8});
  m.addPlaneSurface(1, {1, 2});
}

struct Mesh2D {
  mesh::Mesh mesh;
  std::map<mesh::Tag, std::array<double, 3>> xyz;
  const mesh::ElementBlock* tris = nullptr;
};

Mesh2D meshIt(int algorithm) {
  Log log;
  log.setVerbosity(0);
  geo::Model model;
  plateWithHole(model);
  Mesh2D r;
  mesh::syncEntities(model, model.tables(), r.mesh);
  mesh::meshCurves(model, model.attributes(), r.mesh, mesh::CurveMeshSettings(), log);
  mesh::SurfaceMeshSettings s;
  s.algorithm = algorithm;
  mesh::meshSurfaces(model, model.attributes(), r.mesh, s, log);
  for (const auto& e : r.mesh.entities())
    for (size_t i = 0; i < e.nodeTags.size(); ++i)
      r.xyz[e.nodeTags[i]] = {e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
  r.tris = &r.mesh.find(2, 1)->blocks.at(0);
  return r;
}

void checkConformingAndArea(const Mesh2D& m) {
  std::map<std::pair<mesh::Tag, mesh::Tag>, int> edges;
  double area = 0;
  for (size_t t = 0; t < m.tris->size(); ++t) {
    const mesh::Tag* n = &m.tris->nodes[3 * t];
    auto a = m.xyz.at(n[0]), b = m.xyz.at(n[1]), c = m.xyz.at(n[2]);
    double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(z, 0) << "triangle " << t << " is not oriented like the outer loop (+z)";
    area += 0.5 * z;
    for (int k = 0; k < 3; ++k) {
      mesh::Tag p = n[k], q = n[(k + 1) % 3];
      edges[{std::min(p, q), std::max(p, q)}]++;
    }
  }
  EXPECT_NEAR(area, 2.0 - 0.25, 1e-12);
  // Boundary edges: exactly the 1D mesh's; every other edge is shared by two triangles.
  std::map<std::pair<mesh::Tag, mesh::Tag>, int> boundary;
  for (int c = 1; c <= 8; ++c) {
    const auto& b = m.mesh.find(1, c)->blocks.at(0);
    for (size_t i = 0; i < b.size(); ++i)
      boundary[{std::min(b.nodes[2 * i], b.nodes[2 * i + 1]),
                std::max(b.nodes[2 * i], b.nodes[2 * i + 1])}] = 1;
  }
  for (const auto& [e, n] : edges) EXPECT_EQ(n, boundary.count(e) ? 1 : 2);
  for (const auto& [e, n] : boundary)
    EXPECT_EQ(edges.count(e), 1u) << "boundary edge not in the mesh";
}
}  // namespace

TEST(SurfaceMesher, FrontalPlateWithHole) {
  Mesh2D m = meshIt(6);
  checkConformingAndArea(m);
  // Sizes go from 0.1 outside to 0.05 at the hole: between the two uniform counts.
  double lo = 1.75 / (std::sqrt(3.0) / 4 * 0.1 * 0.1),
         hi = 1.75 / (std::sqrt(3.0) / 4 * 0.05 * 0.05);
  EXPECT_GT(double(m.tris->size()), lo);
  EXPECT_LT(double(m.tris->size()), hi);
}

TEST(SurfaceMesher, DelaunayPlateWithHole) {
  Mesh2D m = meshIt(5);
  checkConformingAndArea(m);
}

TEST(SurfaceMesher, ClockwiseLoopGivesReversedTriangles) {
  Log log;
  log.setVerbosity(0);
  geo::Model model;
  plateWithHole(model);
  model.addCurveLoop(3, {-4, -3, -2, -1});
  model.addPlaneSurface(2, {3});
  mesh::Mesh mesh;
  mesh::syncEntities(model, model.tables(), mesh);
  mesh::meshCurves(model, model.attributes(), mesh, mesh::CurveMeshSettings(), log);
  mesh::meshSurfaces(model, model.attributes(), mesh, mesh::SurfaceMeshSettings(), log);
  std::map<mesh::Tag, std::array<double, 3>> xyz;
  for (const auto& e : mesh.entities())
    for (size_t i = 0; i < e.nodeTags.size(); ++i)
      xyz[e.nodeTags[i]] = {e.xyz[3 * i], e.xyz[3 * i + 1], 0};
  const auto& b = mesh.find(2, 2)->blocks.at(0);
  ASSERT_GT(b.size(), 100u);
  for (size_t t = 0; t < b.size(); ++t) {
    auto a = xyz.at(b.nodes[3 * t]), p = xyz.at(b.nodes[3 * t + 1]), c = xyz.at(b.nodes[3 * t + 2]);
    EXPECT_LT((p[0] - a[0]) * (c[1] - a[1]) - (p[1] - a[1]) * (c[0] - a[0]), 0);
  }
}
