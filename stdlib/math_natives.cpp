// The built-in math functions of the manual (§2.1.6): Sin, Sqrt, Atan2, Fmod, Rand...
// They follow the C library on domain errors (Sqrt(-1) is NaN, Log(0) is -inf), as Gmsh.
#include <cmath>
#include <random>

#include "stdlib/natives.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

using vm::Value;
using Args = std::span<Value>;

// clang-format off
#define GEOVM_UNARY(NAME, EXPR)                               \
  Value NAME(vm::VM&, Args a) {                              \
    double x = argNum(a, 0, #NAME);                          \
    return EXPR;                                             \
  }
#define GEOVM_BINARY(NAME, EXPR)                              \
  Value NAME(vm::VM&, Args a) {                              \
    double x = argNum(a, 0, #NAME), y = argNum(a, 1, #NAME); \
    return EXPR;                                             \
  }
// clang-format on

GEOVM_UNARY(Acos, std::acos(x))
GEOVM_UNARY(Asin, std::asin(x))
GEOVM_UNARY(Atan, std::atan(x))
GEOVM_UNARY(Ceil, std::ceil(x))
GEOVM_UNARY(Cos, std::cos(x))
GEOVM_UNARY(Cosh, std::cosh(x))
GEOVM_UNARY(Exp, std::exp(x))
GEOVM_UNARY(Fabs, std::fabs(x))
GEOVM_UNARY(Floor, std::floor(x))
GEOVM_UNARY(Log, std::log(x))
GEOVM_UNARY(Log10, std::log10(x))
GEOVM_UNARY(Round, std::floor(x + 0.5))  // Gmsh rounds halves up
GEOVM_UNARY(Sqrt, std::sqrt(x))
GEOVM_UNARY(Sin, std::sin(x))
GEOVM_UNARY(Sinh, std::sinh(x))
GEOVM_UNARY(Tan, std::tan(x))
GEOVM_UNARY(Tanh, std::tanh(x))
GEOVM_BINARY(Atan2, std::atan2(x, y))
GEOVM_BINARY(Fmod, std::fmod(x, y))
GEOVM_BINARY(Hypot, std::hypot(x, y))
GEOVM_BINARY(Max, std::max(x, y))
GEOVM_BINARY(Min, std::min(x, y))
#undef GEOVM_UNARY
#undef GEOVM_BINARY

// Rand(x): a pseudo-random number in [0, x], from the session's generator.
Value Rand(vm::VM& vm, Args a) {
  double x = argNum(a, 0, "Rand");
  auto& rng = Session::of(vm).rng;
  return x * std::uniform_real_distribution<double>(0, 1)(rng);
}

// Abs: absolute value of a number or of every item of a list.
Value Abs(vm::VM&, Args a) {
  if (a[0].isNumList()) {
    std::vector<double> out;
    for (double d : a[0].numList()) out.push_back(std::fabs(d));
    return Value::makeNumList(std::move(out));
  }
  return std::fabs(argNum(a, 0, "Abs"));
}

// clang-format off
const vm::NativeReg kMathNatives[] = {
    {"Acos", 1, 1, Acos},   {"ArcCos", 1, 1, Acos}, {"Asin", 1, 1, Asin},
    {"ArcSin", 1, 1, Asin}, {"Atan", 1, 1, Atan},   {"ArcTan", 1, 1, Atan},
    {"Atan2", 2, 2, Atan2}, {"ArcTan2", 2, 2, Atan2}, {"Ceil", 1, 1, Ceil},
    {"Cos", 1, 1, Cos},     {"Cosh", 1, 1, Cosh},   {"Exp", 1, 1, Exp},
    {"Fabs", 1, 1, Fabs},   {"Fmod", 2, 2, Fmod},   {"Modulo", 2, 2, Fmod},
    {"Floor", 1, 1, Floor}, {"Hypot", 2, 2, Hypot}, {"Log", 1, 1, Log},
    {"Log10", 1, 1, Log10}, {"Max", 2, 2, Max},     {"Min", 2, 2, Min},
    {"Rand", 1, 1, Rand},   {"Round", 1, 1, Round}, {"Sqrt", 1, 1, Sqrt},
    {"Sin", 1, 1, Sin},     {"Sinh", 1, 1, Sinh},   {"Tan", 1, 1, Tan},
    {"Tanh", 1, 1, Tanh},   {"Abs", 1, 1, Abs},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> mathNatives() { return kMathNatives; }

}  // namespace geovm::stdlib
