// geovm's entry point: parses the command line and hands it to the driver.
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

#include "app/cli.h"
#include "app/driver.h"
#include "common/log.h"

namespace {

void* heapHead = nullptr;  // never freed (see tuneAllocator)

// Meshing allocates and frees large flat arrays again and again (triangulation, nodes,
// elements, output buffers). By default glibc hands big freed blocks back to the kernel,
// and the next allocation pays for fresh zeroed pages again (about 7% of a 2D meshing
// run); keeping freed memory in the process's heap avoids that. The heap's first 64 MiB
// are then advised transparent huge pages: a model of 20,000 curves or a mesh's node
// arrays fill them with a few dozen page faults instead of thousands (page faults are
// slow on the shared virtual machine: a third of points.geo's run before this).
void tuneAllocator() {
#if defined(__GLIBC__)
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  // A first large block grows the heap by 64 MiB more than it needs; freed, it stays.
  void* probe = std::malloc(16 << 20);
  const auto begin = (reinterpret_cast<std::uintptr_t>(probe) + kHuge - 1) / kHuge * kHuge;
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0)) / kHuge * kHuge;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(probe);
  // The next allocations are carved from where the probe was: a block kept for good
  // covers the part below the first huge page (left untouched, it costs no memory).
  const std::size_t head = begin - reinterpret_cast<std::uintptr_t>(probe);
  if (end > begin && head > 64) heapHead = std::malloc(head - 32);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  tuneAllocator();
  geovm::Log log;
  geovm::CommandLine cl;
  std::string error;
  if (!geovm::parseCommandLine(argc, argv, cl, error)) {
    log.error(error);
    return 1;
  }
  return geovm::runDriver(cl, log);
}
