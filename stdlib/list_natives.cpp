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
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> listNatives() { return kListNatives; }

}  // namespace geovm::stdlib
