// The bytecode compiler (see compiler.h): statements and general commands.
// Expressions are in compiler_expr.cpp, module commands and entity queries in
// compiler_commands.cpp.
#include "lang/compiler.h"

#include <utility>

#include <fmt/format.h>

#include "lang/compiler_impl.h"

namespace geovm::lang {

using vm::Op;

std::shared_ptr<vm::Chunk> compile(const Program& program, vm::VM& vm) {
  auto chunk = std::make_shared<vm::Chunk>();
  chunk->name = "<main>";
  chunk->file = program.file;
  Compiler c(program, vm, *chunk);
  c.statements(program.body);
  if (program.body.empty())
    chunk->emit(Op::RETURN, 0, 0);  // no statement to locate it at
  else
    c.emit(Op::RETURN, program.body.back()->loc);
  return chunk;
}

Compiler::Compiler(const Program& p, vm::VM& vm, vm::Chunk& chunk)
    : prog_(p), vm_(vm), chunk_(chunk) {}

uint32_t Compiler::emit(Op op, const Loc& loc) {
  uint32_t line, col;
  prog_.lines.locate(loc.begin, line, col, lineHint_);
  return chunk_.emit(op, int(line), int(col));
}

void Compiler::emitWith(Op op, const Loc& loc, std::initializer_list<uint32_t> operands) {
  emit(op, loc);
  for (uint32_t w : operands) chunk_.operand(w);
}

uint32_t Compiler::emitJump(Op op, const Loc& loc) {
  uint32_t at = emit(op, loc);
  chunk_.operand(0);
  return at;
}

// Points the jump at `at` (its offset is its last operand) to `target`.
void Compiler::patchJump(uint32_t at, uint32_t target) {
  uint32_t end = at + 1 + vm::operandCount(Op(chunk_.code[at]));
  chunk_.code[end - 1] = uint32_t(int32_t(target) - int32_t(end));
}

uint32_t Compiler::here() const { return uint32_t(chunk_.code.size()); }

void Compiler::fail(const Loc& loc, const std::string& msg) const {
  throw ScriptError(prog_.locOf(loc), msg);
}

void Compiler::valueOrOne(const Expr* value, const Loc& loc) {
  if (value)
    expr(value);
  else
    emitWith(Op::CONST, loc, {chunk_.addConstant(1.)});
}

void Compiler::failAtRunTime(const Loc& loc, const std::string& msg) {
  emitWith(Op::FAIL, loc, {chunk_.addStringConstant(msg)});
}

void Compiler::notImplemented(const Loc& loc, std::string_view what) {
  failAtRunTime(loc, fmt::format("'{}' is not implemented yet", what));
}

void Compiler::callNative(vm::InternalNative id, uint32_t argc, const Loc& loc) {
  int i = vm_.findNative(id);
  if (i < 0) fail(loc, fmt::format("Internal error: no native '{}'", vm::internalNative(id).name));
  emitWith(Op::CALL_NATIVE, loc, {uint32_t(i), argc});
}

void Compiler::callNativeDiscard(vm::InternalNative id, uint32_t argc, const Loc& loc) {
  callNative(id, argc, loc);
  emit(Op::POP, loc);
}

void Compiler::statements(const StmtList& body) {
  for (const Stmt* s : body) statement(s);
}

void Compiler::statement(const Stmt* s) {
  switch (s->kind) {
    case Kind::Assign: assignment(*s->as<Assign>()); break;
    case Kind::IncDec: incDec(*s->as<IncDec>()); break;
    case Kind::OptionAssign: {
      const auto& a = *s->as<OptionAssign>();
      optionStore(*a.target, a.op, a.value, a.loc);
      break;
    }
    case Kind::If: ifStatement(*s->as<If>()); break;
    case Kind::For: forLoop(*s->as<For>()); break;
    case Kind::MacroDef: macroDef(*s->as<MacroDef>()); break;
    case Kind::CallMacro: {
      const auto& c = *s->as<CallMacro>();
      const VarRef* v = c.name->as<VarRef>();
      if (v && v->sub == Subscript::None && v->name.tildes().empty() && v->name.ns().empty()) {
        emitWith(Op::CALL_MACRO, c.loc, {chunk_.addStringConstant(std::string(v->name.base))});
      } else {
        if (v)
          nameString(v->name);
        else
          expr(c.name);
        emitWith(Op::CALL_MACRO, c.loc, {vm::kDynamicSlot});
      }
      break;
    }
    case Kind::Include:
      expr(s->as<Include>()->path);
      emit(Op::INCLUDE, s->loc);
      break;
    case Kind::Return: emit(Op::RETURN, s->loc); break;
    case Kind::Exit: {
      const auto& e = *s->as<Exit>();
      if (e.code) expr(e.code);
      callNativeDiscard(vm::InternalNative::CmdExit, e.code ? 1 : 0, e.loc);
      break;
    }
    case Kind::Abort: callNativeDiscard(vm::InternalNative::CmdAbort, 0, s->loc); break;
    case Kind::DefineConstant: defineConstant(*s->as<DefineConstant>()); break;
    case Kind::Print: print(*s->as<Print>()); break;
    case Kind::ViewDef: viewDefinition(*s->as<ViewDef>()); break;
    case Kind::ViewItemStmt: viewItem(s->as<ViewItemStmt>()->item); break;
    case Kind::Command: generalCommand(*s->as<Command>()); break;
    default: fail(s->loc, fmt::format("Unexpected {} statement", kindName(s->kind)));
  }
}

// x = e; l[] op= {..}; l[i] op= e; l[{..}] op= {..}
void Compiler::assignment(const Assign& a) {
  const VarRef& t = *a.target;
  int op = assignOp(a.op);
  const ListLit* items = a.value->as<ListLit>();
  if (t.sub == Subscript::All && a.op == AssignOp::Add && items && !items->items.empty() &&
      items->items.size <= 256) {  // l[] += {..}: no temporary list
    for (const Expr* e : items->items) expr(e);
    variableOp(Op::APPEND, t.name, a.loc, {items->items.size});
    return;
  }
  switch (t.sub) {
    case Subscript::None:
    case Subscript::All:
      expr(a.value);
      variableOp(Op::ASSIGN, t.name, a.loc, {uint32_t(op), t.sub == Subscript::All ? 1u : 0u});
      break;
    case Subscript::Index:
      expr(t.index);
      expr(a.value);
      variableOp(Op::ASSIGN_INDEX, t.name, a.loc, {uint32_t(op)});
      break;
    case Subscript::Indices:
      listOf(t.indices(), t.loc);
      expr(a.value);
      variableOp(Op::ASSIGN_ITEMS, t.name, a.loc, {uint32_t(op)});
      break;
  }
}

void Compiler::incDec(const IncDec& s) {
  AssignOp op = s.increment ? AssignOp::Add : AssignOp::Sub;
  if (const OptionRef* o = s.target->as<OptionRef>()) {
    optionStore(*o, op, nullptr, s.loc);  // Mesh.X++: Mesh.X += 1
    return;
  }
  const VarRef* v = s.target->as<VarRef>();
  if (!v) fail(s.loc, "'++' and '--' need a variable");
  stepVariable(*v, op, s.loc);
}

// Adds or subtracts 1 to a variable or one of its items (x++, l[2]--), leaving the stack
// as it was: the statement form and the tail of `x++` used as a value.
void Compiler::stepVariable(const VarRef& v, AssignOp op, const Loc& loc) {
  uint32_t one = chunk_.addConstant(1.);
  if (v.sub == Subscript::Index) {
    expr(v.index);
    emitWith(Op::CONST, loc, {one});
    variableOp(Op::ASSIGN_INDEX, v.name, loc, {uint32_t(assignOp(op))});
  } else {
    emitWith(Op::CONST, loc, {one});
    variableOp(Op::ASSIGN, v.name, loc, {uint32_t(assignOp(op)), 0u});
  }
}

// An If; its branches see TestLevel one higher (Gmsh's ImbricatedTest).
void Compiler::ifStatement(const If& s) {
  ++ifDepth_;
  struct Leave {
    int& depth;
    ~Leave() { --depth; }
  } leave{ifDepth_};
  std::vector<uint32_t> ends;
  for (size_t i = 0; i < s.branches.size; ++i) {
    const IfBranch& b = s.branches[i];
    bool last = i + 1 == s.branches.size && !s.hasElse;
    if (auto c = constant(b.cond)) {
      if (*c == 0) continue;  // never taken
      statements(b.body);     // always taken: the rest is dead
      for (uint32_t at : ends) patchJump(at, here());
      return;
    }
    uint32_t skip = jumpUnless(b.cond, b.loc);
    statements(b.body);
    if (!last) ends.push_back(emitJump(Op::JUMP, b.loc));
    patchJump(skip, here());
  }
  if (s.hasElse) statements(s.elseBody);
  for (uint32_t at : ends) patchJump(at, here());
}

// Evaluates a condition and jumps (to be patched) when it is false; a comparison with a
// constant (If (x > 2)) is one instruction.
uint32_t Compiler::jumpUnless(const Expr* cond, const Loc& loc) {
  const Binary* b = cond->as<Binary>();
  auto k = b ? constant(b->rhs) : std::nullopt;
  if (b && k &&
      (b->op == BinOp::Lt || b->op == BinOp::Le || b->op == BinOp::Gt || b->op == BinOp::Ge ||
       b->op == BinOp::Eq || b->op == BinOp::Ne)) {
    expr(b->lhs);
    static const Op kCmp[] = {Op::LT, Op::GT, Op::LE, Op::GE, Op::EQ, Op::NE};
    Op cmp = kCmp[int(b->op) - int(BinOp::Lt)];
    uint32_t at = emit(Op::JUMP_CMP_K, b->loc);
    chunk_.operand(uint32_t(cmp));
    chunk_.operand(chunk_.addConstant(*k));
    chunk_.operand(0);
    return at;
  }
  expr(cond);
  return emitJump(Op::JUMP_FALSE, loc);
}

// For loops: a range loop keeps its counter, end and step in three registers; a loop
// over a list (For i In l()) keeps the list in a hidden variable and counts its items.
void Compiler::forLoop(const For& f) {
  uint32_t r = uint32_t(regTop_);
  regTop_ += 3;
  chunk_.numRegisters = std::max(chunk_.numRegisters, regTop_);
  uint32_t var = vm::kNoVariable;
  if (f.var) {
    if (!f.var->tildes().empty()) fail(f.loc, "A loop variable cannot be built with ~{}");
    var = vm_.slot(f.var->base);
  }
  uint32_t hidden = 0;
  if (f.list) {
    hidden = vm_.slot(fmt::format(" for-list {}:{}", chunk_.file, f.loc.begin));
    expr(f.list);
    emitWith(Op::ASSIGN, f.loc, {hidden, 0u, 1u});
    emitWith(Op::CONST, f.loc, {chunk_.addConstant(0.)});
    emitWith(Op::GET_SIZE, f.loc, {hidden});
    emitWith(Op::CONST, f.loc, {chunk_.addConstant(1.)});
    emitWith(Op::SUB, f.loc, {});
    emitWith(Op::CONST, f.loc, {chunk_.addConstant(1.)});
  } else {
    expr(f.from);
    expr(f.to);
    if (f.step)
      expr(f.step);
    else
      emitWith(Op::CONST, f.loc, {chunk_.addConstant(1.)});
  }
  uint32_t init = emit(Op::FOR_INIT, f.loc);
  chunk_.operand(r);
  chunk_.operand(f.list ? vm::kNoVariable : var);
  chunk_.operand(0);
  uint32_t body = here();
  if (f.list) {
    emitWith(Op::FOR_COUNTER, f.loc, {r});
    emitWith(Op::GET_INDEX, f.loc, {hidden});
    if (var != vm::kNoVariable) emitWith(Op::ASSIGN, f.loc, {var, 0u, 0u});
  }
  statements(f.body);
  Loc endLoc = f.body.empty() ? f.loc : f.body.back()->loc;
  uint32_t next = emit(Op::FOR_NEXT, endLoc);
  chunk_.operand(r);
  chunk_.operand(f.list ? vm::kNoVariable : var);
  chunk_.operand(0);
  patchJump(next, body);
  patchJump(init, here());
  regTop_ -= 3;
}

void Compiler::macroDef(const MacroDef& m) {
  std::string name;
  if (const VarRef* v = m.name->as<VarRef>())
    name = std::string(v->name.base);
  else if (const String* s = m.name->as<String>())
    name = std::string(s->text);
  else
    fail(m.loc, "A macro needs a name");
  auto body = std::make_shared<vm::Chunk>();
  body->name = name;
  body->file = chunk_.file;
  Compiler c(prog_, vm_, *body);
  c.statements(m.body);
  c.emit(Op::RETURN, m.body.empty() ? m.loc : m.body.back()->loc);
  chunk_.children.push_back(body);
  emitWith(Op::DEF_MACRO, m.loc,
           {chunk_.addStringConstant(name), uint32_t(chunk_.children.size() - 1)});
}

// The ONELAB attributes of a definition, as (name, value) pairs on the stack.
uint32_t Compiler::onelabOptions(const OnelabOptions& opts) {
  for (const OnelabOption& o : opts) {
    emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(std::string(o.name))});
    if (o.value)
      expr(o.value);
    else if (!o.choiceKeys.empty())
      listOf(o.choiceKeys, o.loc);
    else
      emitWith(Op::CONST, o.loc, {chunk_.addConstant(1.)});
  }
  return 2 * opts.size;
}

