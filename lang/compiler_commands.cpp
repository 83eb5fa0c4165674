// The bytecode compiler (see compiler.h): module commands (geometry, meshing attributes,
// mesh output...) and entity queries, lowered to natives by one calling convention.
//
// Calling convention (ArgShape::Descriptor, documented beside NativeReg in vm/native.h
// and decoded by stdlib/command_args.h): a Command becomes one CALL_NATIVE of the native
// named "<module>.<phrase>" (the first of "geo.", "mesh." that the VM knows; otherwise the
// command fails with "'X' is not implemented yet" when it runs), with the values of the
// command's parts in source order and, last, the shape descriptor string.
// Field[i].X = v calls mesh.FieldOption(i, "X", op, v) and entity queries (Point{1},
// Physical Surface{:}...) call geo.query(phrase, all, name or 0, flattened items): see
// vm/internal_natives.def.
#include <fmt/format.h>

#include "lang/compiler_impl.h"

namespace geovm::lang {

using vm::Op;

namespace {

constexpr const char* kModulePrefixes[] = {"geo.", "mesh.", "post."};

bool needsSeparateItems(const ExprList& items) {
  for (const Expr* e : items)
    if (e->kind == Kind::ListLit || e->kind == Kind::String || e->kind == Kind::Call ||
        e->kind == Kind::OptionRef || e->kind == Kind::CommandExpr)
      return true;
  return false;
}

// True when every further list holds only commands (a block of nested commands).
bool nestedCommands(const List<ListLit*>& lists) {
  if (lists.empty()) return false;
  for (const ListLit* l : lists) {
    if (l->items.empty()) return false;
    for (const Expr* e : l->items)
      if (e->kind != Kind::CommandExpr) return false;
  }
  return true;
}

}  // namespace

// A plain identifier that names no variable (`Color Red {..}`).
bool Compiler::isColorName(const Expr* e) const {
  const VarRef* v = e->as<VarRef>();
  return v && v->sub == Subscript::None && isStatic(v->name) && v->name.ns().empty() &&
         vm_.findSlot(v->name.base) < 0;
}

// Pushes a part's values and returns its size token ('=' or the count).
std::string Compiler::commandPart(const ExprList& items, const Loc& loc, bool separate) {
  if (separate || needsSeparateItems(items)) {
    for (const Expr* e : items) expr(e);
    argc_ += items.size;
    return std::to_string(items.size);
  }
  ListLit l;
  l.items = items;
  l.loc = loc;
  listLiteral(l);
  argc_ += 1;
  return "=";
}

void Compiler::commandBlock(const Block& block, std::string& d) {
  d += "|[";
  for (const BlockItem& it : block) {
    if (it.kind == "Duplicata" && it.nested) {
      d += "|D";
      commandBlock(*it.nested, d);
      continue;
    }
    if (it.command) {
      moduleCommand(*it.command, 2);
      argc_ += 1;
      d += fmt::format("|X{}", it.command->phrase);
      continue;
    }
    d += fmt::format("|I{}", it.kind);
    if (it.all)
      d += "*";
    else if (!it.hasList && it.list.empty())
      d += "-";
    else
      d += commandPart(it.list, it.loc, true);  // items keep their structure (Layers{n, h})
    if (!it.word.empty()) d += fmt::format("|w{}", it.word);
  }
  d += "|]";
}

// A module command (see the calling convention above). mode: 0 statement, 1 value,
// 2 nested in a block.
void Compiler::moduleCommand(const Command& c, int mode) {
  int native = -1;
  for (const char* p : kModulePrefixes) {
    native = vm_.findNative(std::string(p) + std::string(c.phrase));
    if (native >= 0) break;
  }
  if (native < 0) {
    notImplemented(c.loc, c.spelling().empty() ? c.phrase : c.spelling());
    if (mode) emitWith(Op::CONST, c.loc, {chunk_.addConstant(0.)});  // never reached
    return;
  }
  uint32_t saved = argc_;
  argc_ = 0;
  std::string d = fmt::format("P{}|M{}", c.phrase, mode);
  if (!c.tags.empty()) d += "|T" + commandPart(c.tags, c.loc, true);
  if (c.argsAll)
    d += "|A*";
  else if (c.hasArgs || !c.args().empty())
    d += "|A" + commandPart(c.args(), c.loc, false);
  if (c.op != AssignOp::None)
    d += fmt::format("|O{}", c.op == AssignOp::Add ? 2 : c.op == AssignOp::Sub ? 3 : 1);
  if (!c.rhs.empty() || c.op != AssignOp::None) d += "|R" + commandPart(c.rhs, c.loc, false);
  if ((c.phrase == "Color" || c.phrase == "Combine") && c.operands().size == 1 &&
      isColorName(c.operands()[0])) {
    // Color Gold {..}, Combine TimeSteps: a name, not a variable
    emitWith(Op::CONST, c.loc,
             {chunk_.addStringConstant(std::string(c.operands()[0]->as<VarRef>()->name.base))});
    argc_ += 1;
    d += "|N1";
  } else if (!c.operands().empty()) {
    d += "|N" + commandPart(c.operands(), c.loc, true);
  }
  if (!c.word().empty()) d += fmt::format("|W{}", c.word());
  for (const Block* b : c.blocks()) commandBlock(*b, d);
  for (const Clause& k : c.clauses())
    d += fmt::format("|K{}", k.name) + commandPart(k.args, k.loc, false);
  if (nestedCommands(c.lists())) {
    // Translate{..}{ Rotate{..}{..} }: the inner commands form the block.
    d += "|[";
    for (const ListLit* x : c.lists())
      for (const Expr* e : x->items) {
        const Command* inner = e->as<CommandExpr>()->command;
        moduleCommand(*inner, 2);
        argc_ += 1;
        d += fmt::format("|X{}", inner->phrase);
      }
    d += "|]";
  } else if (!c.lists().empty()) {
    for (const ListLit* x : c.lists()) expr(x);
    argc_ += c.lists().size;
    d += fmt::format("|L{}", c.lists().size);
  }
  emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(d)});
  emitWith(Op::CALL_NATIVE, c.loc, {uint32_t(native), argc_ + 1});
  if (mode == 0) emit(Op::POP, c.loc);
  argc_ = saved;
}

