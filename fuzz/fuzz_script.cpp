// libFuzzer target: a mutated script through the whole front end (lexer, parser,
// compiler) and the VM with every native of a fresh session. A run stops after a time
// budget (the VM's interrupt flag, checked at each loop iteration and macro call), so a
// runaway loop is an ordinary "Interrupted" error, while a hang inside a native or the
// compiler is a libFuzzer timeout (-timeout) and a huge allocation a malloc-limit
// finding (-malloc_limit_mb): scripts/fuzz sets both. Any exception other than the
// script's own errors escapes and is a finding too.
#include <chrono>
#include <csignal>
#include <cstdint>
#include <string_view>

#include "common/source_loc.h"
#include "fuzz/watchdog.h"
#include "lang/runner.h"
#include "stdlib/session.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1 << 16)) return 0;  // long inputs only slow the search down
  geovm::Log log;
  log.setSink([](std::string_view, bool) {});
  geovm::stdlib::Session session(log);
  geovm::lang::Runner runner(session.vm, log);
  volatile std::sig_atomic_t stop = 0;
  session.vm.setInterruptFlag(&stop);
  geovm::fuzz::Watchdog watchdog(stop, std::chrono::milliseconds(500));
  try {
    runner.runString(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.geo");
  } catch (const geovm::ScriptError&) {
  } catch (const geovm::lang::SyntaxErrorReported&) {
  } catch (const geovm::vm::ScriptExit&) {
  }
  return 0;
}
