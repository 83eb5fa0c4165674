// The interpreter (see vm.h): variable access with Gmsh's list semantics and the
// dispatch loop, a switch or, with GCC and Clang, computed goto, both expanded from
// vm/opcodes.def. No opcode handler declares a local with a destructor: a computed goto
// out of such a scope skips the destructor (GCC) or does not compile (Clang), so that work
// is done in full expressions (temporaries die before the jump) or in member functions.
#include "vm/vm.h"

#include "common/memory_limit.h"
#include "common/paths.h"
#include "common/suggest.h"
#include "vm/integer.h"

#include <fmt/format.h>
#include <new>

#include <algorithm>
#include <cmath>

namespace geovm::vm {
namespace {

constexpr size_t kStackSize = 1 << 12;  // values; the compiler splits longer lists
constexpr size_t kMaxDepth = 200;
const char* kOpSymbols[] = {"=", "+=", "-=", "*=", "/="};
// The most items a list may hold (1 GB of numbers): beyond, ranges, index assignments
// and appends fail with a clear error instead of exhausting the memory.
constexpr size_t kMaxListItems = size_t(1) << 27;

[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }

// Fails when a list would grow to `n` items (NaN passes: such ranges are empty).
void checkListSize(double n) {
  if (n > double(kMaxListItems))
    fail(fmt::format("A list of {:g} items is too large (at most {})", n, kMaxListItems));
}

const char* binarySymbol(Op op) {
  switch (op) {
    case Op::ADD: return "+";
    case Op::SUB: return "-";
    case Op::MUL: return "*";
    case Op::DIV: return "/";
    case Op::MOD: return "%";
    case Op::POW: return "^";
    case Op::EQ: return "==";
    case Op::NE: return "!=";
    case Op::LT: return "<";
    case Op::LE: return "<=";
    case Op::GT: return ">";
    case Op::GE: return ">=";
    case Op::AND: return "&&";
    case Op::OR: return "||";
    case Op::BITOR: return "|";
    case Op::BITAND: return "&";
    case Op::SHL: return "<<";
    case Op::SHR: return ">>";
    default: return "?";
  }
}

inline double arith(Op op, double a, double b) {
  switch (op) {
    case Op::ADD: return a + b;
    case Op::SUB: return a - b;
    case Op::MUL: return a * b;
    case Op::DIV: return a / b;
    case Op::MOD: return remainderOf(a, b);
    case Op::POW: return std::pow(a, b);
    case Op::EQ: return a == b;
    case Op::NE: return a != b;
    case Op::LT: return a < b;
    case Op::LE: return a <= b;
    case Op::GT: return a > b;
    case Op::GE: return a >= b;
    case Op::AND: return a && b;
    case Op::OR: return a || b;
    case Op::BITOR:
    case Op::BITAND:
    case Op::SHL:
    case Op::SHR: return bitwise(op, a, b);
    default: return 0;
  }
}

// The slow path of binary operators: lists item by item (with a number or a list of
// the same size), strings rejected.
Value arithValues(Op op, const Value& a, const Value& b) {
  if (a.isString() || b.isString() || a.isNil() || b.isNil())
    fail(fmt::format("Operator '{}' needs numbers, got {} and {}", binarySymbol(op),
                     typeName(a.type()), typeName(b.type())));
  if (a.isNum() && b.isNum()) return arith(op, a.num(), b.num());
  std::vector<double> out;
  if (a.isNumList() && b.isNumList()) {
    if (a.numList().size() != b.numList().size())
      fail(fmt::format("Operator '{}' on lists of different sizes ({} and {})", binarySymbol(op),
                       a.numList().size(), b.numList().size()));
    for (size_t i = 0; i < a.numList().size(); ++i)
      out.push_back(arith(op, a.numList()[i], b.numList()[i]));
  } else if (a.isNumList()) {
    for (double x : a.numList()) out.push_back(arith(op, x, b.num()));
  } else {
    for (double x : b.numList()) out.push_back(arith(op, a.num(), x));
  }
  return Value::makeNumList(std::move(out));
}

// Division and remainder (of the integer parts, as Gmsh's '%'): zero divisors are errors
// (remainderOf checks its own).
Value divide(Op op, const Value& a, const Value& b) {
  auto check = [op](double x, double y) {
    if (op == Op::DIV && y == 0)
      fail(fmt::format("Division by zero in '{:g} {} {:g}'", x, binarySymbol(op), y));
  };
  if (a.isNum() && b.isNum()) {
    check(a.num(), b.num());
    return arith(op, a.num(), b.num());
  }
  if (b.isNum()) check(a.isNum() ? a.num() : 0, b.num());
  if (b.isNumList())
    for (double y : b.numList()) check(a.isNum() ? a.num() : 0, y);
  return arithValues(op, a, b);
}

Value unaryValue(bool neg, const Value& a) {
  auto f = [neg](double x) { return neg ? -x : double(!x); };
  if (a.isNum()) return f(a.num());
  if (a.isNumList()) {
    std::vector<double> out;
    for (double x : a.numList()) out.push_back(f(x));
    return Value::makeNumList(std::move(out));
  }
  fail(fmt::format("Operator '{}' needs a number, got {}", neg ? "-" : "!", typeName(a.type())));
}

// a:b with a unit step towards b, as Gmsh builds it.
Value range(double a, double b) {
  const double n = std::floor(std::fabs(b - a)) + 1;
  checkListSize(n);
  std::vector<double> out;
  if (n >= 1) out.reserve(size_t(n));  // (NaN bounds: an empty list)
  if (a <= b)
    for (double d = a; d <= b; d += 1.) out.push_back(d);
  else
    for (double d = a; d >= b; d -= 1.) out.push_back(d);
  return Value::makeNumList(std::move(out));
}

Value rangeStep(double a, double b, double s) {
  if (s == 0 || (a < b && s < 0) || (a > b && s > 0))
    fail(fmt::format("Wrong increment in '{}:{}:{}'", a, b, s));
  checkListSize(std::floor((b - a) / s) + 1);
  std::vector<double> out;
  if (s > 0)
    for (double d = a; d <= b + s * 1e-10; d += s) out.push_back(d);
  else
    for (double d = a; d >= b + s * 1e-10; d += s) out.push_back(d);
  return Value::makeNumList(std::move(out));
}

// Builds one list from n stack items (numbers, strings or lists of either).
Value buildList(std::span<const Value> items) {
  bool strings = false;
  for (const auto& v : items)
    if (v.isString()) strings = true;
  if (strings) {
    std::vector<std::string> out;
    for (const auto& v : items) {
      if (!v.isString()) fail(fmt::format("A list mixes strings and {}", typeName(v.type())));
      auto s = v.toStrVector();
      out.insert(out.end(), s.begin(), s.end());
    }
    return Value::makeStrList(std::move(out));
  }
  return Value::makeNumList(flattenNumbers(items, "List"));
}

// An index (its integer part); values no int can hold are out of range.
int toIndex(const Value& v) {
  double d = toNumber(v, "Index");
  if (!(d > -2147483648.0 && d < 2147483648.0)) fail(fmt::format("Index {:g} out of range", d));
  return int(d);
}

// The name `base~{i}` stands for: base_i.
std::string tildeName(const Value& base, double i) {
  auto n = integerPart(i);
  if (!n) fail(fmt::format("~{{{:g}}}: the index is not a 64-bit integer", i));
  return toString(base, "~{}") + "_" + std::to_string(*n);
}

}  // namespace

void VM::stopAtCheckpoint() const {
  if (interrupt_ && *interrupt_) fail("Interrupted");
  fail(fmt::format("the script ran {} loop iterations and macro calls, the most -max_steps allows",
                   stepLimit_));
}

namespace {

[[noreturn]] void arityError(const NativeReg& nat, uint32_t n) {
  std::string want = nat.minArgs == nat.maxArgs ? fmt::format("{}", nat.minArgs)
                     : nat.maxArgs < 0          ? fmt::format("at least {}", nat.minArgs)
                                                : fmt::format("{} to {}", nat.minArgs, nat.maxArgs);
  fail(fmt::format("'{}' takes {} argument{}, not {}", nat.name, want,
                   nat.maxArgs == 1 && nat.minArgs == 1 ? "" : "s", n));
}

double applyOp(int op, double cur, double v) {
  switch (op) {
    case 1: return cur + v;
    case 2: return cur - v;
    case 3: return cur * v;
    case 4: return cur / v;
    default: return v;
  }
}

// CALL_NATIVE: checks the argument count, calls, and leaves the result in place of the
// arguments. Returns the new stack top.
Value* callNative(VM& vm, const NativeReg& nat, Value* sp, uint32_t argc, Value* spMax) {
  if (int(argc) < nat.minArgs || (nat.maxArgs >= 0 && int(argc) > nat.maxArgs))
    arityError(nat, argc);
  if (argc == 0 && sp >= spMax) fail("Value stack overflow (expression too large)");
  Value* args = sp - argc;
  Value result = nat.fn(vm, std::span<Value>(args, argc));
  while (sp > args) *--sp = Value();
  *sp++ = std::move(result);
  return sp;
}

// OPT_SET: `Option op= x` (op as in VM::assign).
void setOption(OptionAccess& options, uint32_t id, int view, uint32_t op, const Value& x) {
  if (op == 0) {
    options.set(int(id), view, x);
    return;
  }
  std::string name = options.name(int(id));
  double cur = toNumber(options.get(int(id), view), name.c_str());
  options.set(int(id), view, Value(applyOp(int(op), cur, toNumber(x, name.c_str()))));
}

}  // namespace

double toNumber(const Value& v, const char* what) {
  if (v.isNum()) return v.num();
  if (v.isNumList() && v.numList().size() == 1) return v.numList()[0];
  if (v.isNumList())
    fail(
        fmt::format("{}: a list of {} numbers where a number is needed", what, v.numList().size()));
  fail(fmt::format("{}: {} where a number is needed", what, typeName(v.type())));
}

const std::string& toString(const Value& v, const char* what) {
  if (v.isStr()) return v.str();
  if (v.isStrList() && v.strList().size() == 1) return v.strList()[0];
  fail(fmt::format("{}: {} where a string is needed", what, typeName(v.type())));
}

std::optional<long long> integerPart(double x) {
  // +-2^63 are exact doubles, and no double lies strictly between -2^63 - 1 and -2^63.
  if (!(x >= -9223372036854775808.0 && x < 9223372036854775808.0)) return std::nullopt;
  return (long long)x;
}

double bitwise(Op op, double a, double b) {
  auto toInt = [](double x) -> int32_t {
    if (std::isnan(x)) return 0;
    return int32_t(std::clamp(x, double(INT32_MIN), double(INT32_MAX)));
  };
  const int32_t x = toInt(a), y = toInt(b);
  switch (op) {
    case Op::BITOR: return double(x | y);
    case Op::BITAND: return double(x & y);
    case Op::SHL: return double(int32_t(uint32_t(x) << (uint32_t(y) & 31u)));
    default: return double(x >> (uint32_t(y) & 31u));
  }
}

double remainderOf(double a, double b) {
  auto x = integerPart(a), y = integerPart(b);
  if (!x || !y)
    fail(fmt::format("Operator '%' needs integers within 64 bits, got '{:g} % {:g}'", a, b));
  if (*y == 0) fail(fmt::format("Division by zero in '{:g} % {:g}'", a, b));
  if (*y == -1) return 0;  // LLONG_MIN % -1 overflows
  return double(*x % *y);
}

std::vector<double> flattenNumbers(std::span<const Value> items, const char* what) {
  std::vector<double> out;
  for (const auto& v : items) {
    if (v.isNum())
      out.push_back(v.num());
    else if (v.isNumList())
      out.insert(out.end(), v.numList().begin(), v.numList().end());
    else
      fail(fmt::format("{}: {} where a number is needed", what, typeName(v.type())));
  }
  return out;
}

VM::VM(Log& log) : log_(log), stack_(kStackSize) {
  sp_ = stack_.data();
  frames_.reserve(kMaxDepth + 2);  // frames are referred to while nested calls push more
}
VM::~VM() = default;

uint32_t VM::slot(std::string_view name) {
  auto it = slots_.find(std::string(name));
  if (it != slots_.end()) return it->second;
  uint32_t s = uint32_t(globals_.size());
  globals_.push_back({std::string(name), Value(), false});
  slots_.emplace(std::string(name), s);
  return s;
}

int VM::findSlot(std::string_view name) const {
  auto it = slots_.find(std::string(name));
  return it == slots_.end() ? -1 : int(it->second);
}

const Value* VM::lookup(std::string_view name) const {
  int s = findSlot(name);
  if (s < 0 || globals_[s].value.isNil()) return nullptr;
  return &globals_[s].value;
}

void VM::define(std::string_view name, Value v, bool fromCommandLine) {
  Global& g = globals_[slot(name)];
  g.value = std::move(v);
  g.fromCommandLine = fromCommandLine;
}

void VM::deleteAllVariables() {
  for (auto& g : globals_) {
    g.value = Value();
    g.fromCommandLine = false;
  }
}

void VM::registerNatives(std::span<const NativeReg> table) {
  for (const auto& r : table) {
    nativeIndex_[r.name] = int(natives_.size());
    natives_.push_back(r);
  }
}

int VM::findNative(std::string_view name) const {
  auto it = nativeIndex_.find(std::string(name));
  return it == nativeIndex_.end() ? -1 : it->second;
}

void VM::defineMacro(const std::string& name, std::shared_ptr<const Chunk> body) {
  macros_[name] = std::move(body);
}

std::string VM::VMNames::slot(uint32_t s) const {
  return s < vm->globals_.size() ? vm->globals_[s].name : "?";
}

std::string VM::VMNames::native(uint32_t i) const {
  return i < vm->natives_.size() ? vm->natives_[i].name : "?";
}

SourceLoc VM::currentLoc() const {
  if (frames_.empty()) return {};
  const Frame& f = frames_.back();
  return f.chunk->locAt(uint32_t(f.insn - f.chunk->code.data()));
}

std::string VM::scriptPath(const std::string& path, const std::string& fromFile,
                           const char* what) const {
  std::string full = resolvePath(path, fromFile);
  if (!sandbox_.empty() && !insideFolder(full, sandbox_))
    fail(fmt::format("{}: '{}' is outside the sandbox folder '{}' (-sandbox)", what, full,
                     sandboxShown_));
  return full;
}

std::string VM::currentFile() const { return frames_.empty() ? "" : frames_.back().chunk->file; }

std::string_view VM::currentText() const {
  return frames_.empty() ? std::string_view() : frames_.back().chunk->text;
}

uint32_t VM::dynamicSlot(Value name) { return slot(toString(name, "Variable name")); }

void VM::unknownVariable(uint32_t s) const {
  std::vector<std::string_view> defined;  // for "did you mean" (common/suggest.h)
  for (const Global& g : globals_)
    if (!g.value.isNil()) defined.push_back(g.name);
  fail(fmt::format("Unknown variable '{}'{}", globals_[s].name,
                   didYouMean(globals_[s].name, defined)));
}

Value VM::getScalar(uint32_t s) {
  const Value& v = globals_[s].value;
  switch (v.type()) {
    case Type::Nil: {
      Value out;
      if (nameFallback_ && nameFallback_(*this, globals_[s].name, out)) return out;
      unknownVariable(s);
    }
    case Type::NumList:
      if (v.numList().empty())
        fail(fmt::format("Empty list '{}' used as a number", globals_[s].name));
      return v.numList()[0];
    case Type::StrList:
      if (v.strList().empty())
        fail(fmt::format("Empty list '{}' used as a string", globals_[s].name));
      return Value::makeStr(v.strList()[0]);
    default: return v;
  }
}

Value VM::getList(uint32_t s) const {
  const Value& v = globals_[s].value;
  if (v.isNil()) unknownVariable(s);
  if (v.isNum()) return Value::makeNumList({v.num()});
  if (v.isStr()) return Value::makeStrList({v.str()});
  return v;
}

Value VM::getIndex(uint32_t s, const Value& index) const {
  const Value& v = globals_[s].value;
  int i = toIndex(index);
  size_t n = 0;
  switch (v.type()) {
    case Type::Nil: unknownVariable(s);
    case Type::Num:
      n = 1;
      if (i == 0) return v;
      break;
    case Type::Str:
      n = 1;
      if (i == 0) return v;
      break;
    case Type::NumList:
      n = v.numList().size();
      if (i >= 0 && size_t(i) < n) return v.numList()[i];
      break;
    case Type::StrList:
      n = v.strList().size();
      if (i >= 0 && size_t(i) < n) return Value::makeStr(v.strList()[i]);
      break;
  }
  fail(fmt::format("Index {} out of range in '{}' ({} item{})", i, globals_[s].name, n,
                   n == 1 ? "" : "s"));
}

Value VM::getSublist(uint32_t s, const Value& indices) const {
  auto idx = flattenNumbers(std::span(&indices, 1), "Index");
  const Value& v = globals_[s].value;
  if (v.isString()) {
    std::vector<std::string> out;
    for (double d : idx) out.push_back(toString(getIndex(s, d), "Index"));
    return Value::makeStrList(std::move(out));
  }
  std::vector<double> out;
  for (double d : idx) out.push_back(getIndex(s, d).num());
  return Value::makeNumList(std::move(out));
}

double VM::getSize(uint32_t s) const {
  const Value& v = globals_[s].value;
  switch (v.type()) {
    case Type::Nil: unknownVariable(s);
    case Type::NumList: return double(v.numList().size());
    case Type::StrList: return double(v.strList().size());
    default: return 1;
  }
}

void VM::checkOverwrite(Global& g) {
  if (!g.fromCommandLine) return;
  g.fromCommandLine = false;
  log_.warning(currentLoc(),
               fmt::format("'{}' given on the command line is overwritten by the script", g.name));
}

// Assignment with Gmsh's semantics: `x = v` creates a number, a string or (for more than
// one item, or the list form `x[] = ...`) a list; += and -= append to and remove from
// lists; other operators need numbers.
void VM::assign(uint32_t s, int op, bool listForm, Value v) {
  Global& g = globals_[s];
  Value& cur = g.value;
  if (v.isNil()) fail("Assignment of nothing");
  if (op == 0) {
    checkOverwrite(g);
    bool list = listForm || cur.isNumList() || cur.isStrList();
    if (v.isNumList() && v.numList().size() == 1 && !list)
      cur = v.numList()[0];
    else if (v.isStrList() && v.strList().size() == 1 && !list)
      cur = Value::makeStr(v.strList()[0]);
    else if (list && v.isNum())
      cur = Value::makeNumList({v.num()});
    else if (list && v.isStr())
      cur = Value::makeStrList({v.str()});
    else
      cur = std::move(v);
    return;
  }
  if (cur.isNil()) {
    if (!(listForm && (op == 1 || op == 2))) unknownVariable(s);
    cur = v.isString() ? Value::makeStrList({}) : Value::makeNumList({});
  }
  if (cur.isString() || v.isString()) {
    if (op != 1 || !cur.isString() || !v.isString())
      fail(fmt::format("Operator '{}' on '{}' needs numbers", kOpSymbols[op], g.name));
    if (cur.isStr()) cur = Value::makeStrList({cur.str()});
    auto add = v.toStrVector();
    auto& l = cur.mutableStrList();
    checkListSize(double(l.size() + add.size()));
    l.insert(l.end(), add.begin(), add.end());
    return;
  }
  if (cur.isNumList() || listForm) {
    if (cur.isNum()) cur = Value::makeNumList({cur.num()});
    if (op == 1) {
      auto& l = cur.mutableNumList();
      checkListSize(double(l.size() + (v.isNum() ? 1 : v.numList().size())));
      if (v.isNum())
        l.push_back(v.num());
      else
        l.insert(l.end(), v.numList().begin(), v.numList().end());
    } else if (op == 2) {
      auto& l = cur.mutableNumList();
      for (double x : v.toNumVector()) {
        auto it = std::find(l.begin(), l.end(), x);
        if (it != l.end()) l.erase(it);
      }
    } else {
      fail(fmt::format("Operators *= and /= are not available for lists ('{}')", g.name));
    }
    return;
  }
  double x = toNumber(v, kOpSymbols[op]);
  cur.setNum(applyOp(op, cur.num(), x));
}

// l[] += {items}: numbers go straight into the list; anything else takes assign().
void VM::append(uint32_t s, std::span<Value> items) {
  Value& cur = globals_[s].value;
  bool numbers = cur.isNumList() || cur.isNil();
  for (const auto& v : items) numbers = numbers && v.isNumeric();
  if (!numbers) {
    assign(s, 1, true, buildList(items));
    return;
  }
  if (cur.isNil()) cur = Value::makeNumList({});
  auto& l = cur.mutableNumList();
  size_t total = l.size();
  for (const auto& v : items) total += v.isNum() ? 1 : v.numList().size();
  checkListSize(double(total));
  for (const auto& v : items) {
    if (v.isNum())
      l.push_back(v.num());
    else
      l.insert(l.end(), v.numList().begin(), v.numList().end());
  }
}

void VM::assignIndex(uint32_t s, int op, const Value& index, const Value& v) {
  Global& g = globals_[s];
  Value& cur = g.value;
  int i = toIndex(index);
  if (i < 0) fail(fmt::format("Negative index {} in '{}'", i, g.name));
  if (v.isString()) {
    if (op != 0)
      fail(fmt::format("Operator '{}' on a string item of '{}'", kOpSymbols[op], g.name));
    if (cur.isNil()) cur = Value::makeStrList({});
    if (cur.isStr()) cur = Value::makeStrList({cur.str()});
    if (!cur.isStrList()) fail(fmt::format("Variable '{}' is not a list of strings", g.name));
    auto& l = cur.mutableStrList();
    checkListSize(double(i) + 1);
    if (l.size() < size_t(i) + 1) l.resize(i + 1);
    l[i] = v.str();
    return;
  }
  double x = toNumber(v, "Assignment");
  if (cur.isNil()) {
    if (op != 0) unknownVariable(s);
    cur = Value::makeNumList({});
  }
  if (cur.isNum()) {
    if (i == 0) {
      cur.setNum(applyOp(op, cur.num(), x));
      return;
    }
    cur = Value::makeNumList({cur.num()});
  }
  if (!cur.isNumList()) fail(fmt::format("Variable '{}' is not a list of numbers", g.name));
  auto& l = cur.mutableNumList();
  checkListSize(double(i) + 1);
  if (l.size() < size_t(i) + 1) l.resize(i + 1, 0.);
  l[i] = applyOp(op, l[i], x);
}

void VM::assignItems(uint32_t s, int op, const Value& indices, const Value& values) {
  auto idx = flattenNumbers(std::span(&indices, 1), "Index");
  if (values.isString()) {
    auto vs = values.toStrVector();
    if (vs.size() != idx.size()) fail("Incompatible array dimensions in affectation");
    for (size_t k = 0; k < idx.size(); ++k) assignIndex(s, op, idx[k], Value::makeStr(vs[k]));
    return;
  }
  auto vs = flattenNumbers(std::span(&values, 1), "Assignment");
  if (vs.size() != idx.size())
    fail(fmt::format("Incompatible array dimensions in affectation ({} indices, {} values)",
                     idx.size(), vs.size()));
  for (size_t k = 0; k < idx.size(); ++k) assignIndex(s, op, idx[k], vs[k]);
}

void VM::callMacro(const std::string& name) {
  auto it = macros_.find(name);
  if (it == macros_.end()) fail(fmt::format("Unknown macro '{}'", name));
  if (frames_.size() >= kMaxDepth) fail(fmt::format("Too many nested calls (calling '{}')", name));
  auto body = it->second;  // keeps the body alive if it redefines itself
  execute(*body);
}

void VM::run(std::shared_ptr<const Chunk> chunk) {
  alive_.push_back(chunk);
  Value* base = sp_;
  try {
    execute(*chunk);
  } catch (...) {
    while (sp_ > base) *--sp_ = Value();
    throw;
  }
}

#if defined(__GNUC__) || defined(__clang__)
#define GEOVM_COMPUTED_GOTO 1
#else
#define GEOVM_COMPUTED_GOTO 0
#endif

// The dispatch loop. `ip` is the next word to read (so ip - 1 lies inside the current
// instruction, which locates errors); the value stack grows from sp_.
void VM::execute(const Chunk& chunk) {
  const uint32_t* const code = chunk.code.data();
  const uint32_t* ip = code;  // errors are located at ip - 1: inside the current instruction
  const Value* k = chunk.constants.data();
  double regsLocal[48];
  std::vector<double> regsHeap;
  double* regs = regsLocal;
  if (chunk.numRegisters > 48) {
    regsHeap.resize(chunk.numRegisters);
    regs = regsHeap.data();
  }
  if (frames_.size() >= kMaxDepth) fail("Too many nested calls or includes");
  Value* sp = sp_;
  Value* const spMax = stack_.data() + kStackSize - 8;
  frames_.push_back({&chunk, ip});
  Frame& frame = frames_.back();
  size_t depth = frames_.size();

#define PUSH(v)                                                           \
  do {                                                                    \
    if (sp >= spMax) fail("Value stack overflow (expression too large)"); \
    *sp++ = (v);                                                          \
  } while (0)
#define POP() std::move(*--sp)
#define READ_SLOT(g, word) \
  uint32_t g = (word);     \
  if (g & kDynamicSlot) g = dynamicSlot(POP())
#define SYNC() (frame.insn = ip - 1, sp_ = sp)
#define RESYNC() (sp = sp_)

  try {
#if GEOVM_COMPUTED_GOTO
    static void* const kLabels[] = {
#define OP(name, nops, effect, doc) &&op_##name,
#include "vm/opcodes.def"
#undef OP
    };
#define CASE(name) op_##name:
#define NEXT goto* kLabels[*ip++]
    NEXT;
#else
#define CASE(name) case Op::name:
#define NEXT break
    for (;;) {
      switch (Op(*ip++)) {
#endif

    CASE(CONST) {
      const Value& c = k[*ip++];
      if (c.isNum() && sp < spMax) {
        (sp++)->initNum(c.num());
      } else {
        PUSH(c);
      }
      NEXT;
    }
    CASE(POP) {
      *--sp = Value();
      NEXT;
    }
    CASE(GET) {
      READ_SLOT(g, *ip++);
      const Value& v = globals_[g].value;
      if (v.isNum() && sp < spMax) {
        (sp++)->initNum(v.num());
      } else {
        PUSH(getScalar(g));
      }
      NEXT;
    }
    CASE(GET_LIST) {
      READ_SLOT(g, *ip++);
      PUSH(getList(g));
      NEXT;
    }
    CASE(GET_INDEX) {
      READ_SLOT(g, *ip++);
      const Value& v = globals_[g].value;
      Value& i = sp[-1];
      if (v.isNumList() && i.isNum()) {
        // Truncated towards zero, as the slow path; compared as a double first, since
        // converting a number no int holds (1e30, NaN) is undefined.
        const double x = i.num();
        if (x > -1. && x < double(v.numList().size())) {
          i.setNum(v.numList()[size_t(x < 0. ? 0. : x)]);
          NEXT;
        }
      }
      i = getIndex(g, i);
      NEXT;
    }
    CASE(GET_SUBLIST) {
      READ_SLOT(g, *ip++);
      sp[-1] = getSublist(g, sp[-1]);
      NEXT;
    }
    CASE(GET_SIZE) {
      READ_SLOT(g, *ip++);
      PUSH(getSize(g));
      NEXT;
    }
    CASE(EXISTS) {
      READ_SLOT(g, *ip++);
      PUSH(globals_[g].value.isNil() ? 0. : 1.);
      NEXT;
    }
    CASE(ASSIGN) {
      READ_SLOT(g, ip[0]);
      int op = int(ip[1]);
      bool listForm = ip[2];
      ip += 3;
      Value& cur = globals_[g].value;
      Value& v = sp[-1];
      if (cur.isNum() && v.isNum() && !listForm && !globals_[g].fromCommandLine) {
        cur.initNum(applyOp(op, cur.num(), v.num()));
        (--sp)->clearNum();
        NEXT;
      }
      assign(g, op, listForm, POP());
      NEXT;
    }
    CASE(ASSIGN_INDEX) {
      READ_SLOT(g, ip[0]);
      int op = int(ip[1]);
      ip += 2;
      assignIndex(g, op, sp[-2], sp[-1]);
      *--sp = Value();
      *--sp = Value();
      NEXT;
    }
    CASE(ASSIGN_ITEMS) {
      READ_SLOT(g, ip[0]);
      int op = int(ip[1]);
      ip += 2;
      assignItems(g, op, sp[-2], sp[-1]);
      *--sp = Value();
      *--sp = Value();
      NEXT;
    }
    CASE(TILDE) {
      sp[-2] = Value::makeStr(tildeName(sp[-2], toNumber(sp[-1], "~{}")));
      *--sp = Value();
      NEXT;
    }
    CASE(FOR_COUNTER) {
      PUSH(regs[*ip++]);
      NEXT;
    }
    CASE(APPEND) {
      READ_SLOT(g, ip[0]);
      uint32_t n = ip[1];
      ip += 2;
      append(g, std::span<Value>(sp - n, n));
      for (uint32_t i = 0; i < n; ++i) *--sp = Value();
      NEXT;
    }
    CASE(UNDEFINE) {
      READ_SLOT(g, *ip++);
      globals_[g].value = Value();
      NEXT;
    }
#define BINARY(name)                                \
  CASE(name) {                                      \
    Value& a = sp[-2];                              \
    Value& b = sp[-1];                              \
    if (a.isNum() && b.isNum()) {                   \
      a.initNum(arith(Op::name, a.num(), b.num())); \
      (--sp)->clearNum();                           \
      NEXT;                                         \
    }                                               \
    a = arithValues(Op::name, a, b);                \
    *--sp = Value();                                \
    NEXT;                                           \
  }
    BINARY(ADD)
    BINARY(SUB)
    BINARY(MUL)
    CASE(DIV) {
      Value& a = sp[-2];
      Value& b = sp[-1];
      if (a.isNum() && b.isNum() && b.num() != 0) {
        a.setNum(a.num() / b.num());
      } else {
        a = divide(Op::DIV, a, b);
      }
      *--sp = Value();
      NEXT;
    }
    CASE(MOD) {
      Value& a = sp[-2];
      Value& b = sp[-1];
      a = divide(Op::MOD, a, b);
      *--sp = Value();
      NEXT;
    }
    BINARY(POW)
    BINARY(EQ)
    BINARY(NE)
    BINARY(LT)
    BINARY(LE)
    BINARY(GT)
    BINARY(GE)
    BINARY(AND)
    BINARY(OR)
    BINARY(BITOR)
    BINARY(BITAND)
    BINARY(SHL)
    BINARY(SHR)
#undef BINARY
#define BINARY_K(name, base)                        \
  CASE(name) {                                      \
    Value& a = sp[-1];                              \
    const Value& b = k[*ip++];                      \
    if (a.isNum()) {                                \
      a.initNum(arith(Op::base, a.num(), b.num())); \
      NEXT;                                         \
    }                                               \
    a = arithValues(Op::base, a, b);                \
    NEXT;                                           \
  }
    BINARY_K(ADD_K, ADD)
    BINARY_K(SUB_K, SUB)
    BINARY_K(MUL_K, MUL)
    BINARY_K(DIV_K, DIV)
    BINARY_K(EQ_K, EQ)
    BINARY_K(NE_K, NE)
    BINARY_K(LT_K, LT)
    BINARY_K(LE_K, LE)
    BINARY_K(GT_K, GT)
    BINARY_K(GE_K, GE)
#undef BINARY_K
    CASE(NEG) {
      Value& a = sp[-1];
      if (a.isNum())
        a.setNum(-a.num());
      else
        a = unaryValue(true, a);
      NEXT;
    }
    CASE(NOT) {
      Value& a = sp[-1];
      if (a.isNum())
        a.setNum(!a.num());
      else
        a = unaryValue(false, a);
      NEXT;
    }
    CASE(LIST) {
      uint32_t n = *ip++;
      if (n == 0) {
        PUSH(Value::makeNumList({}));
        NEXT;
      }
      sp[-int(n)] = buildList(std::span<const Value>(sp - n, n));
      for (uint32_t i = 1; i < n; ++i) *--sp = Value();
      NEXT;
    }
    CASE(RANGE) {
      double b = toNumber(sp[-1], "Range");
      double a = toNumber(sp[-2], "Range");
      *--sp = Value();
      sp[-1] = range(a, b);
      NEXT;
    }
    CASE(RANGE_STEP) {
      double s = toNumber(sp[-1], "Range");
      double b = toNumber(sp[-2], "Range");
      double a = toNumber(sp[-3], "Range");
      *--sp = Value();
      *--sp = Value();
      sp[-1] = rangeStep(a, b, s);
      NEXT;
    }
    CASE(INDEX) {
      int n = toIndex(sp[-1]);
      *--sp = Value();
      Value& l = sp[-1];
      size_t size = l.isNumList() ? l.numList().size() : l.isStrList() ? l.strList().size() : 1;
      if (n < 0 || size_t(n) >= size)
        fail(fmt::format("Index {} out of range ({} item{})", n, size, size == 1 ? "" : "s"));
      if (l.isNumList())
        l = l.numList()[n];
      else if (l.isStrList())
        l = Value::makeStr(l.strList()[n]);
      NEXT;
    }
    CASE(JUMP) {
      int32_t off = int32_t(*ip++);
      ip += off;
      NEXT;
    }
    CASE(JUMP_FALSE) {
      int32_t off = int32_t(*ip++);
      if (sp[-1].isNum()) {
        (--sp)->clearNum();
        if (sp->num() == 0) ip += off;
        NEXT;
      }
      double c = toNumber(sp[-1], "Condition");
      *--sp = Value();
      if (c == 0) ip += off;
      NEXT;
    }
    CASE(JUMP_CMP_K) {
      Op cmp = Op(ip[0]);
      const Value& kv = k[ip[1]];
      int32_t off = int32_t(ip[2]);
      ip += 3;
      Value& a = sp[-1];
      double r;
      if (a.isNum()) {
        r = arith(cmp, a.num(), kv.num());
        (--sp)->clearNum();
      } else {
        r = toNumber(arithValues(cmp, a, kv), "Condition");
        *--sp = Value();
      }
      if (r == 0) ip += off;
      NEXT;
    }
    CASE(FOR_INIT) {
      uint32_t r = ip[0], g = ip[1];
      int32_t off = int32_t(ip[2]);
      ip += 3;
      double s = toNumber(sp[-1], "For");
      double b = toNumber(sp[-2], "For");
      double a = toNumber(sp[-3], "For");
      for (int i = 0; i < 3; ++i) *--sp = Value();
      if (s == 0) fail("For loop with a zero step");
      regs[r] = a, regs[r + 1] = b, regs[r + 2] = s;
      if ((s > 0 && a <= b) || (s < 0 && a >= b)) {
        if (g != kNoVariable) globals_[g].value.setNum(a);
      } else {
        ip += off;
      }
      NEXT;
    }
    CASE(FOR_NEXT) {
      uint32_t r = ip[0], g = ip[1];
      int32_t off = int32_t(ip[2]);
      ip += 3;
      double x = regs[r] += regs[r + 2];
      double s = regs[r + 2], b = regs[r + 1];
      if ((s > 0 && x <= b) || (s < 0 && x >= b)) {
        if (atCheckpoint()) stopAtCheckpoint();
        if (g != kNoVariable) {
          Value& v = globals_[g].value;
          if (v.isNum())
            v.initNum(x);
          else
            v.setNum(x);
        }
        ip += off;
      }
      NEXT;
    }
    CASE(CALL_NATIVE) {
      uint32_t i = ip[0], n = ip[1];
      ip += 2;
      SYNC();
      sp = callNative(*this, natives_[i], sp, n, spMax);
      NEXT;
    }
    CASE(DEF_MACRO) {
      uint32_t name = ip[0], c = ip[1];
      ip += 2;
      defineMacro(k[name].str(), chunk.children[c]);
      NEXT;
    }
    CASE(CALL_MACRO) {
      uint32_t w = *ip++;
      if (atCheckpoint()) stopAtCheckpoint();
      SYNC();  // a computed name stays on the stack, below the macro's values, until it returns
      callMacro((w & kDynamicSlot) ? toString(sp[-1], "Call") : k[w].str());
      RESYNC();
      if (w & kDynamicSlot) *--sp = Value();
      NEXT;
    }
    CASE(INCLUDE) {
      SYNC();  // the path stays on the stack while the file runs
      if (!includeHook_) fail("Include is not available here");
      includeHook_(*this, toString(sp[-1], "Include"), chunk.locAt(uint32_t(ip - 1 - code)));
      RESYNC();
      *--sp = Value();
      NEXT;
    }
    CASE(MERGE) {
      SYNC();
      if (!mergeHook_) fail("Merge is not available here");
      mergeHook_(*this, toString(sp[-1], "Merge"), chunk.locAt(uint32_t(ip - 1 - code)));
      RESYNC();
      *--sp = Value();
      NEXT;
    }
    CASE(OPT_GET) {
      uint32_t id = ip[0], view = ip[1];
      ip += 2;
      int v = view ? toIndex(sp[-1]) : -1;
      if (view) *--sp = Value();
      SYNC();
      PUSH(options_->get(int(id), v));
      NEXT;
    }
    CASE(OPT_SET) {
      uint32_t id = ip[0], view = ip[1], op = ip[2];
      ip += 3;
      int v = view ? toIndex(sp[-2]) : -1;
      SYNC();
      setOption(*options_, id, v, op, sp[-1]);
      *--sp = Value();
      if (view) *--sp = Value();
      NEXT;
    }
    CASE(FAIL) { fail(k[*ip].str()); }
    CASE(RETURN) {
      sp_ = sp;
      frames_.resize(depth - 1);
      return;
    }
#if !GEOVM_COMPUTED_GOTO
    default: fail("Bad opcode");
  }
}
#endif
}
catch (ScriptError& e) {
  e.setLocIfUnknown(chunk.locAt(uint32_t(ip - 1 - code)));
  sp_ = sp;
  frames_.resize(depth - 1);
  throw;
}
// A command that asked for more memory than there is (or than -max_memory allows), or
// a string past its maximum size: a script error at the statement, not an abort. What
// the failed allocation would have held was never made, so reporting it can allocate.
catch (const std::bad_alloc&) {
  sp_ = sp;
  frames_.resize(depth - 1);
  throw ScriptError(chunk.locAt(uint32_t(ip - 1 - code)), kOutOfMemoryMessage);
}
catch (const std::length_error&) {
  sp_ = sp;
  frames_.resize(depth - 1);
  throw ScriptError(chunk.locAt(uint32_t(ip - 1 - code)),
                    "A string or list longer than its maximum size");
}
catch (...) {
  sp_ = sp;
  frames_.resize(depth - 1);
  throw;
}
#undef PUSH
#undef POP
#undef READ_SLOT
#undef SYNC
#undef RESYNC
#undef CASE
#undef NEXT
}

}  // namespace geovm::vm
