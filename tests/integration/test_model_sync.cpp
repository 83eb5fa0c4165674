// Tests of the geometry-to-mesh synchronisation and of 0D/1D meshing of a model:
// entity topology with Gmsh's signs, physical groups, and element counts and tags
// compared with what Gmsh 4.8.4 gives for the same script.
#include <gtest/gtest.h>

#include "geometry/model.h"
#include "mesh/curve_mesher.h"
#include "mesh/model_sync.h"

using namespace geovm;

namespace {
// The model of this script (Gmsh 4.8.4, `gmsh s3.geo -1 -save_all`, gives the counts
// checked below: 10, 22, 6 and 5 line elements, 44 nodes):
//   Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {0,1,0,0.05};
//   Line(1) = {1,2}; Circle(2) = {2,1,3}; Line(3) = {3,1};
//   Transfinite Curve{3} = 7 Using Progression 1.3;
//   Point(4) = {2,0,0};
//   l[] = Extrude{0,0,1}{ Point{4}; Layers{{2,3},{0.5,1}}; };
//   Physical Curve("all") = {1,2,3};
void buildModel(geo::Model& m, Log& log) {
  m.addPoint(1, {0, 0, 0}, 0.1);
  m.addPoint(2, {1, 0, 0}, 0.1);
  m.addPoint(3, {0, 1, 0}, 0.05);
  m.addCurve(1, geo::CurveType::Line, {1, 2});
  m.addCircleArc(2, 2, 1, 3);
  m.addCurve(3, geo::CurveType::Line, {3, 1});
  m.tables().mesh.setTransfiniteCurve(m, {3}, 7, 1, 1.3);
  m.addPoint(4, {2, 0, 0});
  geo::ExtrudeTransform t;
  t.translation = {0, 0, 1};
  geo::ExtrudeLayers layers;
  layers.enabled = true;
  layers.numElements = {2, 3};
  layers.heights = {0.5, 1};
  auto out = m.extrude({{0, 4}}, t, &layers, geo::GeoSettings(), log);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].dim, 1);
  EXPECT_EQ(out[1].tag, 4);
  int tag = m.tables().physicals.tagForName(1, "all");
  m.tables().physicals.set(1, tag, {1, 2, 3}, geo::PhysicalOp::Set, "all");
}

size_t lineElements(const mesh::Mesh& mesh, int tag) {
  const mesh::MeshEntity* e = mesh.find(1, tag);
  return e ? e->numElements() : 0;
}

// The model synchronised and meshed in 1D with the default options.
mesh::Mesh meshed1D(const geo::Model& model, Log& log) {
  mesh::Mesh mesh;
  mesh::syncEntities(model, model.tables(), mesh);
  mesh::meshCurves(model, model.attributes(), mesh, mesh::CurveMeshSettings(), log);
  return mesh;
}
}  // namespace

TEST(ModelSync, EntitiesAndPhysicals) {
  Log log;
  geo::Model model;
  buildModel(model, log);
  mesh::Mesh mesh;
  mesh::syncEntities(model, model.tables(), mesh);
  EXPECT_EQ(mesh.numEntities(0), 5);
  EXPECT_EQ(mesh.numEntities(1), 4);
  EXPECT_EQ(mesh.find(1, 2)->boundary, (std::vector<int>{2, -3}));
  auto groups = mesh.physicalGroups();
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].name, "all");
  EXPECT_EQ(groups[0].entities, (std::vector<int>{1, 2, 3}));
  const auto& box = mesh.find(1, 2)->box;  // quarter circle from (1,0) to (0,1)
  EXPECT_NEAR(box.min[0], 0, 1e-12);
  EXPECT_NEAR(box.max[0], 1, 1e-12);
  EXPECT_NEAR(box.max[1], 1, 1e-12);
}

TEST(ModelSync, CurveMeshMatchesGmsh) {
  Log log;
  geo::Model model;
  buildModel(model, log);
  mesh::Mesh mesh = meshed1D(model, log);
  EXPECT_EQ(lineElements(mesh, 1), 10u);
  EXPECT_EQ(lineElements(mesh, 2), 22u);
  EXPECT_EQ(lineElements(mesh, 3), 6u);
  EXPECT_EQ(lineElements(mesh, 4), 5u);
  EXPECT_EQ(mesh.numNodes(), 44u);
  EXPECT_EQ(mesh.numElements(), 48u);  // 5 point elements + 43 lines
  // Points come first (nodes 1..5, elements 1..5), then curve 1's nodes.
  EXPECT_EQ(mesh.find(0, 4)->nodeTags.at(0), 4u);
  EXPECT_EQ(mesh.find(1, 1)->nodeTags.at(0), 6u);
  EXPECT_EQ(mesh.find(1, 1)->blocks.at(0).tags.at(0), 6u);
  // The layered extrusion: nodes at heights 0.25, 0.5, 2/3, 5/6 of the unit segment.
  const auto& e4 = *mesh.find(1, 4);
  ASSERT_EQ(e4.numNodes(), 4u);
  EXPECT_NEAR(e4.xyz[2], 0.25, 1e-12);
  EXPECT_NEAR(e4.xyz[5], 0.5, 1e-12);
  EXPECT_NEAR(e4.xyz[8], 2.0 / 3.0, 1e-12);
}

