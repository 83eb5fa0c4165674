// libFuzzer target: a mutated script through the whole front end (lexer, parser,
// compiler) and the VM with every native of a fresh session. A run stops after a time
// budget (the VM's interrupt flag, checked at each loop iteration and macro call), so a
// runaway loop is an ordinary "Interrupted" error, while a hang inside a native or the
// compiler is a libFuzzer timeout (-timeout) and a huge allocation a malloc-limit
// finding (-malloc_limit_mb): scripts/fuzz sets both. Any exception other than the
// script's own errors escapes and is a finding too.
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <mutex>
#include <string_view>
#include <thread>

#include "common/source_loc.h"
#include "lang/runner.h"
#include "stdlib/session.h"

namespace {

// Sets `flag` after `budget` unless destroyed first.
class Watchdog {
 public:
  Watchdog(volatile std::sig_atomic_t& flag, std::chrono::milliseconds budget)
      : thread_([this, &flag, budget] {
          std::unique_lock lock(m_);
          if (!cv_.wait_for(lock, budget, [this] { return done_; })) flag = 1;
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(m_);
      done_ = true;
    }
    cv_.notify_one();
    thread_.join();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 16)) return 0;  // long inputs only slow the search down
  geovm::Log log;
  log.setSink([](std::string_view, bool) {});
  geovm::stdlib::Session session(log);
  geovm::lang::Runner runner(session.vm, log);
  volatile std::sig_atomic_t stop = 0;
  session.vm.setInterruptFlag(&stop);
  Watchdog watchdog(stop, std::chrono::milliseconds(500));
  try {
    runner.runString(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.geo");
  } catch (const geovm::ScriptError&) {
  } catch (const geovm::lang::SyntaxErrorReported&) {
  } catch (const geovm::vm::ScriptExit&) {
  }
  return 0;
}
