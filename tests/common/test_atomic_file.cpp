// Tests of atomic output: nothing appears under the final name before commit(), and
// an abandoned write leaves neither a partial file nor a temporary one.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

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

// A target that is not a regular file (a pipe here, /dev/null in practice) is written
// in place: renaming over it would replace the device or pipe by a plain file.
TEST(AtomicFile, PipeIsWrittenInPlace) {
  std::string dir = makeTempDir();
  std::string fifo = dir + "/pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  ASSERT_EQ(writeFileAtomically(fifo, "through the pipe"), "");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st;
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(entries(dir), 1);  // no temporary file left beside it
  unlink(fifo.c_str());
  rmdir(dir.c_str());
}

// A symbolic link keeps pointing to the (new) file.
TEST(AtomicFile, SymlinkStaysALink) {
  std::string dir = makeTempDir();
  ASSERT_EQ(writeFileAtomically(dir + "/real.msh", "old"), "");
  ASSERT_EQ(symlink("real.msh", (dir + "/link.msh").c_str()), 0);
  ASSERT_EQ(writeFileAtomically(dir + "/link.msh", "new"), "");
  struct stat lst;
  ASSERT_EQ(lstat((dir + "/link.msh").c_str(), &lst), 0);
  EXPECT_TRUE(S_ISLNK(lst.st_mode));
  EXPECT_EQ(slurp(dir + "/real.msh"), "new");
  EXPECT_EQ(entries(dir), 2);
  unlink((dir + "/link.msh").c_str());
  unlink((dir + "/real.msh").c_str());
  rmdir(dir.c_str());
}
