// Integer conversions of script numbers (doubles) that are defined for every double:
// Gmsh's '%' and the other places where a number becomes an integer. C++ leaves the
// conversion of NaN, infinities and out-of-range values undefined, and LLONG_MIN % -1
// traps, so these are checked here once, for the VM and the compiler's folding.
#pragma once
#include <cstdint>
#include <optional>

namespace geovm::vm {

enum class Op : uint32_t;

// The integer part of x as a 64-bit integer; nothing for NaN, infinities and values
// outside [-2^63, 2^63).
std::optional<long long> integerPart(double x);

// Gmsh's a % b: the remainder of the integer parts (with the sign of a). ScriptError
// when either is not a 64-bit integer or b's integer part is 0; x % -1 is 0 for every x.
double remainderOf(double a, double b);

// Gmsh's a | b, a & b, a << b and a >> b (op BITOR, BITAND, SHL, SHR): on the operands
// converted to int as C's (int) cast, NaN giving 0 and values beyond the int range its
// nearest end; the shift count is taken modulo 32, as the processor Gmsh runs on does.
double bitwise(Op op, double a, double b);

}  // namespace geovm::vm
