// -dump_ast golden tests: each tests/lang/ast/NAME.geo (or .pos) is parsed and its tree
// compared with NAME.ast. Set GEOVM_UPDATE_GOLDEN=1 to rewrite the .ast files (then
// review the diff).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lang/parser.h"
#include "support/process.h"

namespace fs = std::filesystem;
using namespace geovm;

TEST(AstGolden, DumpsMatch) {
  std::string dir = std::string(GEOVM_SOURCE_DIR) + "/tests/lang/ast";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".geo" || e.path().extension() == ".pos") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);
  bool update = std::getenv("GEOVM_UPDATE_GOLDEN") != nullptr;
  for (const auto& f : files) {
    Log log;
    std::string errors;
    log.setSink([&](std::string_view line, bool) { errors += std::string(line) + "\n"; });
    auto p = lang::parseString(test::readFile(f.string()), f.filename().string(), log);
    ASSERT_NE(p, nullptr) << errors;
    std::string got = lang::dumpAst(*p);
    fs::path golden = f;
    golden.replace_extension(".ast");
    if (update) {
      std::ofstream(golden) << got;
      continue;
    }
    EXPECT_EQ(got, test::readFile(golden.string())) << "golden mismatch for " << f;
  }
}
