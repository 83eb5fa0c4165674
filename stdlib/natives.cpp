// Every native table, listed in one place, and the argument helpers (see natives.h).
#include "stdlib/natives.h"

#include <fmt/format.h>

#include <stdexcept>

#include "stdlib/model_binding.h"
#include "stdlib/post_binding.h"
#include "stdlib/session.h"

namespace geovm::stdlib {

void registerAllNatives(vm::VM& vm) {
  vm.registerNatives(mathNatives());
  vm.registerNatives(listNatives());
  vm.registerNatives(stringNatives());
  vm.registerNatives(commandNatives());
  // Geometry and mesh commands (stdlib/model_binding.h).
  vm.registerNatives(geoNatives());
  vm.registerNatives(meshAttributeNatives());
  vm.registerNatives(geoQueryNatives());
  vm.registerNatives(fieldNatives());
  vm.registerNatives(meshEditNatives());
  vm.registerNatives(levelsetNatives());
  vm.registerNatives(partitionNatives());
  vm.registerNatives(structNatives());
  vm.registerNatives(postNatives());  // views and their commands (stdlib/post_natives.cpp)
  // Last: the OpenCASCADE natives take over geometry command names and call the
  // built-in ones without SetFactory("OpenCASCADE").
  vm.registerNatives(occNatives());
  checkCompilerNatives(vm);
}

// The natives the compiler emits (vm/internal_natives.def) must all be in the tables
// above with their declared arity: a renamed or missing one stops geovm at start-up.
void checkCompilerNatives(const vm::VM& vm) {
  std::vector<std::string> problems = vm.checkInternalNatives();
  if (!problems.empty()) throw NativeTableError(std::move(problems));
}

NativeTableError::NativeTableError(std::vector<std::string> p)
    : std::runtime_error("Internal error: the native tables do not match vm/internal_natives.def"),
      problems(std::move(p)) {}

int reportNativeTableError(const NativeTableError& e, Log& log) {
  log.error(std::string(e.what()) + ":");
  for (const std::string& p : e.problems) log.error(p);
  return 1;
}

double argNum(std::span<vm::Value> a, size_t i, const char* fn) { return vm::toNumber(a[i], fn); }

std::string argStr(std::span<vm::Value> a, size_t i, const char* fn) {
  const vm::Value& v = a[i];
  if (v.isStrList()) {
    std::string s;
    for (size_t k = 0; k < v.strList().size(); ++k) s += (k ? "\n" : "") + v.strList()[k];
    return s;
  }
  return vm::toString(v, fn);
}

}  // namespace geovm::stdlib
