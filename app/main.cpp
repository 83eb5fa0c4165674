// geovm's entry point: parses the command line and hands it to the driver.
#include <csignal>
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

#include "app/cli.h"
#include "app/driver.h"
#include "common/huge_pages.h"
#include "common/log.h"
#include "common/memory_limit.h"

namespace {

void* heapHead = nullptr;  // never freed (see tuneAllocator)

// Meshing allocates and frees large flat arrays again and again (triangulation, nodes,
// elements, output buffers). By default glibc hands big freed blocks back to the kernel,
// and the next allocation pays for fresh zeroed pages again (about 7% of a 2D meshing
// run); keeping freed memory in the process's heap avoids that. The heap's next 64 MiB
// are then advised transparent huge pages: a model of 20,000 curves or a mesh's node
// arrays fill them with a few dozen page faults instead of thousands (page faults are
// slow on the shared virtual machine: a third of points.geo's run before this).
void tuneAllocator() {
#if defined(__GLIBC__)
  constexpr std::uintptr_t kHuge = geovm::kHugePageSize;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  // A block reaching from the heap's free top to just below the next 2 MiB boundary
  // makes glibc grow the heap by 64 MiB more; it is kept for good (untouched, it costs
  // no memory), so that every later allocation is above the boundary, and the heap's
  // bookkeeping writes stay below it: a 2 MiB range with one small page already mapped
  // would never get a huge page.
  const auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t top = brk - mallinfo2().keepcost;
  std::uintptr_t boundary = (brk + kHuge - 1) / kHuge * kHuge;
  if (boundary - brk < 4096) boundary += kHuge;
  heapHead = std::malloc(boundary - top - 64);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0)) / kHuge * kHuge;
  if (heapHead && end > boundary)
    geovm::adviseHugePages(reinterpret_cast<void*>(boundary), end - boundary);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  tuneAllocator();
  // Every line reaches a pipe or a file as it is printed (a CI log, `| tee`, a run killed
  // by a timeout), as on a terminal.
  std::setvbuf(stdout, nullptr, _IOLBF, 1 << 16);
  // A full disk or a file size limit (RLIMIT_FSIZE) makes a write fail with an error
  // geovm reports (the previous output file kept) instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  geovm::Log log;
  geovm::CommandLine cl;
  std::string error;
  if (!geovm::parseCommandLine(argc, argv, cl, error)) {
    log.error(error);
    return 1;
  }
  // A runaway allocation is an "Out of memory" error, not the kernel's OOM killer.
  const uint64_t budget = cl.maxMemoryMB ? *cl.maxMemoryMB << 20 : geovm::physicalMemoryBytes();
  if (!geovm::setMemoryLimit(budget, error)) {
    log.errorf("Cannot set the memory limit (-max_memory): {}", error);
    return 1;
  }
  return geovm::runDriver(cl, log);
}
