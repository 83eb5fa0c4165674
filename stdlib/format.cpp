// Gmsh-compatible printf formatting (see format.h).
#include "stdlib/format.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "common/source_loc.h"
#include "vm/integer.h"

namespace geovm::stdlib {
namespace {

// One argument after flattening: a number or a string (pointing into the values).
struct Arg {
  bool isStr;
  double num;
  const std::string* str;
};

std::vector<Arg> flatten(std::span<const vm::Value> args) {
  std::vector<Arg> out;
  for (const auto& v : args) {
    switch (v.type()) {
      case vm::Type::Num: out.push_back({false, v.num(), nullptr}); break;
      case vm::Type::NumList:
        for (double d : v.numList()) out.push_back({false, d, nullptr});
        break;
      case vm::Type::Str: out.push_back({true, 0, &v.str()}); break;
      case vm::Type::StrList:
        for (const auto& s : v.strList()) out.push_back({true, 0, &s});
        break;
      default: break;
    }
  }
  return out;
}

std::string cformat(const std::string& spec, auto... value) {
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, spec.c_str(), value...);
  if (n < 0) return "";
  if (size_t(n) < sizeof buf) return std::string(buf, size_t(n));
  std::string out(size_t(n), '\0');
  std::snprintf(out.data(), out.size() + 1, spec.c_str(), value...);
  return out;
}

// The largest field width or precision of a conversion: Gmsh formats each into a
// buffer of a few thousand characters; a larger one is a mistake (or an attack: "%1e9d"
// would make a gigabyte).
constexpr long kMaxFieldWidth = 10000;

void checkFieldWidths(const std::string& spec) {
  for (size_t i = 0; i < spec.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(spec[i]))) continue;
    size_t j = i;
    while (j < spec.size() && std::isdigit(static_cast<unsigned char>(spec[j]))) ++j;
    if (j - i > 5 || std::stol(spec.substr(i, j - i)) > kMaxFieldWidth)
      throw ScriptError(fmt::format("Field width or precision {} in '{}' is too large (at most {})",
                                    spec.substr(i, j - i), spec, kMaxFieldWidth));
    i = j;
  }
}

// Formats one conversion `spec` ("%5.2f", "%d"...) of conversion character `conv`.
std::string convert(std::string spec, char conv, const Arg& a) {
  checkFieldWidths(spec);
  if (conv == 's') {
    if (a.isStr) return cformat(spec, a.str->c_str());
    spec.back() = 'g';
    return cformat(spec, a.num);
  }
  if (a.isStr)
    throw ScriptError(fmt::format("'%{}' needs a number, got the string \"{}\"", conv, *a.str));
  if (std::strchr("diouxXc", conv)) {
    // drop any length modifier, then use long long (or int for %c)
    std::string head = spec.substr(0, spec.size() - 1);
    while (!head.empty() && std::strchr("hlLqjzt", head.back())) head.pop_back();
    // The integer part, checked: C leaves NaN, infinities and values beyond 64 bits
    // undefined (Gmsh prints whatever its registers hold), so they are an error here.
    const std::optional<long long> v = vm::integerPart(a.num);
    if (!v)
      throw ScriptError(
          fmt::format("'%{}' needs an integer within 64 bits, got {:g}", conv, a.num));
    if (conv == 'c') return cformat(head + "c", int(static_cast<unsigned char>(*v & 0xff)));
    if (conv == 'd' || conv == 'i') return cformat(head + "ll" + conv, *v);
    return cformat(head + "ll" + conv, static_cast<unsigned long long>(*v));
  }
  return cformat(spec, a.num);
}

// Without arguments the format is printed as is, "%%" becoming "%".
std::string noArguments(const std::string& f) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] == '%' && i + 1 < f.size() && f[i + 1] == '%') {
      out += '%';
      ++i;
    } else if (!(f[i] == '%' && i + 1 == f.size())) {
      out += f[i];
    }
  }
  return out;
}

}  // namespace

std::string formatValues(const std::string& format, std::span<const vm::Value> values,
                         const char* command) {
  std::vector<Arg> args = flatten(values);
  if (args.empty()) return noArguments(format);
  if (format.find('%') == std::string::npos) {
    std::string out = format;
    for (size_t i = 0; i < args.size(); ++i) {
      if (args[i].isStr)
        out += fmt::format(" [{}]{}", i, *args[i].str);
      else
        out += cformat(fmt::format(" [{}]%g", i), args[i].num);
    }
    return out;
  }
  std::string out;
  size_t next = 0;
  for (size_t i = 0; i < format.size(); ++i) {
    char c = format[i];
    if (c != '%') {
      out += c;
      continue;
    }
    if (i + 1 < format.size() && format[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < format.size() && std::strchr("-+ #0123456789.hlLqjzt'", format[j])) ++j;
    if (j >= format.size() || !std::strchr("diouxXeEfFgGaAcs", format[j])) {
      out += format.substr(i, j - i);  // not a conversion: kept as written
      i = j - 1;
      continue;
    }
    if (next >= args.size()) throw ScriptError(fmt::format("Too few arguments in {}", command));
    out += convert(format.substr(i, j - i + 1), format[j], args[next++]);
    i = j;
  }
  if (next < args.size()) {
    size_t extra = args.size() - next;
    throw ScriptError(
        fmt::format("{} extra argument{} in {}", extra, extra == 1 ? "" : "s", command));
  }
  return out;
}

}  // namespace geovm::stdlib
