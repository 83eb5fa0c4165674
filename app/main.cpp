// geovm's entry point: parses the command line and hands it to the driver.
#include <cstdio>

#include "app/cli.h"
#include "app/driver.h"
#include "common/log.h"

int main(int argc, char** argv) {
  geovm::Log log;
  geovm::CommandLine cl;
  std::string error;
  if (!geovm::parseCommandLine(argc, argv, cl, error)) {
    log.error(error);
    return 1;
  }
  return geovm::runDriver(cl, log);
}
