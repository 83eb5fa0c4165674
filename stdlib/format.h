// Printf and Sprintf formatting as Gmsh does it: a C format string applied to a list of
// values, one conversion per value. A format without any '%' followed by numbers prints
// the numbers as " [0]1 [1]2 ...". Integer conversions (%d, %i, %x, %c...) get the value
// converted to an integer (Gmsh passes the raw double, which prints garbage).
#pragma once
#include <span>
#include <string>

#include "vm/value.h"

namespace geovm::stdlib {

// Formats `args` (numbers, lists of numbers flattened, strings for %s) with `format`.
// Throws ScriptError "<command>: N extra arguments" / "<command>: too few arguments".
std::string formatValues(const std::string& format, std::span<const vm::Value> args,
                         const char* command);

}  // namespace geovm::stdlib
