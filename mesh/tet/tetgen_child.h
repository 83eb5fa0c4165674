// Runs TetGen in a child process. TetGen 1.5 can crash the whole process on bad input
// (segmentation faults, double frees in its error paths) and reports its own errors by
// throwing an int: a crash in the child cannot take geovm down, and every failure becomes
// a ScriptError naming the volume. The child is the geovm-tetgen helper (helper/, started
// by posix_spawn: geovm's address space is not copied) when it is installed, else a
// copy-on-write fork; it sends its output back through a pipe.
#pragma once
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

class tetgenio;

namespace geovm::mesh {

// What became of work run in a child process.
struct ChildOutcome {
  enum Kind { Ok, Threw, ThrewInt, Crashed } kind = Ok;
  int code = 0;            // ThrewInt: the int thrown; Crashed: the signal, or the exit status
  bool signaled = false;   // Crashed: killed by signal `code` (else it exited with `code`)
  std::string message;     // Threw: what(); Crashed: a description
  std::string stderrTail;  // the last line the child wrote to stderr (an assertion's text)
  std::vector<char> data;  // Ok: the bytes work returned
};

// Runs `work` in a forked child; its result bytes come back in the outcome. The child
// never writes to the parent's stdout (its stdout goes to /dev/null, stdio buffers are
// flushed before the fork) and leaves by _exit, so no parent buffer is written twice;
// what it writes to stderr (TetGen's assertion text) is kept, not printed bare.
ChildOutcome runInChild(const std::function<std::vector<char>()>& work);

// Throws ScriptError("3D meshing of volume N failed: ...") unless the outcome is Ok.
void checkTetgenOutcome(const ChildOutcome& outcome, int volume);

// The geovm-tetgen helper beside the running executable, or in ../lib/geovm (an
// install); "" when there is none.
std::string tetgenHelperPath();

// The geovm-tetgen helper kept running for several tetrahedralisations (the volumes of
// one meshing run): started on the first, started again after a crash, stopped by the
// destructor. Without a helper, each runs in a fork (runInChild). One thread at a time.
class TetgenRunner {
 public:
  TetgenRunner() = default;
  TetgenRunner(const TetgenRunner&) = delete;
  TetgenRunner& operator=(const TetgenRunner&) = delete;
  ~TetgenRunner();

  // tetrahedralize(switches, in, out): on success `out` holds the points, point sizes,
  // tetrahedra and neighbours TetGen made; failures and crashes throw ScriptError naming
  // the volume.
  void tetrahedralize(const char* switches, tetgenio& in, tetgenio& out, int volume);

 private:
  bool start();
  void stop();
  // Sends the packed input, reads the frame; false when there is no helper to run it.
  bool request(const std::vector<char>& input, ChildOutcome& out);

  pid_t pid_ = -1;
  int fd_ = -1, errFd_ = -1;
  bool noHelper_ = false;
};

// TetgenRunner::tetrahedralize on `runner`, or on a runner of its own when null.
void tetrahedralizeInChild(const char* switches, tetgenio& in, tetgenio& out, int volume,
                           TetgenRunner* runner = nullptr);

}  // namespace geovm::mesh
