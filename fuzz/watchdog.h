// A time budget for a fuzz input: sets the VM's interrupt flag after `budget` unless
// destroyed first, so a runaway script loop ends as an ordinary "Interrupted" error.
#pragma once
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <thread>

namespace geovm::fuzz {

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

}  // namespace geovm::fuzz