void Compiler::defineConstant(const DefineConstant& d) {
  for (const ConstItem& item : d.items) {
    nameString(item.name);
    if (d.undefine || !item.value) {
      callNativeDiscard(vm::InternalNative::CmdUndefineConstant, 1, item.loc);
      continue;
    }
    emitWith(Op::CONST, item.loc, {chunk_.addConstant(item.isList ? 1. : 0.)});
    expr(item.value);
    uint32_t n = onelabOptions(item.options);
    callNativeDiscard(vm::InternalNative::CmdDefineConstant, 3 + n, item.loc);
  }
}

void Compiler::print(const Print& p) {
  bool toFile = p.redirect != Redirect::None && p.command == "Printf";
  if (toFile) {
    expr(p.file);
    emitWith(Op::CONST, p.loc, {chunk_.addConstant(p.redirect == Redirect::Append ? 1. : 0.)});
  }
  expr(p.format);
  for (const Expr* a : p.args) expr(a);
  uint32_t argc = 1 + p.args.size + (toFile ? 2 : 0);
  vm::InternalNative native = toFile                   ? vm::InternalNative::CmdPrintfFile
                              : p.command == "Warning" ? vm::InternalNative::CmdWarning
                              : p.command == "Error"   ? vm::InternalNative::CmdError
                                                       : vm::InternalNative::CmdPrintf;
  callNativeDiscard(native, argc, p.loc);
}

