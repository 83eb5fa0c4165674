// geovm-tetgen: runs one TetGen tetrahedralisation for geovm (mesh/tet/tetgen_child.cpp
// starts it with posix_spawn, so that geovm's address space is not copied by a fork).
// Descriptor 3 is a socket to geovm: each request is a length (8 bytes) and TetGen's
// switches and input packed (tetgen_wire.h), each answer one frame; the helper leaves at
// the end of the requests. argv[1] is geovm's process id: the helper dies with it.
#define TETLIBRARY
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <tetgen.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/tet/tetgen_wire.h"

int main(int argc, char** argv) {
  using namespace geovm::mesh;
  // Killed with geovm (if geovm is already gone, stop at once); Ctrl-C is geovm's to
  // decide; a crash writes no core file.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (argc < 2 || ::getppid() != pid_t(std::atol(argv[1]))) ::_exit(1);
  ::signal(SIGINT, SIG_IGN);
  struct rlimit noCore = {0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
  for (;;) {
    uint64_t n = 0;
    std::vector<char> input;
    if (!tetwire::readExact(3, &n, sizeof n)) ::_exit(0);
    input.resize(n);
    if (!tetwire::readExact(3, input.data(), n)) ::_exit(0);
    const bool ok = tetwire::runAndSendFrame(3, [&] {
      std::string switches;
      tetgenio in, out;
      tetwire::unpackInput(input, switches, in);
      tetgenbehavior b;
      if (!b.parse_commandline(switches.data()))
        throw std::runtime_error("internal error: bad TetGen switches");
      tetrahedralize(&b, &in, &out, nullptr, nullptr);
      return tetwire::packOutput(out);
    });
    if (!ok) ::_exit(120);
  }
}
