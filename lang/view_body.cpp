// Recognises plain view bodies (see view_body.h): a small recursive-descent recogniser
// over the characters, as strict as post/io/pos_text.cpp's reader, so that a body it
// accepts is one the reader decodes. Anything else (expressions, strings, comments
// inside number lists...) is left to the grammar.
#include "lang/view_body.h"

#include <cstring>
#include <string_view>

namespace geovm::lang {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isWordChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || isDigit(c);
}
bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A primitive name (SP, VT2...; T2 and T3 take strings, so they are not plain).
bool primitive(std::string_view w) {
  if (w.size() < 2 || w.size() > 3) return false;
  if (!std::strchr("SVT", w[0]) || !std::strchr("PLTQSHIY", w[1])) return false;
  return w.size() == 2 || (w[2] == '2' && w[1] != 'P');
}

class Recogniser {
 public:
  Recogniser(const char* p, const char* lim) : p_(p), lim_(lim) {}

  // The position of the body's closing '}', or null.
  const char* body() {
    for (;;) {
      if (!blanksAndComments()) return nullptr;
      if (p_ >= lim_) return nullptr;
      if (*p_ == '}') return p_;
      if (*p_ == ';') {
        ++p_;
        continue;
      }
      std::string_view w = word();
      if (w == "TIME") {
        if (!open('{') || !list('}')) return nullptr;
      } else if (w == "INTERPOLATION_SCHEME") {
        if (!matrices()) return nullptr;
      } else if (primitive(w)) {
        if (!open('(') || !list(')') || !open('{') || !list('}')) return nullptr;
      } else {
        return nullptr;
      }
      if (!open(';')) return nullptr;
    }
  }

 private:
  void blanks() {
    while (p_ < lim_ && isBlank(*p_)) ++p_;
  }
  bool blanksAndComments() {
    for (;;) {
      blanks();
      if (p_ + 1 < lim_ && p_[0] == '/' && p_[1] == '/') {
        while (p_ < lim_ && *p_ != '\n') ++p_;
      } else if (p_ + 1 < lim_ && p_[0] == '/' && p_[1] == '*') {
        const char* e = p_ + 2;
        while (e + 1 < lim_ && !(e[0] == '*' && e[1] == '/')) ++e;
        if (e + 1 >= lim_) return false;
        p_ = e + 2;
      } else {
        return true;
      }
    }
  }
  std::string_view word() {
    const char* s = p_;
    while (p_ < lim_ && isWordChar(*p_)) ++p_;
    return {s, size_t(p_ - s)};
  }
  // Blanks, then the character c.
  bool open(char c) {
    blanks();
    if (p_ >= lim_ || *p_ != c) return false;
    ++p_;
    return true;
  }
  // A number literal with optional signs before it.
  bool number() {
    blanks();
    while (p_ < lim_ && (*p_ == '+' || *p_ == '-')) {
      ++p_;
      blanks();
    }
    const char* s = p_;
    while (p_ < lim_ && isDigit(*p_)) ++p_;
    if (p_ < lim_ && *p_ == '.') {
      ++p_;
      while (p_ < lim_ && isDigit(*p_)) ++p_;
    }
    if (p_ == s || (p_ == s + 1 && *s == '.')) return false;
    if (p_ < lim_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      if (p_ < lim_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ >= lim_ || !isDigit(*p_)) return false;
      while (p_ < lim_ && isDigit(*p_)) ++p_;
    }
    return p_ >= lim_ || !isWordChar(*p_);
  }
  // Numbers separated by commas, then `close` (the opening is already read).
  bool list(char close) {
    blanks();
    if (p_ < lim_ && *p_ == close) return ++p_, true;
    for (;;) {
      if (!number()) return false;
      blanks();
      if (p_ >= lim_) return false;
      if (*p_ == close) return ++p_, true;
      if (*p_ != ',') return false;
      ++p_;
    }
  }
  // {{row}, {row}, ...} repeated.
  bool matrices() {
    int n = 0;
    for (;; ++n) {
      blanks();
      if (p_ >= lim_ || *p_ != '{') return n > 0;
      ++p_;
      for (;;) {
        if (!open('{') || !list('}')) return false;
        blanks();
        if (p_ >= lim_) return false;
        if (*p_ == '}') {
          ++p_;
          break;
        }
        if (*p_ != ',') return false;
        ++p_;
      }
    }
  }

  const char* p_;
  const char* lim_;
};

}  // namespace

const char* scanPlainViewBody(const char* p, const char* lim) { return Recogniser(p, lim).body(); }

}  // namespace geovm::lang
