// TetGen run in a child process (mesh/tet/tetgen_child.h): a crash, an int thrown (TetGen's
// error exits), an exception or exit() in the child become clear outcomes and
// ScriptErrors naming the volume; results come back intact. End to end: a script on
// which TetGen crashes (scripts/overlap.geo, a self-intersecting shell: TetGen detects
// it, then segfaults freeing its memory) gives an error and exit status 1.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "common/source_loc.h"
#include "mesh/tet/tetgen_child.h"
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

}  // namespace
