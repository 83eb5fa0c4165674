// Recognises plain view bodies (see view_body.h) with one pass over the characters.
#include "lang/view_body.h"

#include <cstring>
#include <string_view>

namespace geovm::lang {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isWordChar(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || isDigit(c); }

// A primitive name (SP, VT2, T2, T3 are not: text takes strings), TIME or
// INTERPOLATION_SCHEME.
bool plainWord(std::string_view w) {
  if (w == "TIME" || w == "INTERPOLATION_SCHEME") return true;
  if (w.size() < 2 || w.size() > 3) return false;
  if (!std::strchr("SVT", w[0]) || !std::strchr("PLTQSHIY", w[1])) return false;
  return w.size() == 2 || (w[2] == '2' && w[1] != 'P');
}

// Skips a number literal (digits, '.', an exponent); null if there is none.
const char* number(const char* p, const char* lim) {
  const char* s = p;
  while (p < lim && isDigit(*p)) ++p;
  if (p < lim && *p == '.') {
    ++p;
    while (p < lim && isDigit(*p)) ++p;
  }
  if (p == s || (p == s + 1 && *s == '.')) return nullptr;
  if (p < lim && (*p == 'e' || *p == 'E')) {
    const char* e = p + 1;
    if (e < lim && (*e == '+' || *e == '-')) ++e;
    if (e >= lim || !isDigit(*e)) return nullptr;
    while (e < lim && isDigit(*e)) ++e;
    p = e;
  }
  return p;
}

}  // namespace

const char* scanPlainViewBody(const char* p, const char* lim) {
  int depth = 0;      // braces and parentheses open inside the body
  bool afterNumber = false;
  bool signAllowed = true;  // after '(', '{', ',' or a sign
  bool afterSign = false;   // a sign must be followed by a number or another sign
  bool afterWord = false;   // '(' only opens a primitive's coordinates
  char last = ';';          // the last punctuation or token class seen at depth 0 ('x': other)
  while (p < lim) {
    char c = *p;
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      ++p;
      continue;
    }
    if (c == '/' && p + 1 < lim && p[1] == '/') {
      while (p < lim && *p != '\n') ++p;
      continue;
    }
    if (c == '/' && p + 1 < lim && p[1] == '*') {
      const char* e = p + 2;
      while (e + 1 < lim && !(e[0] == '*' && e[1] == '/')) ++e;
      if (e + 1 >= lim) return nullptr;
      p = e + 2;
      continue;
    }
    if (afterNumber && c != ',' && c != ')' && c != '}') return nullptr;
    if (afterSign && !isDigit(c) && c != '.' && c != '+' && c != '-') return nullptr;
    if (c == '(' && !afterWord) return nullptr;
    afterNumber = afterSign = afterWord = false;
    if (isDigit(c) || c == '.') {
      const char* e = number(p, lim);
      if (!e || (e < lim && isWordChar(*e))) return nullptr;
      p = e;
      afterNumber = true;
      last = 'x';
      signAllowed = false;
      continue;
    }
    if (c == '+' || c == '-') {
      if (!signAllowed) return nullptr;
      afterSign = true;
      ++p;
      continue;
    }
    signAllowed = c == '(' || c == '{' || c == ',';
    if (isWordChar(c)) {
      const char* s = p;
      while (p < lim && isWordChar(*p)) ++p;
      if (!plainWord(std::string_view(s, size_t(p - s)))) return nullptr;
      afterWord = true;
      last = 'x';
      continue;
    }
    switch (c) {
      case '(':
      case '{': ++depth; break;
      case ')':
      case '}':
        if (depth == 0) return c == '}' && last == ';' ? p : nullptr;
        --depth;
        break;
      case ',':
      case ';': break;
      default: return nullptr;
    }
    last = depth == 0 ? c : 'x';
    ++p;
  }
  return nullptr;
}

}  // namespace geovm::lang
