// The list functions of the manual (§2.1.2): List, Unique, LinSpace, LogSpace, Find,
// ListFromFile. (Abs is with the math functions; sublists and # are instructions.)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "stdlib/natives.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

using vm::Value;
using Args = std::span<Value>;

std::vector<double> numbers(Args a, const char* fn) { return vm::flattenNumbers(a, fn); }

// List[l]: the list itself (numbers or strings).
Value List(vm::VM&, Args a) {
  if (a.size() == 1 && a[0].isString()) return Value::makeStrList(a[0].toStrVector());
  return Value::makeNumList(numbers(a, "List"));
}

// Unique: the items sorted, duplicates removed.
Value Unique(vm::VM&, Args a) {
  auto v = numbers(a, "Unique");
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return Value::makeNumList(std::move(v));
}

std::vector<double> linSpace(Args a, const char* fn) {
  double from = argNum(a, 0, fn), to = argNum(a, 1, fn);
  double n = argNum(a, 2, fn);
  if (n < 1)
    throw ScriptError(fmt::format("{}: the number of points must be at least 1, not {}", fn, n));
  std::vector<double> out;
  int count = int(n);
  for (int i = 0; i < count; ++i)
    out.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
  return out;
}

// LinSpace(a, b, n): n numbers evenly spaced from a to b.
Value LinSpace(vm::VM&, Args a) { return Value::makeNumList(linSpace(a, "LinSpace")); }

// LogSpace(a, b, n): n numbers from 10^a to 10^b, evenly spaced in logarithm.
Value LogSpace(vm::VM&, Args a) {
  auto v = linSpace(a, "LogSpace");
  for (double& d : v) d = std::pow(10., d);
  return Value::makeNumList(std::move(v));
}

// The catenary y(x) = a + cosh(b (x - c)) / b through (x0, y0) and (x1, y1) whose lowest
// value is ys (a = ys - 1/b): b and c by Newton's method with a finite-difference
// Jacobian, started at b = 1/(x1 - x0), c = (x0 + x1)/2, as Gmsh's newton_fd (at most 100
// steps, relative step 1e-4, done when the step is below 1e-6 |x1 - x0|, given up when
// |(b, c)| exceeds 1e6, or at an exact zero). Fills y at the n points strictly between x0
// and x1; false when the curve leaves [ys, max(y0, y1)] (beyond 1e-6 of its height). When
// Newton's method fails, y is left as it is (zeros) and true returned, as Gmsh does.
bool catenary(double x0, double x1, double y0, double y1, double ys, std::vector<double>& y) {
  auto f = [&](double b, double c, double r[2]) {
    r[0] = ys - 1 / b + std::cosh(b * (x0 - c)) / b - y0;
    r[1] = ys - 1 / b + std::cosh(b * (x1 - c)) / b - y1;
  };
  if (x0 == x1) return true;
  double v[2] = {1. / (x1 - x0), (x0 + x1) / 2.};
  const double tol = 1e-6 * std::fabs(x1 - x0);
  bool solved = false;
  for (int it = 0; it < 100 && !solved; ++it) {
    if (std::hypot(v[0], v[1]) > 1e6) return true;
    double r[2], re[2], J[2][2];
    f(v[0], v[1], r);
    if (r[0] == 0. && r[1] == 0.) break;
    for (int j = 0; j < 2; ++j) {
      const double h = v[j] == 0. ? 1e-4 : 1e-4 * std::fabs(v[j]);
      v[j] += h;
      f(v[0], v[1], re);
      v[j] -= h;
      for (int i = 0; i < 2; ++i) J[i][j] = (re[i] - r[i]) / h;
    }
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (det == 0. || !std::isfinite(det)) return true;
    const double d0 = (r[0] * J[1][1] - J[0][1] * r[1]) / det;
    const double d1 = (J[0][0] * r[1] - J[1][0] * r[0]) / det;
    v[0] -= d0, v[1] -= d1;
    solved = std::hypot(d0, d1) < tol;
  }
  if (!solved) return true;
  const double a = ys - 1 / v[0], tolY = 1e-6 * std::fabs(std::max(y0, y1) - ys);
  const size_t n = y.size();
  for (size_t i = 0; i < n; ++i) {
    const double x = x0 + double(i + 1) * (x1 - x0) / double(n + 1);
    y[i] = a + std::cosh(v[0] * (x - v[1])) / v[0];
    if (y[i] > std::max(y0, y1) + tolY || y[i] < ys - tolY) return false;
  }
  return true;
}

// Catenary(x0, x1, y0, y1, ys, n): n heights of the catenary above (see catenary), or with
// Gmsh's warning the straight line's when it leaves its range.
Value Catenary(vm::VM& vm, Args a) {
  double p[6];
  for (size_t i = 0; i < 6; ++i) p[i] = argNum(a, i, "Catenary");
  if (!(p[5] >= 0 && p[5] <= 1e8))
    throw ScriptError(
        fmt::format("Catenary: the number of points must be 0 to 1e8, not {:g}", p[5]));
  std::vector<double> y(static_cast<size_t>(p[5]));
  if (!catenary(p[0], p[1], p[2], p[3], p[4], y)) {
    Session::of(vm).log.warning(vm.currentLoc(),
                                "Catenary did not converge, using linear interpolation");
    const size_t n = y.size();
    for (size_t i = 0; i < n; ++i) y[i] = p[2] + double(i + 1) * (p[3] - p[2]) / double(n + 1);
  }
  return Value::makeNumList(std::move(y));
}

// Find(l1, l2): how many items of l1 occur in l2 (as Gmsh counts them).
Value Find(vm::VM&, Args a) {
  auto l1 = numbers(a.subspan(0, 1), "Find");
  auto l2 = numbers(a.subspan(1, 1), "Find");
  double n = 0;
  for (double x : l1)
    if (std::find(l2.begin(), l2.end(), x) != l2.end()) ++n;
  return n;
}

// ListFromFile("f"): the numbers of a text file, relative to the running script.
Value ListFromFile(vm::VM& vm, Args a) {
  std::string path = vm.scriptPath(argStr(a, 0, "ListFromFile"), "ListFromFile");
  std::ifstream in(path);
  if (!in) throw ScriptError(fmt::format("ListFromFile: cannot open file '{}'", path));
  std::vector<double> out;
  double d;
  while (in >> d) out.push_back(d);
  if (!in.eof())
    throw ScriptError(fmt::format("ListFromFile: '{}' holds something that is not a number", path));
  return Value::makeNumList(std::move(out));
}

// clang-format off
const vm::NativeReg kListNatives[] = {
    {"List", 1, 1, List},         {"Unique", 1, 1, Unique},
    {"LinSpace", 3, 3, LinSpace}, {"LogSpace", 3, 3, LogSpace},
    {"Find", 2, 2, Find},         {"ListFromFile", 1, 1, ListFromFile},
    {"Catenary", 6, 6, Catenary},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> listNatives() { return kListNatives; }

}  // namespace geovm::stdlib
