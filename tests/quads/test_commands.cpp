// The mesh commands and options end to end, through the geovm binary: the saved mesh
// is read back and its elements counted.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "mesh/io/mesh_io.h"
#include "support/process.h"

using namespace geovm;

namespace {

const char* kSquare =
    "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2};\n"
    "Point(3) = {1, 1, 0, 0.2}; Point(4) = {0, 1, 0, 0.2};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n";

// Runs `script` (after the square) with `flags` (-N and -o out.msh; without flags the
// script ends with Save "out.msh"), and returns the element counts per MSH type of the
// saved mesh, and the log in `log`.
std::map<int, size_t> runScript(const std::string& script, const std::string& flags,
                                std::string* log = nullptr) {
  const std::string dir = test::tempDir();
  std::ofstream(dir + "/a.geo") << kSquare << script
                                << (flags.empty() ? "Save \"out.msh\";\n" : "");
  test::RunResult r = test::run(
      std::string(GEOVM_BIN) + " a.geo " + (flags.empty() ? "" : flags + " -o out.msh"), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  if (log) *log = r.out;
  mesh::Mesh m;
  mesh::readMesh(m, dir + "/out.msh");
  std::map<int, size_t> counts;
  for (const auto& e : m.entities())
    for (const auto& b : e.blocks) counts[b.type] += b.size();
  return counts;
}

}  // namespace

TEST(Commands, RecombineMeshAfterMeshing) {
  auto tri = runScript("", "-2");
  auto c = runScript("Mesh 2;\nRecombineMesh;\n", "");
  EXPECT_GT(c[3], 0u);
  EXPECT_EQ(2 * c[3] + c[2], tri[2]);  // every quadrangle is two of the triangles
}

TEST(Commands, RefineMeshQuadruplesTriangles) {
  auto before = runScript("", "-2");
  auto after = runScript("Mesh 2;\nRefineMesh;\n", "");
  EXPECT_EQ(after[2], 4 * before[2]);
  EXPECT_EQ(after[1], 2 * before[1]);
}

TEST(Commands, OrderFromTheCommandLineAndTheScript) {
  auto c = runScript("", "-2 -order 2");
  EXPECT_GT(c[9], 0u);  // 6-node triangles
  EXPECT_EQ(c[2], 0u);
  EXPECT_GT(c[8], 0u);  // 3-node lines
  auto s = runScript("Recombine Surface{1};\nMesh 2;\nSetOrder 2;\n", "");
  EXPECT_GT(s[10], 0u);  // 9-node quadrangles
}

TEST(Commands, SubdivisionGivesAllQuadrangles) {
  std::string log;
  auto c = runScript("Mesh.SubdivisionAlgorithm = 1;\n", "-2", &log);
  EXPECT_EQ(c[2], 0u);
  EXPECT_GT(c[3], 0u);
  EXPECT_NE(log.find("2D mesh: "), std::string::npos) << log;
  EXPECT_NE(log.find("Meshing surface 1 (Plane, Frontal-Delaunay)"), std::string::npos) << log;
}

TEST(Commands, RecombineAllAndSmoothing) {
  std::string log;
  auto c = runScript("Mesh.RecombineAll = 1;\nMesh 2;\nOptimizeMesh \"Laplace2D\";\n", "", &log);
  EXPECT_GT(c[3], 0u);
  EXPECT_NE(log.find("Blossom recombination completed"), std::string::npos) << log;
  EXPECT_NE(log.find("Done optimizing mesh (Laplace2D)"), std::string::npos) << log;
}
