// Chunks (see chunk.h): emission helpers, the line table and the disassembler.
#include "vm/chunk.h"

#include <cstring>

#include <fmt/format.h>

#include <algorithm>

namespace geovm::vm {
namespace {

struct OpInfo {
  const char* name;
  int operands;
};

constexpr OpInfo kOps[] = {
#define OP(name, nops, effect, doc) {#name, nops},
#include "vm/opcodes.def"
#undef OP
};

const char* kAssignOps[] = {"=", "+=", "-=", "*=", "/="};

std::string constantText(const Value& v) {
  switch (v.type()) {
    case Type::Num: return fmt::format("{}", v.num());
    case Type::Str: return fmt::format("\"{}\"", v.str());
    case Type::NumList: {
      const auto& l = v.numList();
      if (l.size() > 8) return fmt::format("{{{} numbers}}", l.size());
      std::string s;
      for (double d : l) s += fmt::format("{}{}", s.empty() ? "" : ", ", d);
      return "{" + s + "}";
    }
    case Type::StrList: return fmt::format("{{{} strings}}", v.strList().size());
    default: return "nil";
  }
}

std::string slotText(uint32_t g, const Names* names) {
  if (g == kNoVariable) return "-";
  if (g & kDynamicSlot) return "<dynamic>";
  return names ? fmt::format("{} ({})", g, names->slot(g)) : fmt::format("{}", g);
}

// The operands of one instruction, explained.
std::string operandText(const Chunk& c, Op op, const uint32_t* w, uint32_t next,
                        const Names* names) {
  auto off = [&](uint32_t x) { return fmt::format("-> {}", int64_t(next) + int32_t(x)); };
  switch (op) {
    case Op::CONST: return fmt::format("{} ; {}", w[0], constantText(c.constants[w[0]]));
    case Op::GET:
    case Op::GET_LIST:
    case Op::GET_INDEX:
    case Op::GET_SUBLIST:
    case Op::GET_SIZE:
    case Op::EXISTS:
    case Op::UNDEFINE: return slotText(w[0], names);
    case Op::ASSIGN:
      return fmt::format("{} {}{}", slotText(w[0], names), w[2] ? "[] " : "", kAssignOps[w[1]]);
    case Op::APPEND: return fmt::format("{} n={}", slotText(w[0], names), w[1]);
    case Op::ASSIGN_INDEX:
    case Op::ASSIGN_ITEMS: return fmt::format("{} {}", slotText(w[0], names), kAssignOps[w[1]]);
    case Op::JUMP:
    case Op::JUMP_FALSE: return off(w[0]);
    case Op::JUMP_CMP_K:
      return fmt::format("unless {} {} {}", opName(Op(w[0])), constantText(c.constants[w[1]]),
                         off(w[2]));
    case Op::FOR_INIT:
    case Op::FOR_NEXT: return fmt::format("r{} {} {}", w[0], slotText(w[1], names), off(w[2]));
    case Op::DEF_MACRO: return fmt::format("{} ; {}", w[0], constantText(c.constants[w[0]]));
    case Op::CALL_MACRO:
      if (w[0] & kDynamicSlot) return "<dynamic>";
      return fmt::format("{} ; {}", w[0], constantText(c.constants[w[0]]));
    case Op::OPT_SET: return fmt::format("{} view={} {}", w[0], w[1], kAssignOps[w[2]]);
    case Op::OPT_GET: return fmt::format("{} view={}", w[0], w[1]);
    case Op::CALL_NATIVE:
      if (names)
        return fmt::format("{} argc={}", names->native(w[0]),
                           w[1]);  // no index: goldens stay stable
      break;
    case Op::ADD_K:
    case Op::SUB_K:
    case Op::MUL_K:
    case Op::DIV_K:
    case Op::EQ_K:
    case Op::NE_K:
    case Op::LT_K:
    case Op::LE_K:
    case Op::GT_K:
    case Op::GE_K: return fmt::format("{} ; {}", w[0], constantText(c.constants[w[0]]));
    case Op::FAIL: return fmt::format("{} ; {}", w[0], constantText(c.constants[w[0]]));
    default: break;
  }
  std::string s;
  for (int i = 0; i < operandCount(op); ++i) s += fmt::format("{}{}", i ? " " : "", w[i]);
  return s;
}

void disassembleInto(std::string& out, const Chunk& c, const std::vector<std::string>& source,
                     const Names* names) {
  out += fmt::format("== {} ({}, {} registers) ==\n", c.name, c.file, c.numRegisters);
  int lastLine = -1, lastColumn = -1;
  size_t li = 0;
  for (uint32_t pc = 0; pc < c.code.size();) {
    while (li + 1 < c.lines.size() && c.lines[li + 1].offset <= pc) ++li;
    int line = li < c.lines.size() ? c.lines[li].line : 0;
    int column = li < c.lines.size() ? c.lines[li].column : 0;
    if (line != lastLine && line > 0 && line <= int(source.size()))
      out += fmt::format("     {:>4} | {}\n", line, source[line - 1]);
    Op op = Op(c.code[pc]);
    uint32_t next = pc + 1 + operandCount(op);
    std::string pos =
        line != lastLine || column != lastColumn ? fmt::format("{}:{}", line, column) : "";
    lastLine = line, lastColumn = column;
    std::string text = fmt::format("{:04} {:>7} {:<13} {}", pc, pos, opName(op),
                                   operandText(c, op, &c.code[pc + 1], next, names));
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
    pc = next;
  }
  for (const auto& child : c.children) {
    out += "\n";
    disassembleInto(out, *child, source, names);
  }
}

}  // namespace

int operandCount(Op op) { return kOps[uint32_t(op)].operands; }
const char* opName(Op op) { return kOps[uint32_t(op)].name; }

uint32_t Chunk::emit(Op op, int line, int column) {
  uint32_t at = uint32_t(code.size());
  code.push_back(uint32_t(op));
  if (lines.empty() || lines.back().line != line || lines.back().column != column)
    lines.push_back({at, line, column});
  return at;
}

uint32_t Chunk::addConstant(Value v) {
  if (!v.isNum()) {
    constants.push_back(std::move(v));
    return uint32_t(constants.size() - 1);
  }
  uint64_t bits;  // the bit pattern tells 0 from -0, as the interpreter must
  double x = v.num();
  std::memcpy(&bits, &x, sizeof bits);
  auto [it, fresh] = numberIndex_.try_emplace(bits, uint32_t(constants.size()));
  if (fresh) constants.push_back(std::move(v));
  return it->second;
}

uint32_t Chunk::addStringConstant(const std::string& s) {
  auto [it, fresh] = stringIndex_.try_emplace(s, uint32_t(constants.size()));
  if (fresh) constants.push_back(Value::makeStr(s));
  return it->second;
}

SourceLoc Chunk::locAt(uint32_t offset) const {
  SourceLoc loc;
  loc.file = file;
  auto it = std::upper_bound(lines.begin(), lines.end(), offset,
                             [](uint32_t o, const LinePos& p) { return o < p.offset; });
  if (it != lines.begin()) {
    --it;
    loc.line = it->line;
    loc.column = it->column;
  }
  return loc;
}

std::string disassemble(const Chunk& chunk, const std::vector<std::string>& source,
                        const Names* names) {
  std::string out;
  disassembleInto(out, chunk, source, names);
  return out;
}

}  // namespace geovm::vm