TEST(ModelSync, SizeFactorScalesCounts) {
  Log log;
  geo::Model model;
  buildModel(model, log);
  mesh::Mesh mesh;
  mesh::syncEntities(model, model.tables(), mesh);
  mesh::CurveMeshSettings s;
  s.sizeFactor = 0.5;
  mesh::meshCurves(model, model.attributes(), mesh, s, log);
  EXPECT_EQ(lineElements(mesh, 1), 20u);
  EXPECT_EQ(lineElements(mesh, 3), 6u) << "transfinite curves ignore the size";
}

namespace {
// Total length of the line elements of curve `tag`.
double curveMeshLength(const mesh::Mesh& mesh, int tag) {
  auto node = [&](mesh::Tag n) {
    for (const auto& e : mesh.entities())
      for (std::size_t i = 0; i < e.nodeTags.size(); i++)
        if (e.nodeTags[i] == n) return geo::Vec3(e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]);
    return geo::Vec3(1e300, 0, 0);
  };
  const auto& nodes = mesh.find(1, tag)->blocks.at(0).nodes;
  double len = 0;
  for (std::size_t i = 0; i + 1 < nodes.size(); i += 2)
    len += (node(nodes[i + 1]) - node(nodes[i])).norm();
  return len;
}
}  // namespace

// benchmarks/1d/periodic_bspline.geo: BSpline(1) = {3,2,1,4,5,3} is closed, so Gmsh
// 4.8.4 puts point 3's node at the curve's start, (1.116667, 0.166667), and its -1 mesh
// has 24 lines (23 nodes inside) of total length 2.32332 (it was 2.44432 with the node left on
// point 3).
TEST(ModelSync, ClosedBSplineStartsOnTheCurve) {
  Log log;
  geo::Model m;
  m.addPoint(1, {0.2, 0.6, 0}, 0.1);
  m.addPoint(2, {1.2, 0.6, 0}, 0.1);
  m.addPoint(3, {1.2, 0.1, 0}, 0.1);
  m.addPoint(4, {0.3, 0.1, 0}, 0.1);
  m.addPoint(5, {0.7, 0, 0}, 0.1);
  m.addCurve(1, geo::CurveType::BSpline, {3, 2, 1, 4, 5, 3});
  mesh::Mesh mesh = meshed1D(m, log);
  const auto& p3 = *mesh.find(0, 3);
  EXPECT_NEAR(p3.xyz[0], 6.7 / 6, 1e-12);
  EXPECT_NEAR(p3.xyz[1], 1. / 6, 1e-12);
  EXPECT_EQ(lineElements(mesh, 1), 24u);
  EXPECT_NEAR(curveMeshLength(mesh, 1), 2.32332, 1e-4);
}

// tutorials/t12.geo's curves: Compound Curve{2,3,4} and Compound Curve{6,7,8}. Gmsh
// 4.8.4 (-1 -save_all) keeps the curves' meshes (1, 3, 9 and 11, 1, 1 lines) and adds
// discrete curves 100002 (points 2 -> 3, 12 lines) and 100006 (1 -> 4, 11 lines).
TEST(ModelSync, CompoundCurvesAreMeshedAsOne) {
  Log log;
  geo::Model m;
  const double lc = 0.1;
  m.addPoint(1, {0, 0, 0}, lc);
  m.addPoint(2, {1, 0, 0}, lc);
  m.addPoint(3, {1, 1, 0.5}, lc);
  m.addPoint(4, {0, 1, 0.4}, lc);
  m.addPoint(6, {0, 0.01, 0.01}, lc);
  m.addPoint(7, {0, 0.02, 0.02}, lc);
  m.addPoint(8, {1, 0.05, 0.02}, lc);
  m.addPoint(9, {1, 0.32, 0.02}, lc);
  const int lines[][3] = {{2, 2, 8}, {3, 8, 9}, {4, 9, 3}, {6, 4, 7}, {7, 7, 6}, {8, 6, 1}};
  for (const auto& l : lines) m.addCurve(l[0], geo::CurveType::Line, {l[1], l[2]});
  m.tables().mesh.addCompound(1, {2, 3, 4});
  m.tables().mesh.addCompound(1, {6, 7, 8});
  mesh::Mesh mesh = meshed1D(m, log);
  EXPECT_EQ(lineElements(mesh, 2), 1u);
  EXPECT_EQ(lineElements(mesh, 3), 3u);
  EXPECT_EQ(lineElements(mesh, 4), 9u);
  EXPECT_EQ(lineElements(mesh, 6), 11u);
  ASSERT_NE(mesh.find(1, 100002), nullptr);
  ASSERT_NE(mesh.find(1, 100006), nullptr);
  EXPECT_EQ(lineElements(mesh, 100002), 12u);
  EXPECT_EQ(lineElements(mesh, 100006), 11u);
  EXPECT_EQ(mesh.find(1, 100002)->boundary, (std::vector<int>{2, -3}));
  EXPECT_EQ(mesh.find(1, 100006)->boundary, (std::vector<int>{1, -4}));
  // the compound's nodes run along its curves, its lines cut the corners at points 8, 9
  const double sum = curveMeshLength(mesh, 2) + curveMeshLength(mesh, 3) + curveMeshLength(mesh, 4);
  EXPECT_LT(curveMeshLength(mesh, 100002), sum);
  EXPECT_GT(curveMeshLength(mesh, 100002), 0.99 * sum);
}
