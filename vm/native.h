// The native-function interface: C++ functions the scripts call by name (built-in
// functions, string functions, commands). Each module declares a table of NativeReg
// (like Lua's luaL_Reg); stdlib/natives.cpp lists the tables and registers them in
// the VM; the compiler looks a name up once and the bytecode calls it by index. The
// natives the compiler emits by itself are declared once in vm/internal_natives.def.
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

// How the compiler lays out a native's arguments (the argument-shape convention).
//
// Values      the values of the call, in order (a script function, most commands).
// Attributes  leading values, then (name, value) pairs: ONELAB attributes
//             (DefineConstant, DefineNumber[v, Name "x", ...]) or structure members.
// Variable    no arguments: the compiler calls it where the script reads the
//             predefined variable of that name (Cpu, newp...).
// Descriptor  a module command: "geo.<phrase>", "mesh.<phrase>" or "post.<phrase>" (the first
//             of them that is registered), found by the command's phrase. Its arguments are the
//             values of the command's parts in source order and, last, a string constant,
//             the shape descriptor, which says what each value is (encoded by
//             lang/compiler_commands.cpp, decoded by stdlib/command_args.h). The
//             descriptor is a list of tokens separated by '|':
//
//   P<phrase>          the canonical phrase
//   M<mode>            0 statement (result dropped), 1 value (a list of tags or numbers),
//                      2 nested in another command's block (a list of dim,tag pairs)
//   T<s>  A<s>  R<s>  N<s>  L<s>
//                      tags, args, rhs, operands, further lists; <s> is '=' for one value
//                      (the part's items flattened into one list) or a count n of values
//                      (one per item, when items are strings or braced lists); A* is {:}
//   O<k>               the assignment operator: 1 '=', 2 '+=', 3 '-='
//   W<word>            the identifier argument
//   [ ... ]            a block; inside it, items:
//     I<kind><s>       an item with a list (<s> as above, always a count: the items
//                      keep their structure) or I<kind>* ({:}) or I<kind>-
//                      (no list); an item word follows as its own token w<word>
//     D[ ... ]         Duplicata with its items
//     X<phrase>        a nested command: one value, its (dim, tag) list (mode 2)
//   K<name><s>         a trailing clause and its arguments (name never ends in a digit
//                      or '=')
//
// Example (tests/lang/bytecode/commands.geo): `out[] = Extrude {0, 1, 0} { Curve{1};
// Layers{{2, 3}, {0.5, 1}}; Recombine; };` passes ({0, 1, 0}, 1, {2, 3}, {0.5, 1},
// "PExtrude|M1|A=|[|ICurve1|ILayers2|IRecombine-|]").
enum class ArgShape { Values, Attributes, Variable, Descriptor };

// The natives the compiler emits, by name in vm/internal_natives.def.
enum class InternalNative {
#define GEOVM_INTERNAL_NATIVE(id, name, minArgs, maxArgs, shape) id,
#include "vm/internal_natives.def"
#undef GEOVM_INTERNAL_NATIVE
  COUNT_
};

struct InternalNativeSpec {
  const char* name;
  int minArgs;
  int maxArgs;  // -1: any number
  ArgShape shape;
};

// The declaration of an internal native (vm/internal_natives.def).
const InternalNativeSpec& internalNative(InternalNative id);

}  // namespace geovm::vm
