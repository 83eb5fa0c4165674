// Tests of the mesh operations: Coherence Mesh, renumbering, TransformMesh, ReverseMesh
// and Delete Mesh, on small meshes with known answers.
#include <gtest/gtest.h>

#include "mesh/box_mesh.h"
#include "mesh/mesh_ops.h"

namespace geovm::mesh {
namespace {

// Two triangles on two surfaces sharing an edge, with the shared nodes duplicated.
Mesh twoTriangles() {
  Mesh m;
  MeshEntity& a = m.entity(2, 1);
  a.addNode(1, 0, 0, 0);
  a.addNode(2, 1, 0, 0);
  a.addNode(3, 0, 1, 0);
  a.block(2).tags = {1};
  a.block(2).nodes = {1, 2, 3};
  MeshEntity& b = m.entity(2, 2);
  b.addNode(4, 1, 0, 1e-12);
  b.addNode(5, 1, 1, 0);
  b.addNode(6, 0, 1 + 1e-12, 0);
  b.block(2).tags = {2};
  b.block(2).nodes = {4, 5, 6};
  return m;
}

TEST(MeshOps, CoherenceMergesNodesWithinTolerance) {
  Mesh m = twoTriangles();
  EXPECT_EQ(coherenceMesh(m, 1e-9), 2u);
  EXPECT_EQ(m.numNodes(), 4u);
  EXPECT_EQ(m.find(2, 2)->block(2).nodes, (std::vector<Tag>{2, 5, 3}));
  EXPECT_EQ(coherenceMesh(m, 1e-9), 0u);
  Mesh far = twoTriangles();
  EXPECT_EQ(coherenceMesh(far, 1e-14), 0u);
}

TEST(MeshOps, CoherenceIsFastOnLargeMeshes) {
  // 40^3 hexahedra with every node duplicated on a second entity: all merged
  Mesh m = test::boxHexMesh(40);
  MeshEntity copy = *m.find(3, 1);
  Tag off = m.maxNodeTag();
  for (Tag& t : copy.nodeTags) t += off;
  for (Tag& t : copy.blocks[0].nodes) t += off;
  copy.tag = 2;
  m.entity(3, 2) = copy;
  m.find(3, 2)->tag = 2;
  EXPECT_EQ(coherenceMesh(m, 1e-10), 41u * 41u * 41u);
  EXPECT_EQ(m.numNodes(), 41u * 41u * 41u);
}

TEST(MeshOps, RenumberMakesTagsDense) {
  Mesh m = twoTriangles();
  coherenceMesh(m, 1e-9);
  renumberNodes(m);
  EXPECT_EQ(m.maxNodeTag(), 4u);
  EXPECT_EQ(m.find(2, 2)->block(2).nodes, (std::vector<Tag>{2, 4, 3}));
  m.find(2, 1)->block(2).tags = {7};
  m.find(2, 2)->block(2).tags = {9};
  renumberElements(m, 5);
  EXPECT_EQ(m.find(2, 2)->block(2).tags, (std::vector<Tag>{6}));
}

TEST(MeshOps, TransformMovesTheEntityAndItsElementNodes) {
  Mesh m = twoTriangles();
  // translate surface 2 by (0, 0, 3): its own nodes move
  std::array<double, 16> t = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 3, 0, 0, 0, 1};
  transformMesh(m, t, {{2, 2}});
  EXPECT_DOUBLE_EQ(m.find(2, 2)->xyz[2], 3 + 1e-12);
  EXPECT_DOUBLE_EQ(m.find(2, 1)->xyz[2], 0);
  EXPECT_DOUBLE_EQ(m.find(2, 2)->box.max[2], 3 + 1e-12);
  std::array<double, 16> s = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  transformMesh(m, s);
  EXPECT_DOUBLE_EQ(m.find(2, 1)->xyz[3], 2);
  EXPECT_THROW(transformMesh(m, s, {{3, 1}}), ScriptError);
}

TEST(MeshOps, ReverseFlipsOrientation) {
  Mesh m = test::boxHexMesh(1);
  reverseMesh(m, {{2, 1}});
  EXPECT_EQ(m.find(2, 1)->block(3).nodes, (std::vector<Tag>{1, 3, 4, 2}));
  EXPECT_EQ(m.find(2, 2)->block(3).nodes, (std::vector<Tag>{5, 6, 8, 7}));
  reverseMesh(m, {{3, 1}});
  EXPECT_EQ(m.find(3, 1)->block(5).nodes, (std::vector<Tag>{1, 3, 4, 2, 5, 7, 8, 6}));
  MeshEntity& v = m.entity(3, 2);
  v.block(29).tags = {100};
  v.block(29).nodes.assign(20, 1);
  EXPECT_THROW(reverseMesh(m, {{3, 2}}), ScriptError);
}

TEST(MeshOps, DeleteMeshKeepsEntitiesAndGroups) {
  Mesh m = test::boxHexMesh(2);
  deleteMesh(m);
  EXPECT_EQ(m.numNodes(), 0u);
  EXPECT_EQ(m.numElements(), 0u);
  EXPECT_EQ(m.numEntities(2), 6);
  EXPECT_EQ(m.physicalGroups().size(), 2u);
}

}  // namespace
}  // namespace geovm::mesh
