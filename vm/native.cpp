// The declarations of the natives the compiler emits (vm/internal_natives.def) and the
// start-up check that the host registered each of them (see native.h, vm.h).
#include "vm/native.h"

#include <fmt/format.h>

#include "vm/vm.h"

namespace geovm::vm {

namespace {

constexpr InternalNativeSpec kInternal[] = {
#define GEOVM_INTERNAL_NATIVE(id, name, minArgs, maxArgs, shape) \
  {name, minArgs, maxArgs, ArgShape::shape},
#include "vm/internal_natives.def"
#undef GEOVM_INTERNAL_NATIVE
};
static_assert(std::size(kInternal) == size_t(InternalNative::COUNT_));

}  // namespace

const InternalNativeSpec& internalNative(InternalNative id) { return kInternal[size_t(id)]; }

// One line per internal native that is not registered, or registered with another arity.
std::vector<std::string> VM::checkInternalNatives() const {
  std::vector<std::string> problems;
  for (const InternalNativeSpec& s : kInternal) {
    int i = findNative(s.name);
    if (i < 0) {
      problems.push_back(
          fmt::format("the native '{}' that the compiler calls is not registered", s.name));
      continue;
    }
    const NativeReg& r = natives_[i];
    if (r.minArgs != s.minArgs || r.maxArgs != s.maxArgs)
      problems.push_back(
          fmt::format("the native '{}' takes {}..{} arguments, the compiler passes {}..{}", s.name,
                      r.minArgs, r.maxArgs, s.minArgs, s.maxArgs));
  }
  return problems;
}

}  // namespace geovm::vm
