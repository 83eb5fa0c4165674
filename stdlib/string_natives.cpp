// The string functions of the manual (§2.1.3): StrCat, Str, Sprintf, StrSub, StrPrefix,
// StrRelative, StrReplace, StrFind, StrCmp, StrLen, StrChoice, UpperCase, AbsolutePath,
// DirName, GetEnv, Today, CurrentDirectory, CurrentFileName, FileExists...
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdlib>
#include <ctime>

#include "stdlib/format.h"
#include "stdlib/natives.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

using vm::Value;
using Args = std::span<Value>;

// The longest string a function may make (256 MiB): a script doubling a string in a
// loop gets an error here instead of exhausting the memory.
constexpr size_t kMaxStringSize = size_t(1) << 28;

void checkStringSize(size_t n, const char* fn) {
  if (n > kMaxStringSize)
    throw ScriptError(fmt::format("{}: a string of {} characters is too long (at most {})", fn, n,
                                  kMaxStringSize));
}

Value str(std::string s) {
  checkStringSize(s.size(), "String function");
  return Value::makeStr(std::move(s));
}

// StrCat(a, b, ...): the strings concatenated (numbers are written with %g).
Value StrCat(vm::VM&, Args a) {
  size_t total = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (!a[i].isNum()) total += argStr(a, i, "StrCat").size();
  checkStringSize(total, "StrCat");
  std::string s;
  for (size_t i = 0; i < a.size(); ++i)
    s += a[i].isNum() ? fmt::format("{:g}", a[i].num()) : argStr(a, i, "StrCat");
  return str(s);
}

// Str(a, b, ...): a list of strings (printed joined by newlines).
Value Str(vm::VM&, Args a) {
  std::vector<std::string> out;
  for (const auto& v : a) {
    if (!v.isString())
      throw ScriptError(fmt::format("Str: {} where a string is needed", vm::typeName(v.type())));
    auto s = v.toStrVector();
    out.insert(out.end(), s.begin(), s.end());
  }
  return Value::makeStrList(std::move(out));
}

Value Sprintf(vm::VM&, Args a) {
  return str(formatValues(argStr(a, 0, "Sprintf"), a.subspan(1), "Sprintf"));
}

// StrSub(s, i[, n]): n characters of s from position i (to the end without n).
Value StrSub(vm::VM&, Args a) {
  std::string s = argStr(a, 0, "StrSub");
  double i = argNum(a, 1, "StrSub");
  if (i < 0 || i > double(s.size()))
    throw ScriptError(
        fmt::format("StrSub: position {} is outside \"{}\" ({} characters)", i, s, s.size()));
  size_t n = std::string::npos;
  if (a.size() > 2) {
    double d = argNum(a, 2, "StrSub");
    if (d < 0) throw ScriptError(fmt::format("StrSub: negative length {}", d));
    n = size_t(d);
  }
  return str(s.substr(size_t(i), n));
}

