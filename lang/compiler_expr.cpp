// The bytecode compiler (see compiler.h): expressions, variables, options, calls of
// built-in functions and constant folding.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lang/compiler_impl.h"
#include "vm/integer.h"

namespace geovm::lang {

using vm::Op;

namespace {

std::string qualified(const Name& n) {
  return n.ns().empty() ? std::string(n.base) : fmt::format("{}::{}", n.ns(), n.base);
}

// Predefined numbers (hard-coded names in Gmsh's parser).
std::optional<double> predefinedNumber(std::string_view name) {
  if (name == "Pi") return M_PI;
  if (name == "GMSH_MAJOR_VERSION") return 4;
  if (name == "GMSH_MINOR_VERSION") return 12;
  if (name == "GMSH_PATCH_VERSION") return 0;
  if (name == "MPI_Size") return 1;
  if (name == "MPI_Rank") return 0;
  return std::nullopt;
}

// Predefined names computed when used: natives without arguments.
constexpr const char* kOptionCategories[] = {"General",        "Geometry", "Mesh", "Solver",
                                             "PostProcessing", "Print",    "View"};

Op binaryOp(BinOp op) {
  switch (op) {
    case BinOp::Add: return Op::ADD;
    case BinOp::Sub: return Op::SUB;
    case BinOp::Mul: return Op::MUL;
    case BinOp::Div: return Op::DIV;
    case BinOp::Mod: return Op::MOD;
    case BinOp::Pow: return Op::POW;
    case BinOp::Lt: return Op::LT;
    case BinOp::Gt: return Op::GT;
    case BinOp::Le: return Op::LE;
    case BinOp::Ge: return Op::GE;
    case BinOp::Eq: return Op::EQ;
    case BinOp::Ne: return Op::NE;
    case BinOp::And: return Op::AND;
    case BinOp::Or: return Op::OR;
    case BinOp::BitOr: return Op::BITOR;
    case BinOp::BitAnd: return Op::BITAND;
    case BinOp::Shl: return Op::SHL;
    case BinOp::Shr: return Op::SHR;
  }
  return Op::ADD;
}

// The instruction of `op` with a constant right operand, COUNT_ if there is none.
Op constantOperandOp(BinOp op) {
  switch (op) {
    case BinOp::Add: return Op::ADD_K;
    case BinOp::Sub: return Op::SUB_K;
    case BinOp::Mul: return Op::MUL_K;
    case BinOp::Div: return Op::DIV_K;
    case BinOp::Eq: return Op::EQ_K;
    case BinOp::Ne: return Op::NE_K;
    case BinOp::Lt: return Op::LT_K;
    case BinOp::Le: return Op::LE_K;
    case BinOp::Gt: return Op::GT_K;
    case BinOp::Ge: return Op::GE_K;
    default: return Op::COUNT_;
  }
}

// x op y folded, when that is safe: no division by zero and no '%' on values without a
// 64-bit integer part, which must fail at run time with their location.
std::optional<double> fold(BinOp op, double x, double y) {
  switch (op) {
    case BinOp::Add: return x + y;
    case BinOp::Sub: return x - y;
    case BinOp::Mul: return x * y;
    case BinOp::Div:
      if (y == 0) return std::nullopt;
      return x / y;
    case BinOp::Mod: {
      auto a = vm::integerPart(x), b = vm::integerPart(y);
      if (!a || !b || *b == 0) return std::nullopt;
      return vm::remainderOf(x, y);
    }
    case BinOp::Pow: return std::pow(x, y);
    case BinOp::Lt: return double(x < y);
    case BinOp::Gt: return double(x > y);
    case BinOp::Le: return double(x <= y);
    case BinOp::Ge: return double(x >= y);
    case BinOp::Eq: return double(x == y);
    case BinOp::Ne: return double(x != y);
    case BinOp::And: return double(x && y);
    case BinOp::Or: return double(x || y);
    case BinOp::BitOr:
    case BinOp::BitAnd:
    case BinOp::Shl:
    case BinOp::Shr: return vm::bitwise(binaryOp(op), x, y);
  }
  return std::nullopt;
}

// The chain of binary operators down the left operands of `e` (outermost first):
// `1+1+...+1` is a tree as deep as it is long, so it is walked in a loop, never by
// recursion (the right operands nest only as deep as the parser's stack allows).
std::vector<const Binary*> leftSpine(const Expr* e) {
  std::vector<const Binary*> spine;
  for (; e->kind == Kind::Binary; e = e->as<Binary>()->lhs) spine.push_back(e->as<Binary>());
  return spine;
}

}  // namespace

int Compiler::assignOp(AssignOp op) {
  switch (op) {
    case AssignOp::Add: return 1;
    case AssignOp::Sub: return 2;
    case AssignOp::Mul: return 3;
    case AssignOp::Div: return 4;
    default: return 0;
  }
}

// The value of a constant expression, when it has one and folding it is safe (no
// division by zero, which must fail at run time with its location).
std::optional<double> Compiler::constant(const Expr* e) const {
  switch (e->kind) {
    case Kind::Number: return e->as<Number>()->value(prog_);
    case Kind::VarRef: {
      const VarRef& v = *e->as<VarRef>();
      if (v.sub != Subscript::None || !v.name.tildes().empty() || !v.name.ns().empty())
        return std::nullopt;
      return predefinedNumber(v.name.base);
    }
    case Kind::Unary: {
      const Unary& u = *e->as<Unary>();
      if (u.op == UnOp::PostInc || u.op == UnOp::PostDec) return std::nullopt;
      auto x = constant(u.operand);
      if (!x) return std::nullopt;
      return u.op == UnOp::Neg ? -*x : u.op == UnOp::Not ? double(!*x) : *x;
    }
    case Kind::Binary: {
      auto spine = leftSpine(e);
      auto x = constant(spine.back()->lhs);
      for (auto it = spine.rbegin(); x && it != spine.rend(); ++it) {
        auto y = constant((*it)->rhs);
        x = y ? fold((*it)->op, *x, *y) : std::nullopt;
      }
      return x;
    }
    case Kind::Ternary: {
      const Ternary& t = *e->as<Ternary>();
      auto c = constant(t.cond);
      if (!c) return std::nullopt;
      return constant(*c ? t.then : t.otherwise);
    }
    default: return std::nullopt;
  }
}

void Compiler::expr(const Expr* e) {
  if (auto c = constant(e)) {
    emitWith(Op::CONST, e->loc, {chunk_.addConstant(*c)});
    return;
  }
  switch (e->kind) {
    case Kind::String:
      emitWith(Op::CONST, e->loc, {chunk_.addStringConstant(std::string(e->as<String>()->text))});
      return;
    case Kind::VarRef: varRef(*e->as<VarRef>()); return;
    case Kind::ListSize: {
      const ListSize& s = *e->as<ListSize>();
      if (s.member) {
        structName(*s.member);
        emitWith(Op::CONST, s.loc, {chunk_.addStringConstant(memberName(*s.member))});
        callNative(vm::InternalNative::StructSize, 2, s.loc);
        return;
      }
      variableOp(Op::GET_SIZE, s.name, s.loc, {});
      return;
    }
    case Kind::Unary: {
      const Unary& u = *e->as<Unary>();
      expr(u.operand);
      if (u.op == UnOp::PostInc || u.op == UnOp::PostDec) {  // the old value, then x changes
        stepVariable(*u.operand->as<VarRef>(),
                     u.op == UnOp::PostInc ? AssignOp::Add : AssignOp::Sub, u.loc);
        return;
      }
      if (u.op != UnOp::Plus) emit(u.op == UnOp::Neg ? Op::NEG : Op::NOT, u.loc);
      return;
    }
    case Kind::Binary: binaryChain(e); return;
    case Kind::Ternary: {
      const Ternary& t = *e->as<Ternary>();
      expr(t.cond);
      uint32_t otherwise = emitJump(Op::JUMP_FALSE, t.loc);
      expr(t.then);
      uint32_t end = emitJump(Op::JUMP, t.loc);
      patchJump(otherwise, here());
      expr(t.otherwise);
      patchJump(end, here());
      return;
    }
    case Kind::Call: call(*e->as<Call>()); return;
    case Kind::ListLit: listLiteral(*e->as<ListLit>()); return;
    case Kind::Range: range(*e->as<Range>()); return;
    case Kind::OptionRef: optionLoad(*e->as<OptionRef>()); return;
    case Kind::EntityQuery: entityQuery(*e->as<EntityQuery>()); return;
    case Kind::OnelabDefine: {
      const OnelabDefine& d = *e->as<OnelabDefine>();
      expr(d.value);
      uint32_t n = onelabOptions(d.options);
      callNative(d.isString ? vm::InternalNative::DefineString : vm::InternalNative::DefineNumber,
                 1 + n, d.loc);
      return;
    }
    case Kind::CommandExpr: {
      const Command* c = e->as<CommandExpr>()->command;
      if (c->phrase == "Struct") {
        structDefinition(*c);
        return;
      }
      moduleCommand(*c, 1);  // lang/compiler_commands.cpp
      return;
    }
    default: fail(e->loc, fmt::format("Unexpected {} in an expression", kindName(e->kind)));
  }
}

// A chain of binary operators (leftSpine): its longest constant innermost part is one
// constant (as constant() would fold it), then each operator in turn, with a constant
// right operand in the instruction when it has one.
void Compiler::binaryChain(const Expr* e) {
  auto spine = leftSpine(e);
  const size_t n = spine.size();
  std::vector<std::optional<double>> rhs(n);
  for (size_t i = 0; i < n; ++i) rhs[i] = constant(spine[i]->rhs);
  size_t start = n;  // spine[start..] is folded into `x`
  auto x = constant(spine.back()->lhs);
  for (size_t i = n; x && i-- > 0;) {
    auto f = rhs[i] ? fold(spine[i]->op, *x, *rhs[i]) : std::nullopt;
    if (!f) break;
    x = f, start = i;
  }
  if (start < n)
    emitWith(Op::CONST, spine[start]->loc, {chunk_.addConstant(*x)});
  else
    expr(spine.back()->lhs);
  for (size_t i = start; i-- > 0;) {
    const Binary& b = *spine[i];
    const auto& k = rhs[i];
    Op withK = constantOperandOp(b.op);
    if (k && withK != Op::COUNT_ && !(b.op == BinOp::Div && *k == 0)) {
      emitWith(withK, b.loc, {chunk_.addConstant(*k)});
      continue;
    }
    expr(b.rhs);
    emit(binaryOp(b.op), b.loc);
  }
}

void Compiler::nameString(const Name& n) {
  emitWith(Op::CONST, n.loc, {chunk_.addStringConstant(qualified(n))});
  for (const Expr* t : n.tildes()) {
    expr(t);
    emit(Op::TILDE, t->loc);
  }
}

void Compiler::variableOp(Op op, const Name& n, const Loc& loc,
                          std::initializer_list<uint32_t> more) {
  uint32_t slot;
  if (isStatic(n)) {
    slot = vm_.slot(qualified(n));
  } else {
    nameString(n);
    slot = vm::kDynamicSlot;
  }
  emit(op, loc);
  chunk_.operand(slot);
  for (uint32_t w : more) chunk_.operand(w);
}

bool Compiler::predefined(const VarRef& v) {
  if (v.sub != Subscript::None || !v.name.tildes().empty() || !v.name.ns().empty()) return false;
  // TestLevel: how many If statements enclose this one in its file or macro (Gmsh's
  // ImbricatedTest, known when compiling; a macro's body does not see its caller's Ifs).
  if (v.name.base == "TestLevel") {
    emitWith(Op::CONST, v.loc, {chunk_.addConstant(double(ifDepth_))});
    return true;
  }
  // Cpu, Today, newp...: the natives of shape Variable in vm/internal_natives.def.
  for (size_t i = 0; i < size_t(vm::InternalNative::COUNT_); ++i) {
    auto id = vm::InternalNative(i);
    const vm::InternalNativeSpec& s = vm::internalNative(id);
    if (s.shape == vm::ArgShape::Variable && v.name.base == s.name) {
      callNative(id, 0, v.loc);
      return true;
    }
  }
  return false;
}

void Compiler::varRef(const VarRef& v) {
  if (predefined(v)) return;
  switch (v.sub) {
    case Subscript::None: variableOp(Op::GET, v.name, v.loc, {}); return;
    case Subscript::All: variableOp(Op::GET_LIST, v.name, v.loc, {}); return;
    case Subscript::Index:
      expr(v.index);
      variableOp(Op::GET_INDEX, v.name, v.loc, {});
      return;
    case Subscript::Indices:
      listOf(v.indices(), v.loc);
      variableOp(Op::GET_SUBLIST, v.name, v.loc, {});
      return;
  }
}

// A list of items: LIST n, in groups of at most kGroup items (then a list of the groups,
// which LIST flattens) so that long literals never fill the value stack.
void Compiler::listOf(const ExprList& items, const Loc& loc) {
  constexpr uint32_t kGroup = 256;
  if (items.size <= kGroup) {
    for (const Expr* i : items) expr(i);
    emitWith(Op::LIST, loc, {items.size});
    return;
  }
  uint32_t groups = 0;
  for (uint32_t start = 0; start < items.size; start += kGroup, ++groups) {
    uint32_t n = std::min(kGroup, items.size - start);
    for (uint32_t i = start; i < start + n; ++i) expr(items[i]);
    emitWith(Op::LIST, loc, {n});
  }
  emitWith(Op::LIST, loc, {groups});
}

// {a, b:c, l[]}: folded into one constant when every item is a constant number.
void Compiler::listLiteral(const ListLit& l) {
  std::vector<double> folded;
  bool allConstant = true;
  for (const Expr* i : l.items) {
    auto c = constant(i);
    if (!c) {
      allConstant = false;
      break;
    }
    folded.push_back(*c);
  }
  if (allConstant) {
    emitWith(Op::CONST, l.loc, {chunk_.addConstant(vm::Value::makeNumList(std::move(folded)))});
    return;
  }
  listOf(l.items, l.loc);
}

void Compiler::range(const Range& r) {
  expr(r.from);
  expr(r.to);
  if (r.step) {
    expr(r.step);
    emit(Op::RANGE_STEP, r.loc);
  } else {
    emit(Op::RANGE, r.loc);
  }
}

// Calls whose arguments are names, not values, or that need another shape.
bool Compiler::specialCall(const Call& c) {
  std::string_view n = c.name;
  const VarRef* first = c.args.empty() ? nullptr : c.args[0]->as<VarRef>();
  if (structCall(c)) return true;
  if (n == "Exists" && c.args.size == 1) {
    if (!first) fail(c.loc, "Exists needs a variable name");
    variableOp(Op::EXISTS, first->name, c.loc, {});
    return true;
  }
  if ((n == "NameToString" || n == "N2S") && c.args.size == 1 && first) {
    nameString(first->name);
    return true;
  }
  if ((n == "StringToName" || n == "S2N") && c.args.size == 1) {
    expr(c.args[0]);
    emitWith(Op::GET, c.loc, {vm::kDynamicSlot});
    return true;
  }
  if (n == "GetForcedStr" && (c.args.size == 1 || c.args.size == 2)) {
    forcedString(c, first);
    return true;
  }
  if (n == "GetForced" && (c.args.size == 1 || c.args.size == 2)) {
    if (!first || first->sub == Subscript::Indices || first->sub == Subscript::All) {
      notImplemented(c.loc, "GetForced of this kind of argument");
      return true;
    }
    // exists (and, for l(i), i < #l()) ? value : default
    variableOp(Op::EXISTS, first->name, c.loc, {});
    uint32_t missing = emitJump(Op::JUMP_FALSE, c.loc);
    uint32_t outOfRange = 0;
    if (first->sub == Subscript::Index) {
      expr(first->index);
      variableOp(Op::GET_SIZE, first->name, c.loc, {});
      emit(Op::LT, c.loc);
      outOfRange = emitJump(Op::JUMP_FALSE, c.loc);
    }
    varRef(*first);
    uint32_t end = emitJump(Op::JUMP, c.loc);
    patchJump(missing, here());
    if (outOfRange) patchJump(outOfRange, here());
    if (c.args.size == 2)
      expr(c.args[1]);
    else
      emitWith(Op::CONST, c.loc, {chunk_.addConstant(0.)});
    patchJump(end, here());
    return true;
  }
  if ((n == "LinSpace" || n == "LogSpace") && c.args.size == 1 && c.args[0]->as<Range>()) {
    const Range& r = *c.args[0]->as<Range>();
    if (!r.step) fail(c.loc, fmt::format("{} needs first:last:count", n));
    expr(r.from);
    expr(r.to);
    expr(r.step);
    callNative(n == "LinSpace" ? vm::InternalNative::LinSpace : vm::InternalNative::LogSpace, 3,
               c.loc);
    return true;
  }
  if (n == "List" && c.args.size == 1 && first && first->sub == Subscript::None) {
    variableOp(Op::GET_LIST, first->name, c.loc, {});
    return true;
  }
  return false;
}

void Compiler::call(const Call& c) {
  if (specialCall(c)) return;
  std::string name(c.name);
  int i = vm_.findNative(name);
  if (i < 0 || name.starts_with("cmd.")) fail(c.loc, fmt::format("Unknown function '{}'", name));
  const bool strings = name == "Str" || name == "StrCat";
  for (const Expr* a : c.args) {
    // Str(Physical Surface{t}), StrCat(.., Surface{t}): the entity's name, as in Gmsh.
    const EntityQuery* q = a->as<EntityQuery>();
    if (strings && q && !q->all && !q->name && q->args.size == 1) {
      std::string_view w = q->phrase;
      if (w.starts_with("Physical ")) w.remove_prefix(9);
      if (w == "Point" || w == "Curve" || w == "Surface" || w == "Volume") {
        EntityQuery named = *q;
        const std::string phrase = "Name of " + std::string(q->phrase);
        named.phrase = phrase;
        entityQuery(named);
        continue;
      }
    }
    expr(a);
  }
  emitWith(Op::CALL_NATIVE, c.loc, {uint32_t(i), c.args.size});
}

// The option id of `o` (and whether it is a View[i] option), or -1 after emitting the
// run-time error that explains why there is none.
int Compiler::optionId(const OptionRef& o, uint32_t& view) {
  view = 0;
  if (isStructRef(o)) fail(o.loc, "Structure members cannot be assigned");
  if (o.category == "Field" || o.category == "Plugin") {
    notImplemented(o.loc, fmt::format("{} options", o.category));
    return -1;
  }
  std::string name(o.category);
  for (std::string_view p : o.path) name += fmt::format(".{}", p);
  int id = vm_.options() ? vm_.options()->find(name) : -1;
  if (id < 0) {
    failAtRunTime(o.loc, fmt::format("Unknown option '{}'{}", name,
                                     vm_.options() ? vm_.options()->didYouMean(name) : ""));
    return -1;
  }
  if (o.index) {
    if (o.category != "View") fail(o.loc, fmt::format("'{}[...]' takes no index", o.category));
    expr(o.index);
    view = 1;
  }
  return id;
}

void Compiler::optionLoad(const OptionRef& o) {
  if (isStructRef(o)) {
    structLoad(o);
    return;
  }
  uint32_t view;
  int id = optionId(o, view);
  if (id < 0) return;
  emitWith(Op::OPT_GET, o.loc, {uint32_t(id), view});
}

void Compiler::optionStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc) {
  if (o.category == "Field") return fieldOptionStore(o, op, value, loc);  // compiler_commands.cpp
  if (o.category == "Plugin") return pluginOptionStore(o, op, value, loc);
  if (o.category == "View" && o.path.size == 1 && o.path[0] == "ColorTable")
    return colorTableStore(o, op, value, loc);  // compile_views.cpp
  uint32_t view;
  int id = optionId(o, view);
  if (id < 0) return;
  const VarRef* v = value ? value->as<VarRef>() : nullptr;
  if (vm_.options()->isColor(id) && v && v->sub == Subscript::None && isStatic(v->name) &&
      vm_.findSlot(v->name.base) < 0)
    emitWith(Op::CONST, value->loc, {chunk_.addStringConstant(std::string(v->name.base))});  // Red
  else
    valueOrOne(value, loc);
  emitWith(Op::OPT_SET, loc, {uint32_t(id), view, uint32_t(assignOp(op))});
}

