// Test support: runs a program on a pseudo-terminal, as a user at a terminal would,
// to drive the interactive session: send keys, wait for text to appear, read the screen.
#pragma once
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

namespace geovm::test {

class PtySession {
 public:
  // Starts `argv[0]` with `argv` on a new pseudo-terminal, in `cwd`, with `env` added
  // to the environment (e.g. "HOME=/tmp/x").
  PtySession(const std::vector<std::string>& argv, const std::string& cwd,
             const std::vector<std::string>& env = {}) {
    struct winsize ws = {24, 100, 0, 0};
    pid_ = forkpty(&fd_, nullptr, nullptr, &ws);
    if (pid_ == 0) {
      if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
      for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
      setenv("TERM", "dumb", 1);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~PtySession() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }

  void send(const std::string& keys) {
    size_t off = 0;
    while (off < keys.size()) {
      ssize_t n = write(fd_, keys.data() + off, keys.size() - off);
      if (n <= 0) break;
      off += size_t(n);
    }
  }
  void sendLine(const std::string& line) { send(line + "\r"); }

  // Reads until `text` appears in the output after position `from_` (then moves past
  // it) or the timeout expires. Returns whether it appeared.
  bool waitFor(const std::string& text, double seconds = 10) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      size_t at = out_.find(text, from_);
      if (at != std::string::npos) {
        from_ = at + text.size();
        return true;
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                      end - std::chrono::steady_clock::now())
                      .count();
      if (left <= 0 || !readSome(int(left))) return out_.find(text, from_) != std::string::npos;
    }
  }

  // Waits for the program to exit; returns its exit status (-1 on timeout or signal).
  int wait(double seconds = 10) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      int status;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        while (readSome(50)) {
        }
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      readSome(50);
    }
    return -1;
  }

  // Waits until the program has put the terminal in raw (non-canonical) mode, as a line
  // editor does once it shows its prompt: keys sent before would be handled by the
  // terminal itself. (On Linux the master side reports the slave's settings.)
  bool waitForRawMode(double seconds = 10) { return waitForMode(true, seconds); }

  void interrupt() { kill(pid_, SIGINT); }
  const std::string& output() const { return out_; }
  // The output read since the last successful waitFor (the text before the match).
  std::string since(size_t pos) const { return out_.substr(pos); }
  size_t mark() const { return from_; }

 private:
  bool waitForMode(bool raw, double seconds) {
    auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      struct termios t;
      if (tcgetattr(fd_, &t) == 0 && bool(t.c_lflag & ICANON) != raw) return true;
      readSome(10);
    }
    return false;
  }

  bool readSome(int timeoutMs) {
    struct pollfd p = {fd_, POLLIN, 0};
    if (poll(&p, 1, timeoutMs) <= 0) return false;
    char buf[4096];
    ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) return false;
    out_.append(buf, size_t(n));
    return true;
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  std::string out_;
  size_t from_ = 0;
};

}  // namespace geovm::test
