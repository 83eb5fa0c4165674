// The MathEval expression compiler (recursive descent straight to bytecode) and the
// bytecode evaluator (see field_expr.h).
#include "mesh/fields/field_expr.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace geovm::mesh {
namespace {

using Fn1 = double (*)(double);
using Fn2 = double (*)(double, double);

double sqr(double a) { return a * a; }
double sign(double a) { return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0; }
double step(double a) { return a >= 0 ? 1.0 : 0.0; }
double fmin2(double a, double b) { return std::min(a, b); }
double fmax2(double a, double b) { return std::max(a, b); }

struct Func1 {
  const char* name;
  Fn1 fn;
};
struct Func2 {
  const char* name;
  Fn2 fn;
};

// Functions of one and two arguments (names compared without case).
const Func1 kFunc1[] = {
    {"sin", [](double a) { return std::sin(a); }},
    {"cos", [](double a) { return std::cos(a); }},
    {"tan", [](double a) { return std::tan(a); }},
    {"asin", [](double a) { return std::asin(a); }},
    {"acos", [](double a) { return std::acos(a); }},
    {"atan", [](double a) { return std::atan(a); }},
    {"sinh", [](double a) { return std::sinh(a); }},
    {"cosh", [](double a) { return std::cosh(a); }},
    {"tanh", [](double a) { return std::tanh(a); }},
    {"exp", [](double a) { return std::exp(a); }},
    {"log", [](double a) { return std::log(a); }},
    {"ln", [](double a) { return std::log(a); }},
    {"log10", [](double a) { return std::log10(a); }},
    {"sqrt", [](double a) { return std::sqrt(a); }},
    {"abs", [](double a) { return std::fabs(a); }},
    {"fabs", [](double a) { return std::fabs(a); }},
    {"floor", [](double a) { return std::floor(a); }},
    {"ceil", [](double a) { return std::ceil(a); }},
    {"round", [](double a) { return std::round(a); }},
    {"trunc", [](double a) { return std::trunc(a); }},
    {"int", [](double a) { return std::trunc(a); }},
    {"sqr", sqr},
    {"sign", sign},
    {"step", step},
};
const Func2 kFunc2[] = {
    {"atan2", [](double a, double b) { return std::atan2(a, b); }},
    {"pow", [](double a, double b) { return std::pow(a, b); }},
    {"fmod", [](double a, double b) { return std::fmod(a, b); }},
    {"hypot", [](double a, double b) { return std::hypot(a, b); }},
    {"min", fmin2},
    {"max", fmax2},
};

bool sameNoCase(std::string_view a, const char* b) {
  size_t n = 0;
  for (; b[n]; ++n)
    if (n >= a.size() || std::tolower(static_cast<unsigned char>(a[n])) != b[n]) return false;
  return n == a.size();
}

struct ParseError {
  std::string what;
};

}  // namespace

// Parses and emits in one pass; `depth_` follows the stack depth the code reaches.
class ExprCompiler {
 public:
  ExprCompiler(std::string_view s, FieldExpression& out) : s_(s), out_(out) {}

  void run() {
    expr();
    skipSpace();
    if (pos_ < s_.size()) fail(fmt::format("unexpected '{}'", s_[pos_]));
  }

 private:
  std::string_view s_;
  size_t pos_ = 0;
  FieldExpression& out_;
  int depth_ = 0;

