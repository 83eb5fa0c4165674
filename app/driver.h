// The driver: runs what the command line asks for (scripts, merges, batch meshing,
// output) against one session, and returns the process exit status.
#pragma once
#include "app/cli.h"
#include "common/log.h"

namespace geovm {

int runDriver(const CommandLine& cl, Log& log);

}  // namespace geovm
