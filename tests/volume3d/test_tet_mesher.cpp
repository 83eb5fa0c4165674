// Unstructured tetrahedral meshes of built-in-kernel volumes (`Mesh 3`, mesh/tet/tet_mesher.h):
// cubes, cubes with cubic and spherical holes, embedded surfaces and points, two volumes
// sharing a face, pyramids over recombined faces and a background field. Each mesh must
// pass the invariant checker (volume_check.h), have the exact volume of its polyhedral
// domain, a reasonable worst quality and about as many tetrahedra as Gmsh 4.8.4 makes
// for the same script (scripts/*.geo; the counts of `gmsh -3` are in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mesh/tet/tet_mesher.h"
#include "volume3d/volume_check.h"

using namespace geovm;

namespace {

std::string script(const std::string& name) {
  return test::readFile(std::string(GEOVM_SOURCE_DIR) + "/tests/volume3d/scripts/" + name);
}

// Between 0.6x and 1.6x Gmsh's count.
void expectCountNear(size_t n, size_t gmsh) {
  EXPECT_GT(double(n), 0.6 * double(gmsh)) << n << " elements, gmsh " << gmsh;
  EXPECT_LT(double(n), 1.6 * double(gmsh)) << n << " elements, gmsh " << gmsh;
}

// The volume enclosed by the triangles of the given surfaces, a closed shell
// star-shaped from point o (the surfaces' orientations may differ).
double enclosedVolume(const mesh::Mesh& m, const std::vector<int>& surfaces, const double* o) {
  const mesh::NodeIndex nodes(m);
  double v = 0;
  for (int s : surfaces)
    for (const auto& b : m.find(2, s)->blocks)
      if (b.type == 2)
        for (size_t t = 0; t < b.size(); ++t)
          v +=
              std::fabs(test::tetVolume(o, nodes.xyz(b.nodes[3 * t]), nodes.xyz(b.nodes[3 * t + 1]),
                                        nodes.xyz(b.nodes[3 * t + 2])));
  return v;
}

}  // namespace

TEST(TetMesher, UnitCube) {
  std::string log;
  mesh::Mesh m = test::meshScript3D(script("cube.geo"), "", &log);
  const test::VolumeStats st = test::checkVolume(m, 1);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.volume, 1.0, 1e-9);
  expectCountNear(st.tets, 4718);  // gmsh -3: 4718 tetrahedra
  EXPECT_GT(st.minGamma, 0.15);
  EXPECT_NE(log.find("Info    : 3D mesh: "), std::string::npos) << log;
  EXPECT_NE(log.find("tetrahedra; quality gamma min"), std::string::npos) << log;
}

TEST(TetMesher, CubeWithCubicHole) {
  mesh::Mesh m = test::meshScript3D(script("hole.geo"));
  const test::VolumeStats st = test::checkVolume(m, 1);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.volume, 1.0 - 0.4 * 0.4 * 0.4, 1e-9);
  expectCountNear(st.tets, 5731);  // gmsh -3: 5731 tetrahedra
  EXPECT_GT(st.minGamma, 0.15);
}

TEST(TetMesher, CubeWithSphericalHole) {
  mesh::Mesh m = test::meshScript3D(script("sphole.geo"));
  const test::VolumeStats st = test::checkVolume(m, 1);
  EXPECT_EQ(st.problems, "");
  // Exactly the cube minus the polyhedron of the sphere's mesh; near the true volume.
  const double centre[3] = {0.5, 0.5, 0.5};
  EXPECT_NEAR(st.volume, 1.0 - enclosedVolume(m, {61, 62, 63, 64, 65, 66, 67, 68}, centre), 1e-9);
  EXPECT_NEAR(st.volume, 1.0 - 4.0 / 3.0 * M_PI / 64, 0.002);
  expectCountNear(st.tets, 8808);  // gmsh -3: 8808 tetrahedra
  EXPECT_GT(st.minGamma, 0.15);
  // No node of the volume inside the hole.
  const mesh::MeshEntity* e = m.find(3, 1);
  for (size_t i = 0; i < e->numNodes(); ++i) {
    const double dx = e->xyz[3 * i] - 0.5, dy = e->xyz[3 * i + 1] - 0.5,
                 dz = e->xyz[3 * i + 2] - 0.5;
    EXPECT_GT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.24);
  }
}

TEST(TetMesher, EmbeddedSurfaceAndPoint) {
  mesh::Mesh m = test::meshScript3D(script("emb.geo"));
  const test::VolumeStats st = test::checkVolume(m, 1, {101});
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.volume, 1.0, 1e-9);
  expectCountNear(st.tets, 5250);  // gmsh -3: 5250 tetrahedra
  // The embedded point (size 0.02) is a node of the tetrahedra.
  const mesh::MeshEntity* p = m.find(0, 110);
  ASSERT_TRUE(p && p->numNodes() == 1);
  bool used = false;
  for (const auto& b : m.find(3, 1)->blocks)
    for (mesh::Tag t : b.nodes) used |= t == p->nodeTags[0];
  EXPECT_TRUE(used);
}

