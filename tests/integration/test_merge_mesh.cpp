// End-to-end tests of mesh files as input: a mesh written by geovm is merged back (on
// the command line and with Merge) and written again, in MSH and other formats, with
// the same nodes, elements and physical groups; a script's CAD entities join it.
#include <gtest/gtest.h>

#include <fstream>

#include "mesh/io/mesh_io.h"
#include "support/process.h"

using namespace geovm;
using namespace geovm::test;

namespace {
constexpr const char* kSquare =
    "Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};\n"
    "Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};\n"
    "For i In {1:4} Line(i) = {i, i % 4 + 1}; EndFor\n"
    "Physical Curve(\"border\") = {1:4};\n";

mesh::Mesh read(const std::string& path) {
  mesh::Mesh m;
  mesh::readMesh(m, path);
  return m;
}
}  // namespace

TEST(MergeMesh, CommandLineMeshIsWrittenAgain) {
  std::string dir = tempDir();
  std::ofstream(dir + "/sq.geo") << kSquare;
  ASSERT_EQ(run(geovmBin() + " sq.geo -1 -o sq.msh", dir).status, 0);
  auto r = run(geovmBin() + " sq.msh -0 -o again.msh", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  mesh::Mesh a = read(dir + "/sq.msh"), b = read(dir + "/again.msh");
  EXPECT_EQ(a.numNodes(), 40u);
  EXPECT_EQ(b.numNodes(), a.numNodes());
  EXPECT_EQ(b.numElements(), a.numElements());
  ASSERT_EQ(b.physicalGroups().size(), 1u);
  EXPECT_EQ(b.physicalGroups()[0].name, "border");
  auto v = run(geovmBin() + " sq.msh -0 -format vtk -o sq.vtk", dir);
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_NE(readFile(dir + "/sq.vtk").find("POINTS 40 double"), std::string::npos);
}

TEST(MergeMesh, MergeInAScriptKeepsTheMeshBesideNewEntities) {
  std::string dir = tempDir();
  std::ofstream(dir + "/sq.geo") << kSquare;
  ASSERT_EQ(run(geovmBin() + " sq.geo -1 -save_all -o sq.msh", dir).status, 0);
  std::ofstream(dir + "/more.geo") << "Merge \"sq.msh\";\nPoint(10) = {5, 5, 0, 1};\n";
  auto r = run(geovmBin() + " more.geo -1 -save_all -o both.msh", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  mesh::Mesh m = read(dir + "/both.msh");
  EXPECT_EQ(m.numNodes(), 41u);  // the square's 40 nodes and the new point's
  ASSERT_NE(m.find(0, 10), nullptr);
  // Meshing renumbers every node in entity order (Mesh.Renumber): the new point's node
  // comes after the 4 corners' (gmsh 4.8.4 numbers it 5 too).
  EXPECT_EQ(m.find(0, 10)->nodeTags.at(0), 5u);
  EXPECT_EQ(m.numEntities(1), 4);
}

TEST(MergeMesh, UnsupportedAndBrokenFilesAreErrors) {
  std::string dir = tempDir();
  // A broken STEP file: the OpenCASCADE reader's failure, and nothing of OCCT's own
  // diagnostics on standard output.
  std::ofstream(dir + "/x.step") << "ISO-10303-21;\n";
  auto r = run(geovmBin() + " x.step -0 -o out.msh", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("Merge: could not read STEP file"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("StepFile"), std::string::npos) << r.out;
  std::ofstream(dir + "/x.obj") << "v 0 0 0\n";
  auto o = run(geovmBin() + " x.obj -0 -o out.msh", dir);
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("the .obj format is not supported yet"), std::string::npos) << o.err;
  std::ofstream(dir + "/bad.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2\n";
  auto b = run(geovmBin() + " bad.msh -0 -o out.msh", dir);
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.err.find("bad.msh"), std::string::npos) << b.err;
  EXPECT_NE(access((dir + "/out.msh").c_str(), F_OK), 0) << "no output after an error";
}
