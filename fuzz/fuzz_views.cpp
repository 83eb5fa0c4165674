// libFuzzer target: post-processing data files. The input is written to a file and merged
// into a fresh session as a command-line file is: as an MSH file with its $NodeData /
// $ElementData / $ElementNodeData views when it starts with '$', as a .pos file (parsed
// views, ASCII or binary bodies, decoded from the mapped file) otherwise. A merged view
// is then saved back in the parsed format, so the arrays it built are walked once more.
// Anything but the scripts' own errors escaping is a finding; a runaway decode is a
// libFuzzer timeout, a huge allocation a malloc-limit finding (scripts/fuzz sets both).
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "common/source_loc.h"
#include "fuzz/watchdog.h"
#include "lang/runner.h"
#include "stdlib/session.h"

namespace {

std::string tempPath(const char* ext) {
  return "/tmp/geovm_fuzz_views_" + std::to_string(::getpid()) + ext;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 18)) return 0;  // long inputs only slow the search down
  bool msh = size > 0 && data[0] == '$';
  std::string in = tempPath(msh ? ".msh" : ".pos"), out = tempPath("_out.pos");
  if (std::FILE* f = std::fopen(in.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  geovm::Log log;
  log.setSink([](std::string_view, bool) {});
  geovm::stdlib::Session session(log);
  geovm::lang::Runner runner(session.vm, log);
  volatile std::sig_atomic_t stop = 0;  // a script in the .pos file gets the same budget
  session.vm.setInterruptFlag(&stop);
  geovm::fuzz::Watchdog watchdog(stop, std::chrono::milliseconds(500));
  try {
    runner.mergeFile(in);
    runner.runString("If (PostProcessing.NbViews > 0) Save View[0] \"" + out + "\"; EndIf",
                     "fuzz_save.geo");
  } catch (const geovm::ScriptError&) {
  } catch (const geovm::lang::SyntaxErrorReported&) {
  } catch (const geovm::vm::ScriptExit&) {
  }
  std::remove(in.c_str());
  std::remove(out.c_str());
  return 0;
}
