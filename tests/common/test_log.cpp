// Tests of the logger: Gmsh's prefixes, verbosity filtering, locations, error counts.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/log.h"

using namespace geovm;

namespace {
struct Captured {
  std::vector<std::string> out, err;
};
void capture(Log& log, Captured& c) {
  log.setSink(
      [&c](std::string_view line, bool isErr) { (isErr ? c.err : c.out).emplace_back(line); });
}
}  // namespace

TEST(Log, PrefixesAndStreams) {
  Log log;
  Captured c;
  capture(log, c);
  log.info("reading");
  log.warning("careful");
  log.error("bad");
  log.direct("hello 3");
  ASSERT_EQ(c.out.size(), 2u);
  EXPECT_EQ(c.out[0], "Info    : reading");
  EXPECT_EQ(c.out[1], "hello 3");
  ASSERT_EQ(c.err.size(), 2u);
  EXPECT_EQ(c.err[0], "Warning : careful");
  EXPECT_EQ(c.err[1], "Error   : bad");
  EXPECT_EQ(log.errorCount(), 1);
  EXPECT_EQ(log.warningCount(), 1);
}

TEST(Log, VerbosityFiltersButStillCounts) {
  Log log;
  Captured c;
  capture(log, c);
  log.setVerbosity(1);
  log.info("hidden");
  log.warning("hidden too");
  log.direct("hidden Printf");
  log.error("shown");
  EXPECT_TRUE(c.out.empty());
  ASSERT_EQ(c.err.size(), 1u);
  EXPECT_EQ(log.errorCount(), 1);
  EXPECT_EQ(log.warningCount(), 1);
  log.setVerbosity(3);
  log.direct("Printf shown");
  log.info("info hidden at 3");
  ASSERT_EQ(c.out.size(), 1u);
  EXPECT_EQ(c.out[0], "Printf shown");
  log.setVerbosity(0);
  log.error("silent");
  EXPECT_EQ(c.err.size(), 1u);
  EXPECT_EQ(log.errorCount(), 2);
}

TEST(Log, ErrorWithLocation) {
  Log log;
  Captured c;
  capture(log, c);
  log.error(SourceLoc{"file.geo", 12, 5}, "syntax error near 'Pint'");
  log.error(SourceLoc{"a.geo", 3, 0}, "no column");
  log.error(SourceLoc{}, "nowhere");
  ASSERT_EQ(c.err.size(), 3u);
  EXPECT_EQ(c.err[0], "Error   : 'file.geo', line 12, column 5: syntax error near 'Pint'");
  EXPECT_EQ(c.err[1], "Error   : 'a.geo', line 3: no column");
  EXPECT_EQ(c.err[2], "Error   : nowhere");
}

TEST(Log, FormattedVariants) {
  Log log;
  Captured c;
  capture(log, c);
  log.infof("{} nodes, {} elements", 4, 2);
  log.errorf("Unknown point {} in line {}", 7, 3);
  EXPECT_EQ(c.out.at(0), "Info    : 4 nodes, 2 elements");
  EXPECT_EQ(c.err.at(0), "Error   : Unknown point 7 in line 3");
}

TEST(Log, ScriptErrorKeepsFirstKnownLocation) {
  ScriptError e("index out of range");
  e.setLocIfUnknown(SourceLoc{"x.geo", 2, 3});
  e.setLocIfUnknown(SourceLoc{"y.geo", 9, 9});
  EXPECT_EQ(e.loc().file, "x.geo");
  EXPECT_EQ(formatLoc(e.loc()), "'x.geo', line 2, column 3: ");
  EXPECT_STREQ(e.what(), "index out of range");
}
