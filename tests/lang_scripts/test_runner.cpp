// The runner against one session: chunks compiled and run one after another share the
// variables and macros (what the REPL needs), errors carry their location, and the
// session's option database is what scripts read and write.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang/runner.h"
#include "stdlib/session.h"

namespace geovm {
namespace {

struct RunnerTest : ::testing::Test {
  Log log;
  std::vector<std::string> out;
  stdlib::Session session{log};
  lang::Runner runner{session.vm, log};
  RunnerTest() {
    log.setSink([this](std::string_view line, bool) { out.emplace_back(line); });
  }
};

TEST_F(RunnerTest, ChunksShareState) {
  runner.runString("x = 20; Macro twice x *= 2; Return", "<line 1>");
  runner.runString("x += 1;", "<line 2>");
  runner.runString("Call twice; Printf(\"%g\", x);", "<line 3>");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "42");
  EXPECT_EQ(session.vm.lookup("x")->num(), 42);
}

TEST_F(RunnerTest, ErrorsNameTheChunkAndLine) {
  runner.runString("a = 1;", "<line 1>");
  try {
    runner.runString("b = a +\n  c;", "<line 2>");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.loc().file, "<line 2>");
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_STREQ(e.what(), "Unknown variable 'c'");
  }
  runner.runString("Printf(\"%g\", a);", "<line 3>");  // the VM is still usable
  EXPECT_EQ(out.back(), "1");
}

TEST_F(RunnerTest, OptionsAreTheSessionDatabase) {
  session.options.setNumber("Mesh.Algorithm", 8);
  runner.runString("Printf(\"%g\", Mesh.Algorithm); Mesh.ElementOrder = 2;", "<s>");
  EXPECT_EQ(out.back(), "8");
  EXPECT_EQ(session.options.number("Mesh.ElementOrder"), 2);
}

TEST_F(RunnerTest, SyntaxErrorsAreReportedOnce) {
  EXPECT_THROW(runner.runString("x = ;", "<bad>"), lang::SyntaxErrorReported);
  EXPECT_EQ(log.errorCount(), 1);
}

}  // namespace
}  // namespace geovm
