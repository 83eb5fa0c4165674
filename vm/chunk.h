// A chunk of bytecode: the instructions of one script file or one macro body, its
// constant pool, the macro bodies defined in it, and a line table that gives every
// instruction its source file, line and column. Also the disassembler
// (geovm -dump_bytecode).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/source_loc.h"
#include "vm/value.h"

namespace geovm::vm {

enum class Op : uint32_t {
#define OP(name, nops, effect, doc) name,
#include "vm/opcodes.def"
#undef OP
  COUNT_
};

// Number of operand words of an opcode, and its name.
int operandCount(Op op);
const char* opName(Op op);

// Bit 31 of a global-slot or macro-name operand: the name is popped from the stack.
constexpr uint32_t kDynamicSlot = 0x80000000u;
// The variable operand of a For loop without a loop variable.
constexpr uint32_t kNoVariable = 0xffffffffu;

struct Chunk {
  std::string name;  // "<main>" for a file, the macro's name for a body
  std::string file;  // the source file, as the user named it
  std::vector<uint32_t> code;
  std::vector<Value> constants;                  // added through addConstant/addStringConstant only
  std::vector<std::shared_ptr<Chunk>> children;  // macro bodies defined in this chunk
  int numRegisters = 0;                          // loop registers (3 per nested For)
  // The text of the file, for the plain view bodies decoded from it once when they run
  // (post.ViewDataFile): the compiler sets wantsText, the runner hands its buffer over.
  bool wantsText = false;
  std::shared_ptr<const void> textOwner;
  std::string_view text;

  struct LinePos {
    uint32_t offset;  // first word of the instruction
    int line, column;
  };
  std::vector<LinePos> lines;  // one entry per instruction, by increasing offset

  // Appends an instruction at the given source position; returns its offset.
  uint32_t emit(Op op, int line, int column);
  void operand(uint32_t w) { code.push_back(w); }
  uint32_t addConstant(Value v);
  uint32_t addStringConstant(const std::string& s);  // shares equal strings

 private:
  // Where each distinct constant already is, so that adding one is O(1) (a chunk of a
  // 200,000-line script has as many constants): numbers by bit pattern, strings by text.
  std::unordered_map<uint64_t, uint32_t> numberIndex_;
  std::unordered_map<std::string, uint32_t> stringIndex_;

 public:
  // Source position of the instruction at (or containing) `offset`.
  SourceLoc locAt(uint32_t offset) const;
};

// Names the global slots and natives in a disassembly (the VM knows them).
struct Names {
  virtual ~Names() = default;
  virtual std::string slot(uint32_t slot) const = 0;
  virtual std::string native(uint32_t index) const = 0;
};

// Readable listing of `chunk` and its macro bodies; `source` (the file's lines, may be
// empty) interleaves the source lines. Used by -dump_bytecode and the golden tests.
std::string disassemble(const Chunk& chunk, const std::vector<std::string>& source,
                        const Names* names = nullptr);

}  // namespace geovm::vm