// Structures (Struct): a dotted reference whose first word is not an option category.
bool Compiler::isStructRef(const OptionRef& o) const {
  if (o.categoryExpr || !o.ns.empty()) return true;
  for (const char* c : kOptionCategories)
    if (o.category == c) return false;
  return o.category != "Field" && o.category != "Plugin";
}

void Compiler::structName(const OptionRef& o) {
  std::string prefix = o.ns.empty() ? "" : fmt::format("{}::", o.ns);
  if (!o.categoryExpr) {
    emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(prefix + std::string(o.category))});
    return;
  }
  // NS::S2N[expr].m: the structure named by the string
  const Call* c = o.categoryExpr->as<Call>();
  bool s2n = c && (c->name == "S2N" || c->name == "StringToName") && c->args.size == 1;
  if (!prefix.empty()) emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(prefix)});
  expr(s2n ? c->args[0] : o.categoryExpr);
  if (!prefix.empty()) callNative(vm::InternalNative::StrCat, 2, o.loc);
}

std::string Compiler::memberName(const OptionRef& o) const {
  std::string m;
  for (std::string_view p : o.path) m += fmt::format("{}{}", m.empty() ? "" : ".", p);
  return m;
}

void Compiler::structLoad(const OptionRef& o) {
  structName(o);
  emitWith(Op::CONST, o.loc, {chunk_.addStringConstant(memberName(o))});
  if (o.sub == Subscript::Index) {
    expr(o.subIndex);
    callNative(vm::InternalNative::StructItem, 3, o.loc);
  } else {
    callNative(vm::InternalNative::StructGet, 2, o.loc);
  }
}

