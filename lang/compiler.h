// The bytecode compiler: turns a parsed Program (lang/ast.h) into a vm::Chunk, once.
// Variables, natives and options are resolved against the VM the chunk will run on
// (so chunks compiled one after another share the VM's state: files, -string code, the
// REPL). Loops and conditionals become jumps; macro bodies become child chunks; Include
// and Merge are instructions (the file is compiled when the statement runs). Constant
// subexpressions are folded. Every instruction records its file, line and column.
#pragma once
#include <memory>

#include "lang/ast.h"
#include "vm/chunk.h"
#include "vm/vm.h"

namespace geovm::lang {

// Compiles `program` for `vm`. Throws ScriptError (with a location) for what cannot be
// compiled, e.g. an unknown function.
std::shared_ptr<vm::Chunk> compile(const Program& program, vm::VM& vm);

}  // namespace geovm::lang
