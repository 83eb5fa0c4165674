// Test support: runs a command through the shell and captures its exit status and
// its output (stdout and stderr separately), for end-to-end tests of the geovm binary.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace geovm::test {

struct RunResult {
  int status = -1;  // exit status, or -1 if the command did not exit normally
  std::string out, err;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string tempDir() {
  char tmpl[] = "/tmp/geovm-test-XXXXXX";
  return mkdtemp(tmpl);
}

// Runs `cmd` with `sh -c` in `cwd` (if not empty), stdin from /dev/null unless `input` is given.
inline RunResult run(const std::string& cmd, const std::string& cwd = "",
                     const std::string* input = nullptr) {
  std::string dir = tempDir();
  std::string full = cmd + " >" + dir + "/out 2>" + dir + "/err";
  if (input) {
    std::ofstream(dir + "/in") << *input;
    full += " <" + dir + "/in";
  } else {
    full += " </dev/null";
  }
  if (!cwd.empty()) full = "cd '" + cwd + "' && " + full;
  int raw = std::system(full.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readFile(dir + "/out");
  r.err = readFile(dir + "/err");
  std::system(("rm -rf '" + dir + "'").c_str());
  return r;
}

// The geovm binary under test, quoted for the shell.
inline std::string geovmBin() { return std::string("'") + GEOVM_BIN + "'"; }

}  // namespace geovm::test
