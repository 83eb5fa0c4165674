// The process's memory budget (see memory_limit.h).
#include "common/memory_limit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define GEOVM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GEOVM_ASAN 1
#endif
#endif

namespace geovm {

uint64_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? uint64_t(pages) * uint64_t(size) : 0;
}

bool setMemoryLimit(uint64_t bytes, std::string& error) {
#ifdef GEOVM_ASAN
  (void)bytes, (void)error;
  return true;
#else
  struct rlimit current {};
  if (getrlimit(RLIMIT_DATA, &current) != 0) {
    error = std::strerror(errno);
    return false;
  }
  rlim_t want = bytes ? rlim_t(bytes) : RLIM_INFINITY;
  // An unprivileged process cannot raise its hard limit: the lower of the two then.
  if (current.rlim_max != RLIM_INFINITY && (want == RLIM_INFINITY || want > current.rlim_max))
    want = current.rlim_max;
  struct rlimit next {
    want, current.rlim_max
  };
  if (setrlimit(RLIMIT_DATA, &next) != 0) {
    error = std::strerror(errno);
    return false;
  }
  return true;
#endif
}

}  // namespace geovm