// Commands of the scripting language itself (§2.1.8); every other command belongs to a
// module (geometry, mesh, views...) and, until that module exists, stops the script with
// "'X' is not implemented yet" when it runs.
void Compiler::generalCommand(const Command& c) {
  std::string_view phrase = c.phrase;
  auto allArgs = [&]() {
    uint32_t n = 0;
    for (const ExprList* l : {&c.tags, &c.args(), &c.rhs, &c.operands()})
      for (const Expr* e : *l) {
        expr(e);
        ++n;
      }
    return n;
  };
  using vm::InternalNative;
  static constexpr std::pair<std::string_view, InternalNative> kNatives[] = {
      {"CreateDir", InternalNative::CmdCreateDir},
      {"Sleep", InternalNative::CmdSleep},
      {"SystemCall", InternalNative::CmdSystemCall},
      {"NonBlockingSystemCall", InternalNative::CmdNonBlockingSystemCall},
      {"OnelabRun", InternalNative::CmdOnelabRun},
      {"SetNumber", InternalNative::CmdSetNumber},
      {"SetString", InternalNative::CmdSetString}};
  for (auto [name, native] : kNatives)
    if (phrase == name) {
      uint32_t argc = allArgs();
      callNativeDiscard(native, argc, c.loc);
      return;
    }
  if (phrase == "Delete Variables" || phrase == "Delete Options") {
    bool variables = phrase == "Delete Variables";
    callNativeDiscard(
        variables ? InternalNative::CmdDeleteVariables : InternalNative::CmdDeleteOptions, 0,
        c.loc);
    return;
  }
  if (phrase == "Delete" && !c.word().empty() && c.blocks().empty() && !c.hasArgs) {
    emitWith(Op::UNDEFINE, c.loc, {vm_.slot(c.word())});
    return;
  }
  if (phrase == "Struct") {
    structDefinition(c);
    emit(Op::POP, c.loc);
    return;
  }
  if (phrase == "Merge") {
    if (c.operands().size != 1) fail(c.loc, "Merge needs one file name");
    expr(c.operands()[0]);
    emit(Op::MERGE, c.loc);
    return;
  }
  // Commands of the graphical interface: nothing to do without one.
  static const char* const kGui[] = {"Draw",
                                     "SetChanged",
                                     "UnsplitWindow",
                                     "SplitCurrentWindowHorizontal",
                                     "SplitCurrentWindowVertical",
                                     "SetCurrentWindow"};
  for (const char* n : kGui)
    if (phrase == n) return;
  moduleCommand(c, 0);  // module commands: lang/compiler_commands.cpp
}

// Struct NS::S (Append) [ member value, Enum, NAME, ... ]: cmd.Struct(name, append,
// member, value...), a member without value passing nothing (Nil).
void Compiler::structDefinition(const Command& c) {
  emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(std::string(c.word()))});
  bool append = false;
  for (const Clause& cl : c.clauses())
    if (cl.name == "Append") append = true;
  emitWith(Op::CONST, c.loc, {chunk_.addConstant(append ? 1. : 0.)});
  for (const OnelabOption& o : c.options()) {
    emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(std::string(o.name))});
    if (o.value)
      expr(o.value);
    else
      emitWith(Op::CONST, o.loc, {chunk_.addConstant(vm::Value())});
  }
  callNative(vm::InternalNative::CmdStruct, 2 + 2 * c.options().size, c.loc);
}

}  // namespace geovm::lang
