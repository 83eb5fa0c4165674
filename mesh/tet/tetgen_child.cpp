// TetGen run in a child process (see tetgen_child.h for why): the geovm-tetgen helper
// started by posix_spawn when it is installed beside the executable, else a fork. The
// child sends one frame through a pipe: kind, code, length, then the bytes (the result, or
// a message); tetgen_wire.h packs them.
#define TETLIBRARY
#include "mesh/tet/tetgen_child.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "common/source_loc.h"
#include "mesh/tet/tetgen_wire.h"

extern char** environ;

namespace geovm::mesh {
namespace {

using tetwire::FrameHeader;
static_assert(ChildOutcome::Ok == 0 && ChildOutcome::Threw == 1 && ChildOutcome::ThrewInt == 2,
              "tetwire::runAndSendFrame's kinds");

// The child's side: runs work, sends the frame, leaves without running any exit handler
// or flushing the (copied) stdio buffers of the parent.
[[noreturn]] void childMain(int fd, int errFd, pid_t parent,
                            const std::function<std::vector<char>()>& work) {
  // The child dies with its parent (a killed or interrupted geovm leaves no TetGen
  // running); if the parent is already gone, it stops at once.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  // Ctrl-C in a terminal reaches the whole process group: the parent decides.
  ::signal(SIGINT, SIG_IGN);
  struct rlimit noCore = {0, 0};
  setrlimit(RLIMIT_CORE, &noCore);  // a crash must not spend time writing a core file
  // A crash kills the child by its signal whatever handlers the parent installed (the
  // sanitizers' among them), so the parent reports it the same way in every build.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
  const int devnull = ::open("/dev/null", O_WRONLY);
  if (devnull >= 0) ::dup2(devnull, STDOUT_FILENO);
  if (errFd >= 0) ::dup2(errFd, STDERR_FILENO);
  const bool ok = tetwire::runAndSendFrame(fd, work);
  _exit(ok ? 0 : 120);
}

// The last non-empty line of what the child wrote to the memory file errFd (at most 300
// bytes of it), without its line end.
std::string lastLine(int errFd) {
  if (errFd < 0) return {};
  const off_t end = ::lseek(errFd, 0, SEEK_END);
  if (end <= 0) return {};
  char buf[4096];
  const off_t from = end > off_t(sizeof buf) ? end - off_t(sizeof buf) : 0;
  const ssize_t n = ::pread(errFd, buf, size_t(end - from), from);
  if (n <= 0) return {};
  std::string text(buf, size_t(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  const size_t nl = text.find_last_of('\n');
  if (nl != std::string::npos) text.erase(0, nl + 1);
  if (text.size() > 300) text.resize(300);
  return text;
}

// The outcome of a child that sent `frame` (0 when it runs on) and ended with `status`;
// `tail` is the last line it wrote to stderr.
ChildOutcome decodeOutcome(std::vector<char>& frame, int status, std::string tail) {
  ChildOutcome o;
  o.stderrTail = std::move(tail);
  FrameHeader h{};
  const bool whole = frame.size() >= sizeof h && (std::memcpy(&h, frame.data(), sizeof h), true) &&
                     frame.size() == sizeof h + h.size;
  if (WIFSIGNALED(status)) {
    o.kind = ChildOutcome::Crashed, o.signaled = true, o.code = WTERMSIG(status);
    o.message = fmt::format("signal {}, {}", o.code, strsignal(o.code));
  } else if (!whole || WEXITSTATUS(status) != 0) {
    // exit() called inside the work (TetGen built without TETLIBRARY exits with its
    // error code): the same as an int thrown.
    o.kind = ChildOutcome::ThrewInt, o.code = WEXITSTATUS(status);
    if (o.code == 0 || o.code == 120) {
      o.kind = ChildOutcome::Crashed;
      o.message = fmt::format("exited with status {} without a result", o.code);
    }
  } else {
    o.kind = ChildOutcome::Kind(h.kind), o.code = h.code;
    frame.erase(frame.begin(), frame.begin() + long(sizeof h));
    if (o.kind == ChildOutcome::Threw)
      o.message.assign(frame.begin(), frame.end());
    else
      o.data = std::move(frame);
  }
  return o;
}

// Reads the child's frame from fd (closed here) to its end, then waits for the child.
int collect(int fd, pid_t pid, std::vector<char>& frame) {
  tetwire::readAll(fd, frame);
  ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

std::string tetgenHelperPath() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return {};
  std::string dir(buf, size_t(n));
  dir.erase(dir.find_last_of('/') == std::string::npos ? 0 : dir.find_last_of('/'));
  for (const std::string& p : {dir + "/geovm-tetgen", dir + "/../lib/geovm/geovm-tetgen"})
    if (::access(p.c_str(), X_OK) == 0) return p;
  return {};
}

namespace {

// Sends all of [p, p+n) on socket fd without SIGPIPE; false when the peer is gone.
bool sendAll(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n) {
    const ssize_t w = ::send(fd, c, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w, n -= size_t(w);
  }
  return true;
}

// Waits for process pid to end; its status.
int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace

TetgenRunner::~TetgenRunner() { stop(); }

// The helper's descriptor 3 is one end of a socket pair: requests in, frames out. Its
// stderr goes to a memory file, its stdin and stdout to /dev/null. posix_spawn does not
// copy geovm's address space (a fork of a process with OCCT loaded cost more than TetGen
// itself: page tables, then copy-on-write faults in both processes).
bool TetgenRunner::start() {
  const std::string path = tetgenHelperPath();
  if (path.empty()) return false;
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) return false;
  errFd_ = ::memfd_create("geovm-tetgen-stderr", MFD_CLOEXEC);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (errFd_ >= 0) posix_spawn_file_actions_adddup2(&fa, errFd_, STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 3);
  const std::string parent = std::to_string(::getpid());
  char* argv[] = {const_cast<char*>(path.c_str()), const_cast<char*>(parent.c_str()), nullptr};
  std::fflush(nullptr);
  const int rc = posix_spawn(&pid_, path.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(sv[1]);
  fd_ = sv[0];
  if (rc != 0) {
    pid_ = -1;
    stop();
    return false;
  }
  return true;
}

void TetgenRunner::stop() {
  if (fd_ >= 0) ::close(fd_);  // the helper reads the end of its requests and leaves
  if (pid_ > 0) waitFor(pid_);
  if (errFd_ >= 0) ::close(errFd_);
  fd_ = errFd_ = -1, pid_ = -1;
}

bool TetgenRunner::request(const std::vector<char>& input, ChildOutcome& out) {
  if (noHelper_ || (pid_ < 0 && !start())) return noHelper_ = true, false;
  if (errFd_ >= 0 && ::ftruncate(errFd_, 0) == 0) ::lseek(errFd_, 0, SEEK_SET);
  const uint64_t n = input.size();
  std::vector<char> frame(sizeof(FrameHeader));
  FrameHeader h{};
  const bool whole = sendAll(fd_, &n, sizeof n) && sendAll(fd_, input.data(), input.size()) &&
                     tetwire::readExact(fd_, frame.data(), frame.size()) &&
                     (std::memcpy(&h, frame.data(), sizeof h), frame.resize(sizeof h + h.size),
                      tetwire::readExact(fd_, frame.data() + sizeof h, h.size));
  if (whole) {
    out = decodeOutcome(frame, 0, lastLine(errFd_));
    return true;
  }
  // The helper ended: crashed, or could not start (status 127, a library missing: then
  // TetGen runs in a fork, as without a helper).
  ::close(fd_);
  fd_ = -1;
  const int status = waitFor(pid_);
  pid_ = -1;
  std::string tail = lastLine(errFd_);
  stop();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return noHelper_ = true, false;
  frame.clear();
  out = decodeOutcome(frame, status, std::move(tail));
  return true;
}

void TetgenRunner::tetrahedralize(const char* switches, tetgenio& in, tetgenio& out, int volume) {
  tetgenbehavior b;
  std::string sw(switches);
  if (!b.parse_commandline(sw.data())) throw ScriptError("internal error: bad TetGen switches");
  ChildOutcome o;
  if (!request(tetwire::packInput(switches, in), o))
    o = runInChild([&] {
      tetgenio result;
      ::tetrahedralize(&b, &in, &result, nullptr, nullptr);
      return tetwire::packOutput(result);
    });
  checkTetgenOutcome(o, volume);
  tetwire::unpackOutput(o.data, out);
}

ChildOutcome runInChild(const std::function<std::vector<char>()>& work) {
  int fds[2];
  if (::pipe(fds) != 0)
    throw ScriptError(fmt::format("cannot create a pipe: {}", std::strerror(errno)));
  std::fflush(nullptr);  // nothing buffered may be written again by the child
  // The child's stderr goes to a memory file the parent reads after it ends (no pipe to
  // drain while it runs); without one (memfd_create refused) it stays the parent's.
  const int errFd = ::memfd_create("geovm-tetgen-stderr", MFD_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    if (errFd >= 0) ::close(errFd);
    throw ScriptError(fmt::format("cannot start a child process: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], errFd, parent, work);
  }
  ::close(fds[1]);
  std::vector<char> frame;
  const int status = collect(fds[0], pid, frame);
  std::string tail = lastLine(errFd);
  if (errFd >= 0) ::close(errFd);
  return decodeOutcome(frame, status, std::move(tail));
}

void checkTetgenOutcome(const ChildOutcome& o, int volume) {
  switch (o.kind) {
    case ChildOutcome::Ok: return;
    case ChildOutcome::Crashed:
      throw ScriptError(fmt::format(
          "3D meshing of volume {} failed: TetGen crashed ({}{}; does its boundary mesh "
          "intersect itself?)",
          volume, o.message, o.stderrTail.empty() ? "" : ": " + o.stderrTail));
    case ChildOutcome::Threw:
      throw ScriptError(fmt::format("3D meshing of volume {} failed: {}", volume, o.message));
    case ChildOutcome::ThrewInt: {
      const int code = o.code;
      const char* why = code == 1   ? "out of memory"
                        : code == 3 ? "the boundary mesh intersects itself"
                        : code == 4 || code == 5
                            ? "the boundary mesh has very close or overlapping facets"
                            : "the boundary mesh could not be recovered";
      throw ScriptError(
          fmt::format("3D meshing of volume {} failed: {} (TetGen error {})", volume, why, code));
    }
  }
}

void tetrahedralizeInChild(const char* switches, tetgenio& in, tetgenio& out, int volume,
                           TetgenRunner* runner) {
  if (runner) return runner->tetrahedralize(switches, in, out, volume);
  TetgenRunner once;
  once.tetrahedralize(switches, in, out, volume);
}

}  // namespace geovm::mesh
