// The driver (see driver.h): version and help, input checks, then each input file
// in order, the -N batch meshing and the output, as gmsh does on its command line.
#include "app/driver.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "app/version.h"
#include "lang/parser.h"

namespace geovm {
namespace {

// True if `path` can be opened for reading; otherwise logs why.
bool checkReadable(const std::string& path, Log& log) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    log.errorf("Cannot open file '{}': {}", path, std::strerror(errno));
    return false;
  }
  char c;
  in.read(&c, 1);  // a directory opens but cannot be read
  if (in.bad()) {
    log.errorf("Cannot read file '{}'", path);
    return false;
  }
  return true;
}

std::string extensionOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

// -check_syntax and -dump_ast: parse every input file and run nothing. Returns 1 if
// any file has a syntax error.
int checkSyntax(const CommandLine& cl, Log& log) {
  int status = 0;
  for (const auto& f : cl.files) {
    if (!lang::isScriptFile(f)) continue;  // a data file (mesh, MSH post format)
    auto program = lang::parseFile(f, log);
    if (!program) {
      status = 1;
      continue;
    }
    if (cl.dumpAst) std::fputs(lang::dumpAst(*program).c_str(), stdout);
  }
  return status;
}

}  // namespace

int runDriver(const CommandLine& cl, Log& log) {
  if (cl.verbosity) log.setVerbosity(*cl.verbosity);
  if (!cl.logFile.empty() && !log.openLogFile(cl.logFile)) {
    log.errorf("Cannot open log file '{}': {}", cl.logFile, std::strerror(errno));
    return 1;
  }
  if (cl.showHelp) {
    std::fputs(usageText().c_str(), stdout);
    return 0;
  }
  if (cl.showVersion) {
    std::printf("%s\n", GEOVM_GMSH_VERSION);
    return 0;
  }
  if (cl.showInfo) {
    std::printf("Version       : %s (geovm %s)\n", GEOVM_GMSH_VERSION, GEOVM_VERSION);
    std::printf("License       : see the geovm README\n");
    std::printf("Build OS      : Linux64\n");
    std::printf("Build options : 64Bit Eigen Fmt Re2c Lemon TetGen\n");
    return 0;
  }

  for (const auto& f : cl.files)
    if (!checkReadable(f, log)) return 1;
  if (cl.checkSyntax || cl.dumpAst) return checkSyntax(cl, log);

  bool stdinIsTerminal = isatty(0);
  if (cl.files.empty() && cl.strings.empty() && (cl.repl || stdinIsTerminal)) {
    log.error("The interactive session (REPL) is not implemented yet");
    return 1;
  }

  for (const auto& f : cl.files) {
    std::string ext = extensionOf(f);
    (void)ext;
    log.errorf("Cannot run '{}': running scripts is not implemented yet", f);
    return 1;
  }
  return log.errorCount() ? 1 : 0;
}

}  // namespace geovm
