// Tests of mesh/homology's reduction on a complex no mesher gives: the 6-vertex
// triangulation of the real projective plane, whose integer (co)homology is known
// (H_0 = Z, H_1 = Z/2, H_2 = 0; H^0 = Z, H^1 = 0, H^2 = Z/2: the torsion moves up one
// dimension in cohomology). gmsh cannot be run on it (it is not embedded in space);
// the scripts of tests/mesh/homology check the same code against gmsh 4.8.4.
#include <gtest/gtest.h>

#include "mesh/homology/cell_complex.h"
#include "mesh/homology/reduction.h"

namespace geovm::mesh::homology {
namespace {

Mesh projectivePlane() {
  Mesh m;
  MeshEntity& s = m.entity(2, 1);
  for (Tag t = 1; t <= 6; ++t) s.addNode(t, double(t), double(t * t % 7), 0);
  const Tag tri[10][3] = {{1, 2, 3}, {1, 3, 4}, {1, 4, 5}, {1, 5, 6}, {1, 6, 2},
                          {2, 3, 5}, {3, 4, 6}, {4, 5, 2}, {5, 6, 3}, {6, 2, 4}};
  ElementBlock& b = s.block(2);
  for (int i = 0; i < 10; ++i) {
    b.tags.push_back(Tag(i + 1));
    b.nodes.insert(b.nodes.end(), tri[i], tri[i] + 3);
  }
  return m;
}

std::vector<ComplexElement> elements(const Mesh& m) {
  std::vector<ComplexElement> out;
  const ElementBlock& b = m.find(2, 1)->blocks[0];
  for (std::size_t i = 0; i < b.size(); ++i) out.push_back({2, b.nodes.data() + 3 * i});
  return out;
}

// (dimension, torsion) of each generator.
std::vector<std::pair<int, long long>> summary(const Bases& b) {
  std::vector<std::pair<int, long long>> out;
  for (const Generator& g : b.generators) out.push_back({g.dim, g.torsion});
  return out;
}

TEST(Homology, ProjectivePlaneHasTwoTorsion) {
  const Mesh m = projectivePlane();
  const CellComplex cx = buildCellComplex(m, elements(m), {});
  EXPECT_EQ(cx.count(0), 6);
  EXPECT_EQ(cx.count(1), 15);
  EXPECT_EQ(cx.count(2), 10);
  const Bases h = computeBases(cx, false);
  EXPECT_EQ(summary(h), (std::vector<std::pair<int, long long>>{{0, 1}, {1, 2}}));
  // The H_1 generator is a cycle: its boundary vanishes.
  std::vector<long long> bd(cx.size(), 0);
  for (const auto& [c, k] : h.generators[1].chain) {
    ASSERT_EQ(cx.dim[c], 1);
    for (auto i = cx.bdOffset[c]; i < cx.bdOffset[c + 1]; ++i) bd[cx.bdCell[i]] += k * cx.bdCoef[i];
  }
  for (long long v : bd) EXPECT_EQ(v, 0);
  const Bases co = computeBases(cx, true);
  EXPECT_EQ(summary(co), (std::vector<std::pair<int, long long>>{{0, 1}, {2, 2}}));
  // H^0 is the constant cochain on the six vertices.
  EXPECT_EQ(co.generators[0].chain.size(), 6u);
}

TEST(Homology, RelativeToTheWholeComplexIsZero) {
  const Mesh m = projectivePlane();
  const CellComplex cx = buildCellComplex(m, elements(m), elements(m));
  EXPECT_TRUE(computeBases(cx, false).generators.empty());
  EXPECT_TRUE(computeBases(cx, true).generators.empty());
}

}  // namespace
}  // namespace geovm::mesh::homology