// StrPrefix("a/b.geo") = "a/b": the name without its extension.
Value StrPrefix(vm::VM&, Args a) {
  std::string s = argStr(a, 0, "StrPrefix");
  auto dot = s.find_last_of('.'), slash = s.find_last_of('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) s.resize(dot);
  return str(s);
}

// StrRelative("a/b.geo") = "b.geo": the name without its directory.
Value StrRelative(vm::VM&, Args a) {
  std::string s = argStr(a, 0, "StrRelative");
  auto slash = s.find_last_of('/');
  return str(slash == std::string::npos ? s : s.substr(slash + 1));
}

Value StrReplace(vm::VM&, Args a) {
  std::string s = argStr(a, 0, "StrReplace"), from = argStr(a, 1, "StrReplace"),
              to = argStr(a, 2, "StrReplace");
  if (from.empty()) return str(s);
  std::string out;
  size_t pos = 0, hit;
  while ((hit = s.find(from, pos)) != std::string::npos) {
    out += s.substr(pos, hit - pos) + to;
    pos = hit + from.size();
  }
  return str(out + s.substr(pos));
}

// StrFind(s, t): 1 if t occurs in s, else 0 (as Gmsh 4.8 answers).
Value StrFind(vm::VM&, Args a) {
  return argStr(a, 0, "StrFind").find(argStr(a, 1, "StrFind")) != std::string::npos ? 1. : 0.;
}

Value StrCmp(vm::VM&, Args a) {
  int c = argStr(a, 0, "StrCmp").compare(argStr(a, 1, "StrCmp"));
  return double(c < 0 ? -1 : c > 0 ? 1 : 0);
}

Value StrLen(vm::VM&, Args a) { return double(argStr(a, 0, "StrLen").size()); }

Value StrChoice(vm::VM&, Args a) {
  return str(argNum(a, 0, "StrChoice") ? argStr(a, 1, "StrChoice") : argStr(a, 2, "StrChoice"));
}

Value UpperCase(vm::VM&, Args a) {
  std::string s = argStr(a, 0, "UpperCase");
  for (auto& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return str(s);
}

std::string cwd() {
  char buf[PATH_MAX];
  return getcwd(buf, sizeof buf) ? std::string(buf) : std::string(".");
}

// AbsolutePath(f): f relative to the running script's directory, made absolute.
Value AbsolutePath(vm::VM& vm, Args a) {
  std::string p = resolvePath(argStr(a, 0, "AbsolutePath"), vm.currentFile());
  if (p.empty() || p[0] != '/') p = cwd() + "/" + p;
  return str(p);
}

Value DirName(vm::VM&, Args a) { return str(dirName(argStr(a, 0, "DirName"))); }

Value GetEnv(vm::VM&, Args a) {
  const char* v = std::getenv(argStr(a, 0, "GetEnv").c_str());
  return str(v ? v : "");
}

Value FileExists(vm::VM& vm, Args a) {
  struct stat st;
  return stat(vm.scriptPath(argStr(a, 0, "FileExists"), "FileExists").c_str(), &st) == 0 ? 1. : 0.;
}

// Today: the date as C's asctime writes it, without the newline.
Value Today(vm::VM&, Args) {
  std::time_t t = std::time(nullptr);
  std::string s = std::asctime(std::localtime(&t));
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return str(s);
}

// CurrentDirectory: the directory of the running script (with its trailing slash).
Value CurrentDirectory(vm::VM& vm, Args) {
  std::string f = vm.currentFile();
  std::string d = (f.empty() || f[0] == '<') ? "" : dirName(f);
  if (d.empty() || d[0] != '/') d = cwd() + "/" + d;
  return str(d);
}

Value CurrentFileName(vm::VM& vm, Args) {
  std::string f = vm.currentFile();
  auto slash = f.find_last_of('/');
  return str(slash == std::string::npos ? f : f.substr(slash + 1));
}

Value GmshExecutableName(vm::VM&, Args) {
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return str(n > 0 ? std::string(buf, size_t(n)) : std::string("geovm"));
}

Value OnelabAction(vm::VM&, Args) { return str(""); }

// clang-format off
// TextAttributes("Font", "Helvetica", "FontSize", "12", "Align", "Center"): the code
// of a text style for views, as Gmsh makes it: align << 16 | font << 8 | size, the font
// an index in Gmsh's font menu, the size General.GraphicsFontSize unless given.
Value TextAttributes(vm::VM& vm, Args a) {
  static constexpr const char* kFonts[] = {
      "Times-Roman", "Times-Bold", "Times-Italic", "Times-BoldItalic", "Helvetica",
      "Helvetica-Bold", "Helvetica-Oblique", "Helvetica-BoldOblique", "Courier",
      "Courier-Bold", "Courier-Oblique", "Courier-BoldOblique", "Symbol", "ZapfDingbats",
      "Screen"};
  static constexpr const char* kAligns[][3] = {
      {"BottomLeft", "Left", "left"},     {"BottomCenter", "Center", "center"},
      {"BottomRight", "Right", "right"},  {"TopLeft", "", ""},
      {"TopCenter", "", ""},              {"TopRight", "", ""},
      {"CenterLeft", "", ""},             {"CenterCenter", "", ""},
      {"CenterRight", "", ""}};
  Session& s = Session::of(vm);
  if (a.size() % 2) throw ScriptError("Number of text attributes should be even");
  int align = 0, font = 0, size = int(s.options.number("General.GraphicsFontSize"));
  for (size_t i = 0; i + 1 < a.size(); i += 2) {
    std::string key = argStr(a, i, "TextAttributes"), val = argStr(a, i + 1, "TextAttributes");
    if (key == "Font") {
      auto f = std::find(std::begin(kFonts), std::end(kFonts), val);
      if (f == std::end(kFonts))
        s.log.errorf("Unknown font \"{}\" (using \"Helvetica\" instead)", val);
      font = f == std::end(kFonts) ? 4 : int(f - std::begin(kFonts));
    } else if (key == "FontSize") {
      size = std::atoi(val.c_str());
    } else if (key == "Align") {
      int found = -1;
      for (int k = 0; k < 9 && found < 0; ++k)
        for (const char* name : kAligns[k])
          if (*name && val == name) found = k;
      if (found < 0) s.log.errorf("Unknown font alignment \"{}\" (using \"Left\" instead)", val);
      align = std::max(found, 0);
    }
  }
  return double((align << 16) | (font << 8) | size);
}

// GetForcedStr(s<, def>) once s exists (lang/compiler_expr.cpp): s's value when it is
// one string (a string variable or a list of one string), else def, as Gmsh.
Value ForcedString(vm::VM&, Args a) {
  if (a[0].isStr()) return a[0];
  if (a[0].isStrList() && a[0].strList().size() == 1) return Value::makeStr(a[0].strList()[0]);
  return a[1];
}

const vm::NativeReg kStringNatives[] = {
    {"str.Forced", 2, 2, ForcedString},
    {"TextAttributes", 0, -1, TextAttributes},
    {"StrCat", 0, -1, StrCat},
    {"Str", 0, -1, Str},
    {"Sprintf", 1, -1, Sprintf},
    {"StrSub", 2, 3, StrSub},
    {"StrPrefix", 1, 1, StrPrefix},
    {"StrRelative", 1, 1, StrRelative},
    {"StrReplace", 3, 3, StrReplace},
    {"StrFind", 2, 2, StrFind},
    {"StrCmp", 2, 2, StrCmp},
    {"StrLen", 1, 1, StrLen},
    {"StrChoice", 3, 3, StrChoice},
    {"UpperCase", 1, 1, UpperCase},
    {"AbsolutePath", 1, 1, AbsolutePath},
    {"DirName", 1, 1, DirName},
    {"GetEnv", 1, 1, GetEnv},
    {"FileExists", 1, 1, FileExists},
    {"Today", 0, 0, Today},
    {"CurrentDirectory", 0, 0, CurrentDirectory},
    {"CurrentDir", 0, 0, CurrentDirectory},
    {"CurrentFileName", 0, 0, CurrentFileName},
    {"GmshExecutableName", 0, 0, GmshExecutableName},
    {"OnelabAction", 0, 0, OnelabAction},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> stringNatives() { return kStringNatives; }

}  // namespace geovm::stdlib
