// TetGen run in a child process (mesh/tet/tetgen_child.h): a crash, an int thrown (TetGen's
// error exits), an exception or exit() in the child become clear outcomes and
// ScriptErrors naming the volume; results come back intact. End to end: a script on
// which TetGen crashes (scripts/overlap.geo, a self-intersecting shell: TetGen detects
// it, then segfaults freeing its memory) gives an error and exit status 1. The
// geovm-tetgen helper (posix_spawn): TetGen's input packed and unpacked intact, a cube
// tetrahedralised through it.
#define TETLIBRARY
#include <gtest/gtest.h>
#include <tetgen.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "common/source_loc.h"
#include "mesh/tet/tetgen_child.h"
#include "mesh/tet/tetgen_wire.h"
#include "support/process.h"

using namespace geovm;
using mesh::ChildOutcome;

namespace {

std::string errorOf(const ChildOutcome& o, int volume) {
  try {
    mesh::checkTetgenOutcome(o, volume);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(TetgenChild, ResultComesBack) {
  const ChildOutcome o = mesh::runInChild([] {
    std::vector<char> v(200000);
    for (size_t i = 0; i < v.size(); ++i) v[i] = char(i * 7);
    return v;
  });
  ASSERT_EQ(o.kind, ChildOutcome::Ok);
  ASSERT_EQ(o.data.size(), 200000u);
  EXPECT_EQ(o.data[12345], char(12345 * 7));
  EXPECT_EQ(errorOf(o, 1), "");
}

TEST(TetgenChild, CrashBecomesScriptError) {
  const ChildOutcome o = mesh::runInChild([]() -> std::vector<char> {
    std::raise(SIGSEGV);
    return {};
  });
  EXPECT_EQ(o.kind, ChildOutcome::Crashed);
  EXPECT_TRUE(o.signaled);
  EXPECT_EQ(o.code, SIGSEGV);
  const std::string e = errorOf(o, 7);
  EXPECT_EQ(e.rfind("3D meshing of volume 7 failed: TetGen crashed (signal 11", 0), 0u) << e;
}

TEST(TetgenChild, AbortBecomesScriptError) {
  const ChildOutcome o = mesh::runInChild([]() -> std::vector<char> { std::abort(); });
  EXPECT_EQ(o.kind, ChildOutcome::Crashed);
  EXPECT_EQ(o.code, SIGABRT);
  EXPECT_NE(errorOf(o, 2).find("TetGen crashed"), std::string::npos);
}

// An assertion's text written to stderr before the abort is kept in the error message,
// not printed bare on geovm's stderr (lines without a log prefix break wrappers).
TEST(TetgenChild, AssertionTextJoinsTheError) {
  const ChildOutcome o = mesh::runInChild([]() -> std::vector<char> {
    std::fputs("some warning\ntetgen.cxx:42: void f(): Assertion `n > 0' failed.\n", stderr);
    std::abort();
  });
  EXPECT_EQ(o.kind, ChildOutcome::Crashed);
  EXPECT_EQ(o.stderrTail, "tetgen.cxx:42: void f(): Assertion `n > 0' failed.");
  EXPECT_EQ(errorOf(o, 2),
            "3D meshing of volume 2 failed: TetGen crashed (signal 6, Aborted: tetgen.cxx:42: void "
            "f(): Assertion `n > 0' failed.; does its boundary mesh intersect itself?)");
}

TEST(TetgenChild, IntThrownIsTetgenError) {
  const ChildOutcome o = mesh::runInChild([]() -> std::vector<char> { throw 3; });
  EXPECT_EQ(o.kind, ChildOutcome::ThrewInt);
  EXPECT_EQ(o.code, 3);
  EXPECT_EQ(errorOf(o, 4),
            "3D meshing of volume 4 failed: the boundary mesh intersects itself (TetGen error 3)");
}

TEST(TetgenChild, ExitIsTetgenError) {
  const ChildOutcome o = mesh::runInChild([]() -> std::vector<char> { std::exit(5); });
  EXPECT_EQ(o.kind, ChildOutcome::ThrewInt);
  EXPECT_EQ(o.code, 5);
  EXPECT_NE(errorOf(o, 1).find("(TetGen error 5)"), std::string::npos);
}

TEST(TetgenChild, ExceptionMessageComesBack) {
  const ChildOutcome o =
      mesh::runInChild([]() -> std::vector<char> { throw std::runtime_error("no room"); });
  EXPECT_EQ(o.kind, ChildOutcome::Threw);
  EXPECT_EQ(errorOf(o, 3), "3D meshing of volume 3 failed: no room");
}

TEST(TetgenChild, CrashingScriptGivesErrorAndStatus1) {
  const std::string geo = std::string(GEOVM_SOURCE_DIR) + "/tests/volume3d/scripts/overlap.geo";
  const std::string dir = test::tempDir();
  const test::RunResult r =
      test::run(std::string(GEOVM_BIN) + " " + geo + " -3 -o " + dir + "/x.msh");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("Error   : "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3D meshing of volume 1000 failed: TetGen crashed"), std::string::npos)
      << r.err;
}

// Facet f of `in`: the triangle v[0..2], each plus `offset`.
void setTriangle(tetgenio& in, int f, const int* v, int offset) {
  tetgenio::facet& fc = in.facetlist[f];
  tetgenio::init(&fc);
  fc.numberofpolygons = 1;
  fc.polygonlist = new tetgenio::polygon[1];
  fc.polygonlist[0].numberofvertices = 3;
  fc.polygonlist[0].vertexlist = new int[3];
  for (int k = 0; k < 3; ++k) fc.polygonlist[0].vertexlist[k] = v[k] + offset;
}

// The unit cube's 8 corners and 12 triangles, sizes at the corners, a hole point.
void fillCube(tetgenio& in) {
  const double xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const int tri[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                       1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
  in.firstnumber = 0;
  in.numberofpoints = 8;
  in.pointlist = new REAL[24];
  std::copy(xyz, xyz + 24, in.pointlist);
  in.numberofpointmtrs = 1;
  in.pointmtrlist = new REAL[8];
  for (int i = 0; i < 8; ++i) in.pointmtrlist[i] = 0.5 + i;
  in.numberoffacets = 12;
  in.facetlist = new tetgenio::facet[12];
  in.facetmarkerlist = new int[12];
  for (int f = 0; f < 12; ++f) {
    setTriangle(in, f, tri + 3 * f, 0);
    in.facetmarkerlist[f] = f + 1;
  }
}

TEST(TetgenHelper, InputPackedIntact) {
  tetgenio in, back;
  fillCube(in);
  in.numberofholes = 1;
  in.holelist = new REAL[3]{5, 6, 7};
  std::string sw;
  mesh::tetwire::unpackInput(mesh::tetwire::packInput("pYMQz", in), sw, back);
  EXPECT_EQ(sw, "pYMQz");
  ASSERT_EQ(back.numberofpoints, 8);
  EXPECT_EQ(back.pointlist[23], 1.0);
  ASSERT_EQ(back.numberofpointmtrs, 1);
  EXPECT_EQ(back.pointmtrlist[7], 7.5);
  ASSERT_EQ(back.numberoffacets, 12);
  EXPECT_EQ(back.facetlist[11].polygonlist[0].numberofvertices, 3);
  EXPECT_EQ(back.facetlist[11].polygonlist[0].vertexlist[2], 7);
  EXPECT_EQ(back.facetmarkerlist[11], 12);
  ASSERT_EQ(back.numberofholes, 1);
  EXPECT_EQ(back.holelist[2], 7.0);
  EXPECT_EQ(back.numberofregions, 0);
  // Bytes cut short are an error, not a read past their end.
  std::vector<char> cut = mesh::tetwire::packInput("pYMQz", in);
  cut.resize(cut.size() / 2);
  tetgenio partial;
  EXPECT_THROW(mesh::tetwire::unpackInput(cut, sw, partial), ScriptError);
}

TEST(TetgenHelper, CubeThroughTheHelper) {
  // The helper is built beside the test programs (build/bin/geovm-tetgen).
  ASSERT_NE(mesh::tetgenHelperPath(), "");
  tetgenio in, out;
  fillCube(in);
  mesh::tetrahedralizeInChild("pYMQzn", in, out, 1);
  // The same tetrahedra as TetGen run in a fork of this process.
  tetgenio in2;
  fillCube(in2);
  tetgenbehavior b;
  char sw[] = "pYMQzn";
  ASSERT_TRUE(b.parse_commandline(sw));
  const ChildOutcome o = mesh::runInChild([&] {
    tetgenio r;
    tetrahedralize(&b, &in2, &r, nullptr, nullptr);
    return mesh::tetwire::packOutput(r);
  });
  ASSERT_EQ(o.kind, ChildOutcome::Ok);
  EXPECT_EQ(o.data, mesh::tetwire::packOutput(out));
  ASSERT_GE(out.numberoftetrahedra, 5);
  EXPECT_GE(out.numberofpoints, 8);
  double volume = 0;
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &out.pointlist[3 * out.tetrahedronlist[4 * t + k]];
    double a[3], b[3], c[3];
    for (int d = 0; d < 3; ++d)
      a[d] = p[1][d] - p[0][d], b[d] = p[2][d] - p[0][d], c[d] = p[3][d] - p[0][d];
    volume += std::fabs(a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                        a[2] * (b[0] * c[1] - b[1] * c[0])) /
              6;
  }
  EXPECT_NEAR(volume, 1.0, 1e-12);
  ASSERT_NE(out.neighborlist, nullptr);  // the 'n' switch's output came back
}

// Two unit cubes overlapping by half in each direction, as one shell: it intersects itself.
void fillOverlappingCubes(tetgenio& in) {
  tetgenio a;
  fillCube(a);
  in.firstnumber = 0;
  in.numberofpoints = 16;
  in.pointlist = new REAL[48];
  for (int i = 0; i < 24; ++i)
    in.pointlist[i] = a.pointlist[i], in.pointlist[24 + i] = a.pointlist[i] + 0.5;
  in.numberoffacets = 24;
  in.facetlist = new tetgenio::facet[24];
  for (int f = 0; f < 24; ++f)
    setTriangle(in, f, a.facetlist[f % 12].polygonlist[0].vertexlist, f < 12 ? 0 : 8);
}

TEST(TetgenHelper, OneHelperForSeveralVolumesOutlivesAFailure) {
  mesh::TetgenRunner runner;
  tetgenio cube, out;
  fillCube(cube);
  runner.tetrahedralize("pYMQzn", cube, out, 1);
  const int tets = out.numberoftetrahedra;
  ASSERT_GE(tets, 5);
  tetgenio bad, badOut;
  fillOverlappingCubes(bad);
  try {
    runner.tetrahedralize("pYMQzn", bad, badOut, 7);
    ADD_FAILURE() << "a self-intersecting shell was tetrahedralised";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("3D meshing of volume 7 failed: "), std::string::npos)
        << e.what();
  }
  tetgenio again;
  runner.tetrahedralize("pYMQzn", cube, again, 2);  // the same helper, or a new one
  EXPECT_EQ(again.numberoftetrahedra, tets);
}

}  // namespace
