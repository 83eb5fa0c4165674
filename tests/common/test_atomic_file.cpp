// Tests of atomic output: nothing appears under the final name before commit(), and
// an abandoned write leaves neither a partial file nor a temporary one.
#include <gtest/gtest.h>

#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "common/atomic_file.h"

using namespace geovm;

namespace {
std::string makeTempDir() {
  char tmpl[] = "/tmp/geovm-atomic-XXXXXX";
  return mkdtemp(tmpl);
}
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
int entries(const std::string& dir) {
  int n = 0;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d))
    if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++n;
  closedir(d);
  return n;
}
}  // namespace

TEST(AtomicFile, CommitRenames) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  AtomicFile f;
  ASSERT_TRUE(f.open(path));
  f.write("$MeshFormat\n");
  EXPECT_NE(access(path.c_str(), F_OK), 0) << "final name must not exist before commit";
  EXPECT_EQ(entries(dir), 1);
  ASSERT_TRUE(f.commit());
  EXPECT_EQ(slurp(path), "$MeshFormat\n");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicFile, AbandonLeavesOldContent) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  ASSERT_EQ(writeFileAtomically(path, "old"), "");
  {
    AtomicFile f;
    ASSERT_TRUE(f.open(path));
    f.write("half-writ");
  }  // destroyed without commit, as when an error interrupts a writer
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1);
}

TEST(AtomicFile, AppendKeepsExistingContent) {
  std::string dir = makeTempDir(), path = dir + "/log.txt";
  ASSERT_EQ(writeFileAtomically(path, "a\n"), "");
  ASSERT_EQ(writeFileAtomically(path, "b\n", true), "");
  EXPECT_EQ(slurp(path), "a\nb\n");
}

TEST(AtomicFile, UnwritableFolderIsAnError) {
  AtomicFile f;
  EXPECT_FALSE(f.open("/nonexistent-folder-geovm/out.msh"));
  EXPECT_NE(f.error().find("cannot create '/nonexistent-folder-geovm/out.msh'"), std::string::npos);
}
