// geovm's entry point: parses the command line and hands it to the driver.
#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "app/cli.h"
#include "app/driver.h"
#include "common/log.h"

namespace {

// Meshing allocates and frees large flat arrays again and again (triangulation, nodes,
// elements, output buffers). By default glibc hands big freed blocks back to the kernel,
// and the next allocation pays for fresh zeroed pages again (about 7% of a 2D meshing
// run); keeping freed memory in the process's heap avoids that.
void tuneAllocator() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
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
