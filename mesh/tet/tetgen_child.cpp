// TetGen run in a forked child process (see tetgen_child.h for why). The child sends one
// frame through a pipe: kind, code, length, then the bytes (the result, or a message).
#define TETLIBRARY
#include "mesh/tet/tetgen_child.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

#include "common/source_loc.h"

namespace geovm::mesh {
namespace {

struct FrameHeader {
  int32_t kind, code;
  uint64_t size;
};

// Writes all of [p, p+n) to fd; false when the pipe failed.
bool writeAll(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n) {
    const ssize_t w = ::write(fd, c, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w, n -= size_t(w);
  }
  return true;
}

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
  FrameHeader h{ChildOutcome::Ok, 0, 0};
  std::vector<char> bytes;
  try {
    bytes = work();
  } catch (int code) {
    h.kind = ChildOutcome::ThrewInt, h.code = code;
  } catch (const std::exception& e) {
    h.kind = ChildOutcome::Threw;
    bytes.assign(e.what(), e.what() + std::strlen(e.what()));
  } catch (...) {
    h.kind = ChildOutcome::Threw;
    const char* what = "unknown exception";
    bytes.assign(what, what + std::strlen(what));
  }
  if (h.kind == ChildOutcome::ThrewInt) bytes.clear();
  h.size = bytes.size();
  const bool ok = writeAll(fd, &h, sizeof h) && writeAll(fd, bytes.data(), bytes.size());
  _exit(ok ? 0 : 120);
}

// Appends the raw bytes of n values of T.
template <class T>
void put(std::vector<char>& b, const T* v, size_t n) {
  if (!n) return;
  // resize + memcpy, not insert(): GCC 12 reports a bogus overflow for the inlined insert.
  const size_t at = b.size();
  b.resize(at + n * sizeof(T));
  std::memcpy(b.data() + at, v, n * sizeof(T));
}

// Reads n values of T at `pos` into a new[] array (TetGen's tetgenio frees with delete[]).
template <class T>
T* take(const std::vector<char>& b, size_t& pos, size_t n) {
  if (pos + n * sizeof(T) > b.size())
    throw ScriptError("internal error: truncated TetGen output from child");
  T* a = new T[std::max<size_t>(n, 1)];
  if (n) std::memcpy(a, b.data() + pos, n * sizeof(T));
  pos += n * sizeof(T);
  return a;
}

template <class T>
T takeOne(const std::vector<char>& b, size_t& pos) {
  T* a = take<T>(b, pos, 1);
  const T v = *a;
  delete[] a;
  return v;
}

// What the callers read from TetGen's output: points, point sizes, tetrahedra, neighbours.
std::vector<char> packOutput(const tetgenio& out) {
  std::vector<char> b;
  const int counts[5] = {out.numberofpoints, out.pointmtrlist ? out.numberofpointmtrs : 0,
                         out.numberoftetrahedra, out.numberofcorners, out.neighborlist ? 1 : 0};
  put(b, counts, 5);
  put(b, out.pointlist, 3 * size_t(counts[0]));
  put(b, out.pointmtrlist, size_t(counts[0]) * size_t(counts[1]));
  put(b, out.tetrahedronlist, size_t(counts[2]) * size_t(counts[3]));
  put(b, out.neighborlist, counts[4] ? 4 * size_t(counts[2]) : 0);
  return b;
}

void unpackOutput(const std::vector<char>& b, tetgenio& out) {
  size_t pos = 0;
  int counts[5];
  for (int& c : counts) c = takeOne<int>(b, pos);
  out.numberofpoints = counts[0];
  out.pointlist = take<REAL>(b, pos, 3 * size_t(counts[0]));
  out.numberofpointmtrs = counts[1];
  if (counts[1]) out.pointmtrlist = take<REAL>(b, pos, size_t(counts[0]) * size_t(counts[1]));
  out.numberoftetrahedra = counts[2];
  out.numberofcorners = counts[3];
  out.tetrahedronlist = take<int>(b, pos, size_t(counts[2]) * size_t(counts[3]));
  if (counts[4]) out.neighborlist = take<int>(b, pos, 4 * size_t(counts[2]));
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

}  // namespace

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
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fds[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    frame.insert(frame.end(), buf, buf + r);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ChildOutcome o;
  o.stderrTail = lastLine(errFd);
  if (errFd >= 0) ::close(errFd);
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

void tetrahedralizeInChild(const char* switches, tetgenio& in, tetgenio& out, int volume) {
  tetgenbehavior b;
  std::string sw(switches);
  if (!b.parse_commandline(sw.data())) throw ScriptError("internal error: bad TetGen switches");
  const ChildOutcome o = runInChild([&] {
    tetgenio result;
    tetrahedralize(&b, &in, &result, nullptr, nullptr);
    return packOutput(result);
  });
  checkTetgenOutcome(o, volume);
  unpackOutput(o.data, out);
}

}  // namespace geovm::mesh
