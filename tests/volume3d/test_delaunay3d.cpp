// Our 3D Delaunay refinement kernel (mesh/delaunay3d): the kernel alone (random points
// inserted into a cube: positive tetrahedra, symmetric neighbours, the cube's volume,
// every inner face locally Delaunay; the Hilbert order) and as the 3D mesher (`Mesh
// 3`, Mesh.Algorithm3D 1 or 10) on the volume3d scripts: each mesh passes the invariant checker
// (volume_check.h) and has Gmsh 4.8.4's density, its tetrahedron count within 10% of `gmsh -3`'s on
// the same script (the numbers in the comments come from gmsh 4.8.4 runs).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/numerics/predicates.h"
#include "mesh/delaunay3d/refine3d.h"
#include "volume3d/volume_check.h"

using namespace geovm;
using namespace geovm::mesh::d3;

namespace {

std::string script(const std::string& name) {
  return test::readFile(std::string(GEOVM_SOURCE_DIR) + "/tests/volume3d/scripts/" + name);
}

// The unit cube as 6 positive tetrahedra around its diagonal 0-6, with unit sizes.
TetMesh unitCube(double size) {
  std::vector<double> xyz;
  for (int k = 0; k < 8; ++k)
    xyz.insert(xyz.end(), {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  const int ring[6] = {1, 3, 2, 6, 4, 5};  // around the diagonal 0-7
  std::vector<int> tets;
  for (int k = 0; k < 6; ++k) {
    int t[4] = {0, 7, ring[k], ring[(k + 1) % 6]};
    if (numerics::orient3d(&xyz[3 * t[0]], &xyz[3 * t[1]], &xyz[3 * t[2]], &xyz[3 * t[3]]) > 0)
      std::swap(t[0], t[1]);
    tets.insert(tets.end(), t, t + 4);
  }
  return buildTetMesh(xyz, std::vector<double>(8, size), std::vector<double>(8, size), tets, {},
                      {});
}

double tetVol(const TetMesh& m, int t) {
  const int* v = &m.tets[4 * size_t(t)];
  return test::tetVolume(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
}

// Positive tetrahedra, symmetric neighbours, and (when `delaunay`) no inner face with
// the opposite corner strictly inside the tetrahedron's circumsphere.
void expectValid(const TetMesh& m, bool delaunay, double volume) {
  double total = 0;
  size_t bad = 0, asym = 0, nonDelaunay = 0;
  for (size_t t = 0; t < m.numSlots(); ++t) {
    if (!m.alive(int(t))) continue;
    const double v = tetVol(m, int(t));
    bad += !(v > 0);
    total += v;
    for (int i = 0; i < 4; ++i) {
      const int code = m.nb[4 * t + i];
      if (code < 0) continue;
      asym += m.nb[size_t(code)] != int(4 * t) + i || !m.alive(code >> 2);
      if (!delaunay) continue;
      const int* a = &m.tets[4 * t];
      const double* opp =
          m.point(m.tets[4 * size_t(code >> 2) + size_t(code & 3)]);  // the neighbour's far corner
      nonDelaunay +=
          numerics::insphere(m.point(a[1]), m.point(a[0]), m.point(a[2]), m.point(a[3]), opp) > 0;
    }
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(asym, 0u);
  EXPECT_EQ(nonDelaunay, 0u);
  EXPECT_NEAR(total, volume, 1e-12);
}

}  // namespace

TEST(Delaunay3dKernel, RandomPointsStayDelaunay) {
  TetMesh m = unitCube(1);
  InsertWork w;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  int at = 0, inserted = 0;
  for (int k = 0; k < 2000; ++k) {
    const double p[3] = {u(rng), u(rng), u(rng)};
    at = locate(m, at, p, w);
    ASSERT_GE(at, 0);
    if (insertPoint(m, at, p, 1, 1, 1e-6, w) == Insert::Ok) ++inserted, at = w.created[0];
  }
  EXPECT_EQ(inserted, 2000);
  EXPECT_EQ(m.numPoints(), 2008u);
  expectValid(m, true, 1.0);
}

TEST(Delaunay3dKernel, PointOutsideAndTooCloseAreRefused) {
  TetMesh m = unitCube(1);
  InsertWork w;
  const double out[3] = {1.5, 0.5, 0.5};
  EXPECT_EQ(locate(m, 0, out, w), -1);  // beyond the (constrained) boundary
  const double near[3] = {0.02, 0.01, 0.01};
  const int at = locate(m, 0, near, w);
  ASSERT_GE(at, 0);
  EXPECT_EQ(insertPoint(m, at, near, 1, 1, 0.05, w), Insert::TooClose);
  EXPECT_EQ(m.numPoints(), 8u);
  expectValid(m, false, 1.0);
}

TEST(Delaunay3dKernel, RefinementStopsOnlyWhereItMust) {
  // With only the cube's corners on its boundary, the centre goes in, then the
  // circumcentres of the tetrahedra on the faces fall outside: every tetrahedron left
  // larger than the size has its circumcentre outside the cube (or on its boundary).
  TetMesh m = unitCube(0.2);
  const RefineStats st = refineMesh(m, [](const double*) { return 1e22; }, true, 1.0, 0.05, {});
  EXPECT_EQ(st.inserted, 1u);
  EXPECT_EQ(m.numPoints(), 9u);
  expectValid(m, false, 1.0);
  size_t large = 0;
  for (size_t t = 0; t < m.numSlots(); ++t) {
    if (!m.alive(int(t))) continue;
    double c[3];
    if (circumcentre(m, int(t), c) <= 0.2) continue;
    ++large;
    bool inside = true;
    for (double x : c) inside &= x > 1e-12 && x < 1 - 1e-12;
    EXPECT_FALSE(inside) << c[0] << " " << c[1] << " " << c[2];
  }
  EXPECT_EQ(large, 12u);  // one per half face
}

TEST(Delaunay3dKernel, HilbertOrderKeepsNeighboursClose) {
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  // The 8 octants' centres at 1 bit: 8 distinct consecutive indices, consecutive cells adjacent.
  std::vector<std::pair<uint64_t, int>> cells;
  for (int k = 0; k < 8; ++k) {
    const double p[3] = {0.25 + 0.5 * (k & 1), 0.25 + 0.5 * ((k >> 1) & 1),
                         0.25 + 0.5 * ((k >> 2) & 1)};
    cells.push_back({hilbertIndex(p, lo, hi, 1), k});
  }
  std::sort(cells.begin(), cells.end());
  for (int k = 0; k < 8; ++k) EXPECT_EQ(cells[size_t(k)].first, uint64_t(k));
  for (int k = 0; k + 1 < 8; ++k) {
    const int d = cells[size_t(k)].second ^ cells[size_t(k) + 1].second;
    EXPECT_TRUE(d == 1 || d == 2 || d == 4)
        << "octants " << cells[size_t(k)].second << " " << cells[size_t(k) + 1].second;
  }
}

namespace {

// Within 10% of Gmsh's count.
void expectGmshCount(size_t n, size_t gmsh) {
  EXPECT_GT(double(n), 0.9 * double(gmsh)) << n << " tetrahedra, gmsh " << gmsh;
  EXPECT_LT(double(n), 1.1 * double(gmsh)) << n << " tetrahedra, gmsh " << gmsh;
}

mesh::Mesh kernelMesh(const std::string& name, std::string* log = nullptr) {
  return test::meshScript3D(script(name), "", log);
}

// The invariants of volume `tag` and its volume; returns its statistics.
test::VolumeStats soundVolume(const mesh::Mesh& m, int tag, double volume, double tolerance = 1e-9,
                              const std::vector<int>& embedded = {}) {
  const test::VolumeStats st = test::checkVolume(m, tag, embedded);
  EXPECT_EQ(st.problems, "") << "volume " << tag;
  EXPECT_NEAR(st.volume, volume, tolerance) << "volume " << tag;
  return st;
}

}  // namespace

TEST(Delaunay3dVolumes, UnitCube) {
  std::string log;
  const test::VolumeStats st = soundVolume(kernelMesh("cube.geo", &log), 1, 1.0);
  expectGmshCount(st.tets, 4718);  // gmsh -3: 4718 tetrahedra
  // gmsh -3: worst gamma 0.267; the polish lifts ours above Mesh.OptimizeThreshold (0.3).
  EXPECT_GT(st.minGamma, 0.3);
  EXPECT_NE(log.find("Info    : 3D refinement of volume 1: "), std::string::npos) << log;
  // The first round refines the largest tetrahedra (radius over size above 1).
  EXPECT_NE(log.find("Info    : Volume 1: round 1 - "), std::string::npos) << log;
  EXPECT_EQ(log.find("Warning"), std::string::npos) << log;
}

TEST(Delaunay3dVolumes, HxtIsTheSameKernelWithoutWarning) {
  std::string log;
  const mesh::Mesh m =
      test::meshScript3D(script("cube.geo") + "Mesh.Algorithm3D = 10;\n", "", &log);
  expectGmshCount(soundVolume(m, 1, 1.0).tets, 4718);
  EXPECT_EQ(log.find("Warning"), std::string::npos) << log;
}

TEST(Delaunay3dVolumes, Holes) {
  // The holes are carved from the one TetGen run that finds them (no quadrangles).
  const test::VolumeStats cubic = soundVolume(kernelMesh("hole.geo"), 1, 1.0 - 0.4 * 0.4 * 0.4);
  expectGmshCount(cubic.tets, 5731);  // gmsh -3: 5731
  EXPECT_GT(cubic.minGamma, 0.301);   // gmsh -3: worst gamma 0.301
  const double sphere = 4.0 / 3.0 * M_PI / 64;
  const test::VolumeStats round = soundVolume(kernelMesh("sphole.geo"), 1, 1.0 - sphere, 0.002);
  expectGmshCount(round.tets, 8808);  // gmsh -3: 8808 tetrahedra
  EXPECT_GT(round.minGamma, 0.300);   // gmsh -3: worst gamma 0.300
}

TEST(Delaunay3dVolumes, EmbeddedSurfaceAndPoint) {
  expectGmshCount(soundVolume(kernelMesh("emb.geo"), 1, 1.0, 1e-9, {101}).tets,
                  5250);  // gmsh -3: 5250 tetrahedra
}

TEST(Delaunay3dVolumes, TwoVolumesSharingAFace) {
  mesh::Mesh m = kernelMesh("two.geo");
  size_t tets = 0;
  for (int v : {1, 2}) tets += soundVolume(m, v, 1.0).tets;
  expectGmshCount(tets, 9253);          // gmsh -3: 9253 tetrahedra
  EXPECT_NO_THROW(mesh::NodeIndex{m});  // no duplicate node tags
}

TEST(Delaunay3dVolumes, BackgroundFieldAsGmsh) {
  // The boundary's sizes are interpolated inside unchanged by the field, and a
  // tetrahedron's size is the smaller of the two means: Gmsh's density (a capped
  // interpolation would make 20% more tetrahedra).
  expectGmshCount(soundVolume(kernelMesh("fld.geo"), 1, 1.0).tets,
                  5446);  // gmsh -3: 5446 tetrahedra
}

TEST(Delaunay3dVolumes, PyramidsOverQuadrangles) {
  EXPECT_GT(soundVolume(kernelMesh("quads.geo"), 1, 1.0).pyramids, 50u);
}

TEST(Delaunay3dVolumes, ThreadsGiveTheSameMesh) {
  // -nt 2 shares the candidates' evaluation, their Hilbert keys and the quality report
  // (24,000 tetrahedra: above the report's grain) among threads; the mesh, its tags and
  // the printed figures are those of -nt 1.
  const std::string geo = script("cube.geo") + "Mesh.MeshSizeFactor = 0.6;\n";
  std::string log1, log2;
  const mesh::Mesh one = test::meshScript3D(geo, "-nt 1", &log1);
  const mesh::Mesh two = test::meshScript3D(geo, "-nt 2", &log2);
  const mesh::MeshEntity *a = one.find(3, 1), *b = two.find(3, 1);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->nodeTags, b->nodeTags);
  EXPECT_EQ(a->xyz, b->xyz);  // bit for bit
  ASSERT_EQ(a->blocks.size(), b->blocks.size());
  for (size_t i = 0; i < a->blocks.size(); ++i) {
    EXPECT_EQ(a->blocks[i].tags, b->blocks[i].tags);
    EXPECT_EQ(a->blocks[i].nodes, b->blocks[i].nodes);
  }
  expectGmshCount(soundVolume(two, 1, 1.0).tets, 23097);  // gmsh -3: 23097 tetrahedra
  auto report = [](const std::string& log) {              // the 3D summary without its wall time
    const size_t at = log.find("3D mesh: ");
    return at == std::string::npos ? std::string() : log.substr(at, log.find(" (Wall", at) - at);
  };
  EXPECT_NE(report(log2), "");
  EXPECT_EQ(report(log1), report(log2));
}