// Field[i].Name op= value: mesh.FieldOption(i, "Name", op, value), op as assignOp.
void Compiler::fieldOptionStore(const OptionRef& o, AssignOp op, const Expr* value,
                                const Loc& loc) {
  if (!o.index || o.path.size != 1) fail(o.loc, "A field option is written Field[tag].Name");
  expr(o.index);
  emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(std::string(o.path[0]))});
  emitWith(Op::CONST, o.loc, {chunk_.addConstant(double(assignOp(op)))});
  valueOrOne(value, loc);
  callNative(vm::InternalNative::MeshFieldOption, 4, loc);
  emit(Op::POP, loc);
}

void Compiler::pluginOptionStore(const OptionRef& o, AssignOp op, const Expr* value,
                                 const Loc& loc) {
  if (o.arg.empty() || o.path.size != 1)
    fail(o.loc, "A plugin option is written Plugin(Name).Option");
  emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(std::string(o.arg))});
  emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(std::string(o.path[0]))});
  emitWith(Op::CONST, o.loc, {chunk_.addConstant(double(assignOp(op)))});
  valueOrOne(value, loc);
  callNative(vm::InternalNative::PostPluginOption, 4, loc);
  emit(Op::POP, loc);
}

// Point{1}, Curve{:}, Physical Surface{1}, BoundingBox Volume{1}, Surface "name*"...
void Compiler::entityQuery(const EntityQuery& q) {
  emitWith(Op::CONST, q.loc, {chunk_.addStringConstant(std::string(q.phrase))});
  emitWith(Op::CONST, q.loc, {chunk_.addConstant(q.all ? 1. : 0.)});
  if (q.name)
    expr(q.name);
  else
    emitWith(Op::CONST, q.loc, {chunk_.addConstant(0.)});
  listOf(q.args, q.loc);
  callNative(vm::InternalNative::GeoQuery, 4, q.loc);
}

}  // namespace geovm::lang
