// Tests of atomic output: nothing appears under the final name before commit(), and
// an abandoned write leaves neither a partial file nor a temporary one.
#include <gtest/gtest.h>

#include <dirent.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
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
  EXPECT_EQ(entries(dir), 0) << "the temporary is unnamed (O_TMPFILE) until commit";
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

// A replaced file keeps its permissions (a private 0600 mesh stays private).
TEST(AtomicFile, ReplacedFileKeepsItsMode) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  ASSERT_EQ(writeFileAtomically(path, "old"), "");
  ASSERT_EQ(chmod(path.c_str(), 0600), 0);
  ASSERT_EQ(writeFileAtomically(path, "new"), "");
  struct stat st;
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(slurp(path), "new");
}

// A read-only file is refused (even for root) and left as it was.
TEST(AtomicFile, ReadOnlyFileIsRefused) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  ASSERT_EQ(writeFileAtomically(path, "old"), "");
  ASSERT_EQ(chmod(path.c_str(), 0444), 0);
  EXPECT_EQ(writeFileAtomically(path, "new"), "cannot write '" + path + "': the file is read-only");
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1);
}

// A file with another hard link is rewritten in place: both names see the new content.
TEST(AtomicFile, HardLinksAreKept) {
  std::string dir = makeTempDir(), a = dir + "/a.msh", b = dir + "/b.msh";
  ASSERT_EQ(writeFileAtomically(a, "old"), "");
  ASSERT_EQ(link(a.c_str(), b.c_str()), 0);
  ASSERT_EQ(writeFileAtomically(a, "new content"), "");
  EXPECT_EQ(slurp(b), "new content");
  struct stat st;
  ASSERT_EQ(stat(a.c_str(), &st), 0);
  EXPECT_EQ(st.st_nlink, 2u);
  EXPECT_EQ(entries(dir), 2);
}

// A writer killed before commit (SIGKILL: nothing can clean up) leaves the old file and
// no temporary beside it.
TEST(AtomicFile, KilledWriterLeavesNothing) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  ASSERT_EQ(writeFileAtomically(path, "old"), "");
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    AtomicFile f;
    if (!f.open(path)) _exit(2);
    f.write(std::string(1 << 20, 'x'));
    std::fflush(f.file());
    raise(SIGKILL);
    _exit(3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1);
}

// A full disk (here the file size limit, with SIGXFSZ ignored as geovm's main does) is
// an error at commit: the old file is intact and no temporary is left.
TEST(AtomicFile, FullDiskIsAnErrorAndKeepsTheOldFile) {
  std::string dir = makeTempDir(), path = dir + "/out.msh";
  ASSERT_EQ(writeFileAtomically(path, "old"), "");
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    rlimit lim{1 << 16, 1 << 16};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::string err = writeFileAtomically(path, std::string(1 << 20, 'x'));
    _exit(err.find("error while writing '" + path + "'") == 0 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the write must fail with an error";
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(dir), 1);
}
