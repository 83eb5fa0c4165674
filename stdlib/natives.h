// The per-module native tables and the helpers natives share to read their arguments.
// registerAllNatives (natives.cpp) lists every table in one place.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "common/paths.h"
#include "vm/native.h"
#include "vm/vm.h"

namespace geovm::stdlib {

std::span<const vm::NativeReg> mathNatives();     // Sin, Sqrt, Atan2, Rand, Abs...
std::span<const vm::NativeReg> listNatives();     // Unique, LinSpace, Find, ListFromFile...
std::span<const vm::NativeReg> stringNatives();   // StrCat, Sprintf, StrSub, DirName...
std::span<const vm::NativeReg> commandNatives();  // Printf, Error, Exit, DefineConstant...
std::span<const vm::NativeReg> structNatives();   // Struct, members, DimNameSpace, NameStruct
// Throws NativeTableError (stdlib/session.h) with what vm.checkInternalNatives() finds wrong
// (called by registerAllNatives once every table is registered, so by Session's constructor).
void checkCompilerNatives(const vm::VM& vm);
// The tag of structure `name`, for a structure's name read as a variable.
bool structTag(vm::VM& vm, const std::string& name, vm::Value& out);

// Argument helpers: the number / string at position i, with "Name: ..." errors.
double argNum(std::span<vm::Value> a, size_t i, const char* fn);
// A string argument; a list of strings (Str(a, b)) is joined with newlines.
std::string argStr(std::span<vm::Value> a, size_t i, const char* fn);

}  // namespace geovm::stdlib
