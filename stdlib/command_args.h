// Decoding the arguments of module-command natives. The compiler (lang/compiler_commands.cpp)
// calls "geo.<phrase>" / "mesh.<phrase>" with the values of the command's parts in
// source order and, last, a shape descriptor string that says which value is what
// (the token list is documented beside NativeReg in vm/native.h). decodeCommand
// turns that into a CommandArgs: parts as spans of values, blocks of items, clauses.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/entities.h"
#include "vm/value.h"

namespace geovm::stdlib {

// A number used as a tag or a count: truncated toward zero, as Gmsh's (int) casts
// (Point(2.7) is point 2); NaN or a value outside the int range is an error naming
// `what` (it wrapped around before: Point(1e10) made point 1410065408).
int toInt(double d, const char* what);

// One part of a command: the values of its items ('flat' when the items were folded
// into one list by the compiler).
struct Part {
  std::span<const vm::Value> values;
  bool present = false;
  bool flat = false;
  bool all = false;  // {:}

  bool empty() const;
  // Every number of the part, flattened (strings are an error naming `what`).
  std::vector<double> nums(const char* what) const;
  std::vector<int> ints(const char* what) const;
  // The i-th item as written (separate parts only; a flat part has its list as item 0).
  const vm::Value& item(size_t i) const { return values[i]; }
  size_t size() const { return values.size(); }
};

struct Item {
  std::string_view kind;  // "Point", "Physical Surface", "Layers", "Duplicata", ...
  Part list;
  std::string_view word;
  std::vector<Item> nested;           // Duplicata: its items
  const vm::Value* result = nullptr;  // a nested command: its (dim, tag) pairs
  bool duplicata = false;
};
using ItemBlock = std::vector<Item>;

struct ClausePart {
  std::string_view name;
  Part args;
};

struct CommandArgs {
  std::string_view phrase;
  int mode = 0;  // 0 statement, 1 value, 2 nested (return (dim, tag) pairs)
  Part tags, args, rhs, operands, lists;
  int op = 0;  // 0 none, 1 '=', 2 '+=', 3 '-='
  std::string_view word;
  std::vector<ItemBlock> blocks;
  std::vector<ClausePart> clauses;

  const ClausePart* clause(std::string_view name) const;
  bool hasClause(std::string_view name) const { return clause(name) != nullptr; }
};

// Decodes a native's arguments (the descriptor is the last one). Throws ScriptError on
// a malformed descriptor (a compiler bug).
CommandArgs decodeCommand(std::span<const vm::Value> args);

// The dimension of an entity word ("Point" 0, "Curve"/"Line" 1, "Surface" 2, "Volume" 3),
// or -1.
int dimOfWord(std::string_view word);

}  // namespace geovm::stdlib