// GetForcedStr(s<, def>): Exists(s) ? (s if one string, else def) : def, def being ""
// when not given. As Gmsh, a name with a namespace (NS::s) always gives def.
void Compiler::forcedString(const Call& c, const VarRef* v) {
  if (!v || v->sub != Subscript::None || !v->name.tildes().empty()) {
    notImplemented(c.loc, "GetForcedStr of this kind of argument");
    return;
  }
  auto pushDefault = [&] {
    if (c.args.size == 2)
      expr(c.args[1]);
    else
      emitWith(Op::CONST, c.loc, {chunk_.addStringConstant("")});
  };
  if (!v->name.ns().empty()) {
    pushDefault();
    return;
  }
  variableOp(Op::EXISTS, v->name, c.loc, {});
  uint32_t missing = emitJump(Op::JUMP_FALSE, c.loc);
  variableOp(Op::GET, v->name, c.loc, {});
  pushDefault();
  callNative(vm::InternalNative::ForcedString, 2, c.loc);
  uint32_t end = emitJump(Op::JUMP, c.loc);
  patchJump(missing, here());
  pushDefault();
  patchJump(end, here());
}

// Built-in functions about structures: Exists/GetForced of a member, DimNameSpace,
// NameStruct(#i) / NameStruct[NS::#i].
bool Compiler::structCall(const Call& c) {
  std::string_view n = c.name;
  const OptionRef* m = c.args.empty() ? nullptr : c.args[0]->as<OptionRef>();
  if (n == "Exists" && c.args.size == 1 && m && isStructRef(*m)) {
    structName(*m);
    emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(memberName(*m))});
    callNative(vm::InternalNative::StructExists, 2, c.loc);
    return true;
  }
  if (n == "GetForced" && (c.args.size == 1 || c.args.size == 2) && m && isStructRef(*m)) {
    structName(*m);
    emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(memberName(*m))});
    bool indexed = m->sub == Subscript::Index;
    emitWith(Op::CONST, c.loc, {chunk_.addConstant(indexed ? 1. : 0.)});
    if (indexed)
      expr(m->subIndex);
    else
      emitWith(Op::CONST, c.loc, {chunk_.addConstant(0.)});
    if (c.args.size == 2)
      expr(c.args[1]);
    else
      emitWith(Op::CONST, c.loc, {chunk_.addConstant(0.)});
    callNative(vm::InternalNative::StructGetForced, 5, c.loc);
    return true;
  }
  if (n == "DimNameSpace" && c.args.size <= 1) {
    if (c.args.size == 1) {
      const VarRef* v = c.args[0]->as<VarRef>();
      if (!v) fail(c.loc, "DimNameSpace needs a namespace name");
      emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(std::string(v->name.base))});
    }
    callNative(vm::InternalNative::StructDimNameSpace, c.args.size, c.loc);
    return true;
  }
  if (n == "NameStruct" && c.args.size == 1) {
    const Call* h = c.args[0]->as<Call>();
    if (!h || (h->name != "#" && h->name != "::#"))
      fail(c.loc, "NameStruct needs #index or NS::#index");
    std::string ns;
    if (h->name == "::#") ns = std::string(h->args[0]->as<VarRef>()->name.base);
    emitWith(Op::CONST, c.loc, {chunk_.addStringConstant(ns)});
    expr(h->args[h->args.size - 1]);
    callNative(vm::InternalNative::StructNameStruct, 2, c.loc);
    return true;
  }
  return false;
}

}  // namespace geovm::lang
