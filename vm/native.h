// The native-function interface: C++ functions the scripts call by name (built-in
// functions, string functions, commands). Each module declares a table of NativeReg
// (like Lua's luaL_Reg); stdlib/natives.cpp lists the tables and registers them in
// the VM; the compiler looks a name up once and the bytecode calls it by index.
#pragma once
#include <span>

#include "vm/value.h"

namespace geovm::vm {

class VM;

// A native gets the VM (vm.host() is the session) and its arguments, and returns its
// result (a Value() for commands that return nothing). Errors are thrown as
// ScriptError without a location; the VM adds the location of the call.
using NativeFn = Value (*)(VM& vm, std::span<Value> args);

struct NativeReg {
  const char* name;
  int minArgs;
  int maxArgs;  // -1: any number
  NativeFn fn;
};

}  // namespace geovm::vm