  [[noreturn]] void fail(const std::string& what) {
    throw ParseError{fmt::format("{} at character {}", what, pos_ + 1)};
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(std::string_view tok) {
    skipSpace();
    if (s_.substr(pos_, tok.size()) != tok) return false;
    // '<' must not take the first character of '<=' (and so on).
    if (tok.size() == 1 && pos_ + 1 < s_.size() && s_[pos_ + 1] == '=' &&
        std::string_view("<>!=").find(tok[0]) != std::string_view::npos)
      return false;
    pos_ += tok.size();
    return true;
  }
  void emit(FieldExpression::Op op, int arg = 0, double v = 0) {
    using Op = FieldExpression::Op;
    out_.code_.push_back({op, arg, v});
    if (op == Op::Const || op == Op::X || op == Op::Y || op == Op::Z || op == Op::Field ||
        op == Op::Var) {
      if (++depth_ > FieldExpression::kMaxStack) fail("expression too deeply nested");
    } else if (op != Op::Neg && op != Op::Not && op != Op::Call1) {
      --depth_;  // binary operators and two-argument functions pop one more than they push
    }
  }

  void expr() { logicalOr(); }
  void logicalOr() {
    logicalAnd();
    while (accept("||")) logicalAnd(), emit(FieldExpression::Op::Or);
  }
  void logicalAnd() {
    comparison();
    while (accept("&&")) comparison(), emit(FieldExpression::Op::And);
  }
  void comparison() {
    using Op = FieldExpression::Op;
    additive();
    for (;;) {
      Op op;
      if (accept("<="))
        op = Op::Le;
      else if (accept(">="))
        op = Op::Ge;
      else if (accept("=="))
        op = Op::Eq;
      else if (accept("!="))
        op = Op::Ne;
      else if (accept("<"))
        op = Op::Lt;
      else if (accept(">"))
        op = Op::Gt;
      else
        return;
      additive();
      emit(op);
    }
  }
  void additive() {
    using Op = FieldExpression::Op;
    multiplicative();
    for (;;) {
      if (accept("+"))
        multiplicative(), emit(Op::Add);
      else if (accept("-"))
        multiplicative(), emit(Op::Sub);
      else
        return;
    }
  }
  void multiplicative() {
    using Op = FieldExpression::Op;
    unary();
    for (;;) {
      if (accept("*"))
        unary(), emit(Op::Mul);
      else if (accept("/"))
        unary(), emit(Op::Div);
      else if (accept("%"))
        unary(), emit(Op::Mod);
      else
        return;
    }
  }
  void unary() {
    if (accept("-")) return unary(), emit(FieldExpression::Op::Neg);
    if (accept("+")) return unary();
    if (accept("!")) return unary(), emit(FieldExpression::Op::Not);
    power();
  }
  // a^b binds tighter than unary minus on its left and is right-associative.
  void power() {
    primary();
    if (accept("^")) unary(), emit(FieldExpression::Op::Pow);
  }
  void primary() {
    skipSpace();
    if (pos_ >= s_.size()) fail("unexpected end of expression");
    char c = s_[pos_];
    if (accept("(")) {
      expr();
      if (!accept(")")) fail("missing ')'");
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    fail(fmt::format("unexpected '{}'", c));
  }
  void number() {
    const char* begin = s_.data() + pos_;
    std::string text(begin, s_.size() - pos_);  // strtod needs a terminated string
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) fail("invalid number");
    pos_ += size_t(end - text.c_str());
    emit(FieldExpression::Op::Const, 0, v);
  }
  void name() {
    using Op = FieldExpression::Op;
    size_t start = pos_;
    while (pos_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      ++pos_;
    std::string_view id = s_.substr(start, pos_ - start);
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == '(') return call(id, start);
    if (id == "x") return emit(Op::X);
    if (id == "y") return emit(Op::Y);
    if (id == "z") return emit(Op::Z);
    for (size_t i = 0; i < out_.variables_.size(); ++i)
      if (id == out_.variables_[i]) return emit(Op::Var, int(i));
    if (out_.variables_.empty() && id.size() > 1 && id[0] == 'F' &&
        std::all_of(id.begin() + 1, id.end(), ::isdigit))
      return emit(Op::Field, fieldSlot(std::atoi(std::string(id.substr(1)).c_str())));
    if (sameNoCase(id, "pi")) return emit(Op::Const, 0, M_PI);
    if (id == "e") return emit(Op::Const, 0, M_E);
    pos_ = start;
    std::string known = "x, y, z";
    for (const char* v : out_.variables_) known += std::string(", ") + v;
    if (out_.variables_.empty()) known += " and F<tag>";
    fail(fmt::format("unknown variable '{}' (the variables are {}, the constants Pi and e)", id,
                     known));
  }
  int fieldSlot(int tag) {
    auto& f = out_.fields_;
    auto it = std::find(f.begin(), f.end(), tag);
    if (it != f.end()) return int(it - f.begin());
    if (int(f.size()) >= FieldExpression::kMaxFields)
      fail(fmt::format("more than {} different fields", FieldExpression::kMaxFields));
    f.push_back(tag);
    return int(f.size()) - 1;
  }
  void call(std::string_view id, size_t start) {
    accept("(");
    int argc = 0;
    if (!accept(")")) {
      do {
        expr();
        ++argc;
      } while (accept(","));
      if (!accept(")")) fail("missing ')' after the arguments");
    }
    for (size_t i = 0; i < std::size(kFunc1); ++i)
      if (sameNoCase(id, kFunc1[i].name)) {
        if (argc != 1) break;
        return emit(FieldExpression::Op::Call1, int(i));
      }
    for (size_t i = 0; i < std::size(kFunc2); ++i)
      if (sameNoCase(id, kFunc2[i].name)) {
        if (argc != 2) break;
        return emit(FieldExpression::Op::Call2, int(i));
      }
    pos_ = start;
    std::string names;
    for (const Func1& f : kFunc1) names += std::string(names.empty() ? "" : ", ") + f.name;
    for (const Func2& f : kFunc2) names += std::string(", ") + f.name + "(a, b)";
    fail(fmt::format("unknown function '{}' with {} argument(s) (known: {})", id, argc, names));
  }
};

bool FieldExpression::compile(std::string_view source, std::string& error,
                              std::span<const char* const> variables) {
  code_.clear();
  fields_.clear();
  variables_ = variables;
  try {
    ExprCompiler(source, *this).run();
  } catch (const ParseError& e) {
    code_.clear();
    fields_.clear();
    error = e.what;
  }
  variables_ = {};
  return !code_.empty();
}

double FieldExpression::eval(double x, double y, double z, const double* fieldValues,
                             const double* vars) const {
  double st[kMaxStack];
  int sp = 0;  // number of values on the stack
  for (const Instr& in : code_) {
    switch (in.op) {
      case Op::Const: st[sp++] = in.value; break;
      case Op::X: st[sp++] = x; break;
      case Op::Y: st[sp++] = y; break;
      case Op::Z: st[sp++] = z; break;
      case Op::Field: st[sp++] = fieldValues[in.arg]; break;
      case Op::Var: st[sp++] = vars[in.arg]; break;
      case Op::Neg: st[sp - 1] = -st[sp - 1]; break;
      case Op::Not: st[sp - 1] = st[sp - 1] == 0 ? 1.0 : 0.0; break;
      case Op::Call1: st[sp - 1] = kFunc1[in.arg].fn(st[sp - 1]); break;
      default: {
        const double b = st[--sp], a = st[sp - 1];
        double r = 0;
        switch (in.op) {
          case Op::Add: r = a + b; break;
          case Op::Sub: r = a - b; break;
          case Op::Mul: r = a * b; break;
          case Op::Div: r = a / b; break;
          case Op::Pow: r = std::pow(a, b); break;
          case Op::Mod: r = std::fmod(a, b); break;
          case Op::Lt: r = a < b; break;
          case Op::Gt: r = a > b; break;
          case Op::Le: r = a <= b; break;
          case Op::Ge: r = a >= b; break;
          case Op::Eq: r = a == b; break;
          case Op::Ne: r = a != b; break;
          case Op::And: r = (a != 0) && (b != 0); break;
          case Op::Or: r = (a != 0) || (b != 0); break;
          case Op::Call2: r = kFunc2[in.arg].fn(a, b); break;
          default: break;
        }
        st[sp - 1] = r;
      }
    }
  }
  return sp == 1 ? st[0] : 0.0;
}

}  // namespace geovm::mesh
