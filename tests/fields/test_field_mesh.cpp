// Meshing with size fields, end to end through the geovm binary: the number of elements
// a background field gives, combined with the other sources in the manual's order
// (minimum, then [MeshSizeMin, MeshSizeMax], then MeshSizeFactor), and entity-restricted
// fields.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mesh/io/mesh_io.h"
#include "support/process.h"

namespace geovm::mesh {
namespace {

// Meshes `script` (with `flags`) and returns the mesh written.
Mesh meshOf(const std::string& script, const std::string& flags) {
  const std::string dir = test::tempDir();
  std::ofstream(dir + "/f.geo") << script;
  test::RunResult r = test::run(std::string(GEOVM_BIN) + " f.geo " + flags + " -o out.msh", dir);
  EXPECT_EQ(r.status, 0) << r.err;
  Mesh m;
  readMesh(m, dir + "/out.msh");
  return m;
}

size_t elementsOf(const Mesh& m, int dim, int tag) {
  const MeshEntity* e = m.find(dim, tag);
  return e ? e->numElements() : 0;
}

// A unit line with point sizes 0.01 and a constant background field.
std::string line(const std::string& options, const char* field = "0.1") {
  return "Point(1) = {0, 0, 0, 0.01}; Point(2) = {1, 0, 0, 0.01}; Line(1) = {1, 2};\n"
         "Field[1] = MathEval; Field[1].F = \"" +
         std::string(field) + "\"; Background Field = 1;\n" + options;
}

TEST(FieldMesh, SizeSourcesInTheManualsOrder) {
  // The point sizes (0.01) are smaller than the field (0.1): 100 elements.
  EXPECT_EQ(elementsOf(meshOf(line(""), "-1"), 1, 1), 100u);
  // Without point sizes the field decides.
  EXPECT_EQ(elementsOf(meshOf(line("Mesh.MeshSizeFromPoints = 0;"), "-1"), 1, 1), 10u);
  // Then the clamp, then the factor: min(0.1, max) * factor.
  EXPECT_EQ(
      elementsOf(meshOf(line("Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeMax = 0.05;"), "-1"), 1, 1),
      20u);
  EXPECT_EQ(
      elementsOf(meshOf(line("Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeMin = 0.25;"), "-1"), 1, 1),
      4u);
  EXPECT_EQ(
      elementsOf(meshOf(line("Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFactor = 2;"), "-1"), 1, 1),
      5u);
  EXPECT_EQ(
      elementsOf(
          meshOf(
              line(
                  "Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeMax = 0.05; Mesh.MeshSizeFactor = 2;"),
              "-1"),
          1, 1),
      10u);
  // The model size (1) bounds a field that asks for more.
  EXPECT_EQ(elementsOf(meshOf(line("Mesh.MeshSizeFromPoints = 0;", "7"), "-1"), 1, 1), 1u);
}

TEST(FieldMesh, LinearSizeAlongACurve) {
  // Size 0.01 + 0.09 x: the number of elements is the integral of 1/size, rounded up.
  Mesh m = meshOf(line("Mesh.MeshSizeFromPoints = 0;", "0.01 + 0.09 * x"), "-1");
  const double n = std::log(0.1 / 0.01) / 0.09;  // 25.6
  EXPECT_EQ(elementsOf(m, 1, 1), size_t(n + 1.99) - 1);
}

const char* kTwoSquares =
    "Point(1) = {0, 0, 0, 0.2}; Point(2) = {1, 0, 0, 0.2}; Point(3) = {1, 1, 0, 0.2};\n"
    "Point(4) = {0, 1, 0, 0.2}; Point(5) = {2, 0, 0, 0.2}; Point(6) = {2, 1, 0, 0.2};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
    "Line(5) = {2, 5}; Line(6) = {5, 6}; Line(7) = {6, 3};\n"
    "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
    "Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};\n"
    "Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;\n";

TEST(FieldMesh, SurfaceSizeFromTheField) {
  Mesh m = meshOf(std::string(kTwoSquares) +
                      "Field[1] = MathEval; Field[1].F = \"0.05\"; Background Field = 1;\n",
                  "-2");
  // An equilateral triangle of side h has area sqrt(3)/4 h^2: about 924 per unit square.
  for (int s : {1, 2}) {
    EXPECT_GT(elementsOf(m, 2, s), 800u);
    EXPECT_LT(elementsOf(m, 2, s), 1150u);
  }
  EXPECT_EQ(elementsOf(m, 1, 1), 20u);
}

TEST(FieldMesh, FactorAppliedOnceInSurfaces) {
  // Point sizes 0.2 and Mesh.MeshSizeFactor 0.5: boundary segments of 0.1, and inside the
  // same size (the boundary lengths already carry the factor): about 2 / (sqrt(3)/4 0.01)
  // = 231 triangles per unit square, as Gmsh.
  std::string script(kTwoSquares);
  const std::string sources = "Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;";
  script.replace(script.find(sources), sources.size(), "Mesh.MeshSizeFactor = 0.5;");
  Mesh m = meshOf(script, "-2");
  EXPECT_EQ(elementsOf(m, 1, 1), 10u);
  EXPECT_GT(elementsOf(m, 2, 1), 190u);
  EXPECT_LT(elementsOf(m, 2, 1), 280u);
}

TEST(FieldMesh, RestrictToOneSurface) {
  // The fine size only on surface 1 and its boundary; elsewhere the Max field's 0.2.
  Mesh m = meshOf(std::string(kTwoSquares) +
                      "Field[1] = MathEval; Field[1].F = \"0.05\";\n"
                      "Field[2] = Restrict; Field[2].InField = 1; Field[2].SurfacesList = {1};\n"
                      "Field[3] = MathEval; Field[3].F = \"0.2\";\n"
                      "Field[4] = Min; Field[4].FieldsList = {2, 3}; Background Field = 4;\n",
                  "-2");
  EXPECT_EQ(elementsOf(m, 1, 1), 20u);  // on surface 1's boundary
  EXPECT_EQ(elementsOf(m, 1, 2), 20u);  // shared by both: on the boundary of 1
  EXPECT_EQ(elementsOf(m, 1, 6), 5u);   // only on surface 2
  EXPECT_GT(elementsOf(m, 2, 1), 800u);
  EXPECT_LT(elementsOf(m, 2, 2), 150u);
}

TEST(FieldMesh, Tutorial10) {
  // Gmsh 4.8.4 gives 571 lines and 45,785 triangles (its reference run).
  const std::string path = std::string(GEOVM_SHARED_DIR) + "/conformance/corpus/tutorials/t10.geo";
  Mesh m = meshOf(test::readFile(path), "-2");
  size_t lines = 0, tris = 0;
  for (const MeshEntity& e : m.entities())
    (e.dim == 1 ? lines : e.dim == 2 ? tris : lines) += e.dim ? e.numElements() : 0;
  EXPECT_NEAR(double(lines), 571, 571 * 0.05);
  EXPECT_NEAR(double(tris), 45785, 45785 * 0.1);
}

}  // namespace
}  // namespace geovm::mesh
