// Deterministic work sharing for General.NumThreads (-nt N): a loop over [0, n) cut into
// `threads` contiguous ranges of (nearly) equal length, the first on the calling thread
// and each other on a thread of its own, joined before returning. The body writes each
// item's result into that item's own slot and the caller combines the slots in item
// order afterwards, so that results never depend on the number of threads. The body
// must only read shared state (no caches, no logging). An exception thrown in a range
// is rethrown here, the first range's first.
#pragma once
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace geovm {

// Calls body(begin, end) on the ranges; runs it once on [0, n) when threads <= 1 or
// when n is below `grain` (too little work to be worth a thread).
template <class Body>
void parallelFor(int threads, size_t n, size_t grain, Body&& body) {
  if (threads <= 1 || n < grain || n < size_t(threads)) {
    if (n) body(size_t(0), n);
    return;
  }
  const size_t parts = size_t(threads);
  std::vector<std::exception_ptr> errors(parts);
  auto run = [&](size_t part) {
    try {
      body(n * part / parts, n * (part + 1) / parts);
    } catch (...) {
      errors[part] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(parts - 1);
  for (size_t part = 1; part < parts; ++part) pool.emplace_back(run, part);
  run(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace geovm
