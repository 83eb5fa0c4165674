// Every .geo and .pos script of the shared conformance corpus (Gmsh's tutorials,
// examples and benchmarks) must parse; benchmarks/misc/loops_includes/c.geo, whose line 3
// is a deliberate syntax error, must be rejected there. Also runs `geovm -check_syntax`
// on a few of them end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "lang/parser.h"
#include "support/process.h"

namespace fs = std::filesystem;
using namespace geovm;

namespace {

const std::string kCorpus = std::string(GEOVM_SHARED_DIR) + "/conformance/corpus";
const std::string kDeliberate = "benchmarks/misc/loops_includes/c.geo";

std::vector<std::string> corpusScripts() {
  std::vector<std::string> files;
  if (!fs::is_directory(kCorpus)) return files;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".geo" || ext == ".pos")) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(Corpus, EveryScriptParses) {
  auto files = corpusScripts();
  ASSERT_GT(files.size(), 300u) << "corpus not found under " << kCorpus;
  int parsed = 0;
  bool sawDeliberate = false;
  for (const auto& f : files) {
    if (!lang::isScriptFile(f)) continue;  // MSH-format post-processing data
    Log log;
    std::string errors;
    log.setSink([&](std::string_view line, bool) { errors += std::string(line) + "\n"; });
    auto p = lang::parseFile(f, log);
    bool deliberate =
        f.size() > kDeliberate.size() &&
        f.compare(f.size() - kDeliberate.size(), kDeliberate.size(), kDeliberate) == 0;
    if (deliberate) {
      sawDeliberate = true;
      EXPECT_EQ(p, nullptr) << f;
      EXPECT_NE(errors.find("', line 3, column"), std::string::npos) << errors;
      continue;
    }
    EXPECT_NE(p, nullptr) << errors;
    if (p) {
      ++parsed;
      EXPECT_GT(p->body.size, 0u) << f;
    }
  }
  EXPECT_GT(parsed, 300);
  if (!sawDeliberate) std::cout << "note: " << kDeliberate << " is not in this corpus\n";
}

// `geovm -check_syntax` over the whole corpus in one run (the deliberate error aside).
TEST(Corpus, CheckSyntaxOverTheCorpus) {
  auto files = corpusScripts();
  ASSERT_GT(files.size(), 300u);
  std::string cmd = test::geovmBin() + " -check_syntax";
  for (const auto& f : files)
    if (f.find(kDeliberate) == std::string::npos) cmd += " '" + f + "'";
  auto r = test::run(cmd);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(Corpus, CheckSyntaxCommandLine) {
  std::string t1 = kCorpus + "/tutorials/t1.geo";
  std::string v1 = kCorpus + "/tutorials/view1.pos";
  auto r = test::run(test::geovmBin() + " -check_syntax '" + t1 + "' '" + v1 + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  auto d = test::run(test::geovmBin() + " -dump_ast '" + t1 + "'");
  EXPECT_EQ(d.status, 0) << d.err;
  EXPECT_NE(d.out.find("Command \"Plane Surface\""), std::string::npos);
}
