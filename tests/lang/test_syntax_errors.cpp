// Broken scripts (tests/lang/syntax/*.geo): each states its expected error in its first
// line, `// expect error line L, column C: MESSAGE`; `geovm -check_syntax` must exit
// with status 1 and print exactly "Error   : 'FILE', line L, column C: MESSAGE", then
// the source line and a caret under column C.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace fs = std::filesystem;
using namespace geovm::test;

TEST(SyntaxErrors, BrokenScriptsAreRejectedWhereStated) {
  std::string dir = std::string(GEOVM_SOURCE_DIR) + "/tests/lang/syntax";
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".geo" || e.path().extension() == ".pos") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 40u);
  std::regex expect(R"(^// expect error line (\d+), column (\d+): (.*)$)");
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    std::smatch m;
    ASSERT_TRUE(std::regex_match(first, m, expect)) << f << ": bad first line: " << first;
    int line = std::stoi(m[1]), col = std::stoi(m[2]);
    std::string msg = m[3];
    auto r = run(geovmBin() + " -check_syntax '" + f + "'");
    EXPECT_EQ(r.status, 1) << f;
    std::istringstream err(r.err);
    std::string l1, l2, l3;
    std::getline(err, l1);
    std::getline(err, l2);
    std::getline(err, l3);
    EXPECT_EQ(l1, "Error   : '" + f + "', line " + std::to_string(line) + ", column " +
                      std::to_string(col) + ": " + msg)
        << f;
    // The source line, then a caret under the column.
    std::ifstream src(f);
    std::string s;
    for (int i = 0; i < line; ++i) std::getline(src, s);
    EXPECT_EQ(l2, s) << f;
    EXPECT_EQ(l3.size(), size_t(col)) << f;
    EXPECT_EQ(l3.empty() ? ' ' : l3.back(), '^') << f;
  }
}