TEST(TetMesher, TwoVolumesSharingAFace) {
  mesh::Mesh m = test::meshScript3D(script("two.geo"));
  size_t tets = 0;
  for (int v : {1, 2}) {
    const test::VolumeStats st = test::checkVolume(m, v);
    EXPECT_EQ(st.problems, "") << "volume " << v;
    EXPECT_NEAR(st.volume, 1.0, 1e-9) << "volume " << v;
    tets += st.tets;
  }
  expectCountNear(tets, 9253);  // gmsh -3: 9253 tetrahedra
  // Node tags are unique across the two volumes (NodeIndex throws on a duplicate).
  EXPECT_NO_THROW(mesh::NodeIndex{m});
}

TEST(TetMesher, PyramidsOverQuadrangles) {
  mesh::Mesh m = test::meshScript3D(script("quads.geo"));
  const test::VolumeStats st = test::checkVolume(m, 1);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.volume, 1.0, 1e-9);
  size_t quads = 0;
  for (const auto& b : m.find(2, 1)->blocks)
    if (b.type == 3) quads += b.size();
  EXPECT_GT(quads, 50u);
  EXPECT_EQ(st.pyramids, quads);   // one pyramid on each quadrangle
  expectCountNear(st.tets, 6871);  // gmsh -3: 6871 tetrahedra, 119 pyramids
}

TEST(TetMesher, BackgroundField) {
  mesh::Mesh m = test::meshScript3D(script("fld.geo"));
  const test::VolumeStats st = test::checkVolume(m, 1);
  EXPECT_EQ(st.problems, "");
  EXPECT_NEAR(st.volume, 1.0, 1e-9);
  expectCountNear(st.tets, 5446);  // gmsh -3: 5446 tetrahedra (400 boundary triangles)
  // The field refines the inside: far more nodes inside the box than outside.
  const mesh::MeshEntity* e = m.find(3, 1);
  size_t in = 0;
  for (size_t i = 0; i < e->numNodes(); ++i) {
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside &= e->xyz[3 * i + d] > 0.3 && e->xyz[3 * i + d] < 0.7;
    in += inside;
  }
  EXPECT_GT(double(in), 0.5 * double(e->numNodes()));  // the box is 6.4% of the volume
}

TEST(TetMesher, OtherAlgorithmFallsBackWithOneWarning) {
  std::string log;
  mesh::Mesh m = test::meshScript3D(script("two.geo") + "Mesh.Algorithm3D = 4;\n", "", &log);
  const size_t first = log.find("Warning : 3D mesh algorithm 4 is not implemented yet");
  EXPECT_NE(first, std::string::npos) << log;
  EXPECT_EQ(log.find("Warning : 3D mesh algorithm", first + 1), std::string::npos) << log;
  EXPECT_EQ(test::checkVolume(m, 2).problems, "");
}

TEST(TetMesher, OpenShellIsAnError) {
  std::string log;
  const std::string dir = test::tempDir();
  {
    std::ofstream(dir + "/s.geo")
        << script("cube.geo") +
               "Delete{Volume{1};}\nSurface Loop(50) = {1, 13, 17, 21, 25};\n"
               "Volume(2) = {50};\n";
  }
  test::RunResult r = test::run(test::geovmBin() + " s.geo -3 -o s.msh", dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE((r.out + r.err).find("volume 2"), std::string::npos) << r.out << r.err;
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(TetMesher, OnlyPointsInsideCurvedSurfacesMayMove) {
  // TetGen's input moves the points of curved surfaces off them (its exact insphere on
  // cospherical points took half of a sphere's run): on the cube with a spherical hole,
  // every node of the sphere's mesh and none of the cube's faces, edges or corners.
  const mesh::Mesh m = test::meshScript3D(script("sphole.geo"));
  const mesh::NodeIndex nodes(m);
  std::map<mesh::Tag, int> index;
  std::vector<double> xyz;
  std::vector<int> triangles;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (e.dim != 2) continue;
    for (const auto& b : e.blocks)
      for (size_t i = 0; b.type == 2 && i < b.nodes.size(); ++i) {
        auto [it, added] = index.try_emplace(b.nodes[i], int(index.size()));
        if (added) xyz.insert(xyz.end(), nodes.xyz(it->first), nodes.xyz(it->first) + 3);
        triangles.push_back(it->second);
      }
  }
  const std::vector<char> curved = mesh::curvedSurfacePoints(xyz, triangles, {});
  size_t onSphere = 0, moved = 0;
  for (size_t i = 0; i < curved.size(); ++i) {
    const double r = std::sqrt(std::pow(xyz[3 * i] - 0.5, 2) + std::pow(xyz[3 * i + 1] - 0.5, 2) +
                               std::pow(xyz[3 * i + 2] - 0.5, 2));
    const bool sphere = std::fabs(r - 0.25) < 1e-9;
    onSphere += sphere, moved += curved[i] != 0;
    EXPECT_EQ(bool(curved[i]), sphere) << "point " << i << " at radius " << r;
  }
  EXPECT_EQ(moved, onSphere);
  EXPECT_GT(onSphere, 300u);
  // A segment's ends stay put.
  size_t first = 0;
  while (!curved[first]) ++first;
  EXPECT_FALSE(mesh::curvedSurfacePoints(xyz, triangles, {int(first), int(first)})[first]);
}
