// libFuzzer target: post-processing data files. The input is written to a file and merged
// into a fresh session as a command-line file is: as an MSH file with its $NodeData /
// $ElementData / $ElementNodeData views when it starts with '$', as a .pos file (parsed
// views, ASCII or binary bodies, decoded from the mapped file) otherwise. A merged view
// is then saved back in the parsed format, so the arrays it built are walked once more.
// Anything but the scripts' own errors escaping is a finding; a runaway decode is a
// libFuzzer timeout, a huge allocation a malloc-limit finding (scripts/fuzz sets both).

#include <chrono>
#include <csignal>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/source_loc.h"
#include "fuzz/temp_input.h"
#include "fuzz/watchdog.h"
#include "lang/runner.h"
#include "stdlib/session.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 18)) return 0;  // long inputs only slow the search down
  bool msh = size > 0 && data[0] == '$';
  geovm::fuzz::TempInput input("geovm_fuzz_views_", msh ? ".msh" : ".pos", data, size);
  geovm::fuzz::TempInput output("geovm_fuzz_views_", "_out.pos", nullptr, 0);
  if (!input.ok()) return 0;
  const std::string& in = input.path();
  const std::string& out = output.path();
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
  return 0;
}
