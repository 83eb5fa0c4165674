// The reader of plain parsed-view bodies (see pos_text.h).
#include "post/io/pos_text.h"

#include <charconv>
#include <cstdlib>
#include <string>
#include <vector>

namespace geovm::post {

namespace {

// A tokenizer of plain bodies: words, numbers (with their signs) and punctuation.
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  enum Kind { kEnd, kWord, kNumber, kPunct };
  size_t pos() const { return p_; }
  void seek(size_t p) { p_ = p; }

  Kind next(std::string_view& word, double& num, char& punct, bool decode) {
    skipBlanks();
    start_ = p_;
    if (p_ >= s_.size()) return kEnd;
    char c = s_[p_];
    if (isWordStart(c)) {
      size_t b = p_;
      while (p_ < s_.size() && (isWordStart(s_[p_]) || isDigit(s_[p_]))) ++p_;
      word = s_.substr(b, p_ - b);
      return kWord;
    }
    if (isDigit(c) || c == '.' || c == '+' || c == '-') {
      bool negative = false;
      while (p_ < s_.size() && (s_[p_] == '+' || s_[p_] == '-' || isBlank(s_[p_]))) {
        if (s_[p_] == '-') negative = !negative;
        ++p_;
      }
      if (!decode) {  // counting: skip the literal
        size_t b = p_;
        while (p_ < s_.size() &&
               (isDigit(s_[p_]) || s_[p_] == '.' || ((s_[p_] == 'e' || s_[p_] == 'E') && p_ > b) ||
                ((s_[p_] == '+' || s_[p_] == '-') && (s_[p_ - 1] == 'e' || s_[p_ - 1] == 'E'))))
          ++p_;
        if (p_ == b) fail("a number");
        return kNumber;
      }
      const char* b = s_.data() + p_;
      const char* e = s_.data() + s_.size();
      double v = 0;
      auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) fail("a number");
      if (r.ec == std::errc::result_out_of_range)
        v = std::strtod(std::string(b, r.ptr).c_str(), nullptr);
      p_ = size_t(r.ptr - s_.data());
      if (decode) num = negative ? -v : v;
      return kNumber;
    }
    punct = c;
    ++p_;
    return kPunct;
  }
  // Numbers separated by commas up to `close` (the opening is read), appended to `out`
  // (with `decode` false, zeros: only their count matters). The hot loop of the reader.
  void numberList(char close, std::vector<double>& out, bool decode) {
    skipBlanks();
    if (p_ < s_.size() && s_[p_] == close) {
      ++p_;
      return;
    }
    for (;;) {
      skipBlanks();
      start_ = p_;
      bool negative = false;
      while (p_ < s_.size() && (s_[p_] == '+' || s_[p_] == '-' || isBlank(s_[p_]))) {
        if (s_[p_] == '-') negative = !negative;
        ++p_;
      }
      if (decode) {
        const char* b = s_.data() + p_;
        double v = 0;
        auto r = std::from_chars(b, s_.data() + s_.size(), v);
        if (r.ec == std::errc::result_out_of_range)
          v = std::strtod(std::string(b, r.ptr).c_str(), nullptr);
        else if (r.ec != std::errc())
          fail("a number");
        p_ = size_t(r.ptr - s_.data());
        out.push_back(negative ? -v : v);
      } else {
        size_t b = p_;
        while (p_ < s_.size() &&
               (isDigit(s_[p_]) || s_[p_] == '.' || ((s_[p_] == 'e' || s_[p_] == 'E') && p_ > b) ||
                ((s_[p_] == '+' || s_[p_] == '-') && (s_[p_ - 1] == 'e' || s_[p_ - 1] == 'E'))))
          ++p_;
        if (p_ == b) fail("a number");
        out.push_back(0.);
      }
      skipBlanks();
      start_ = p_;
      if (p_ < s_.size() && s_[p_] == close) {
        ++p_;
        return;
      }
      if (p_ >= s_.size() || s_[p_] != ',') fail(std::string("',' or '") + close + "'");
      ++p_;
    }
  }
  // Throws "expected WHAT" at the start of the last token.
  [[noreturn]] void fail(const std::string& what) const {
    throw TextError(start_, "expected " + what);
  }
  size_t tokenStart() const { return start_; }

 private:
  static bool isDigit(char c) { return c >= '0' && c <= '9'; }
  static bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  static bool isWordStart(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  }
  void skipBlanks() {
    while (p_ < s_.size()) {
      char c = s_[p_];
      if (isBlank(c)) {
        ++p_;
      } else if (c == '/' && p_ + 1 < s_.size() && s_[p_ + 1] == '/') {
        while (p_ < s_.size() && s_[p_] != '\n') ++p_;
      } else if (c == '/' && p_ + 1 < s_.size() && s_[p_ + 1] == '*') {
        size_t e = s_.find("*/", p_ + 2);
        p_ = e == std::string_view::npos ? s_.size() : e + 2;
      } else {
        break;
      }
    }
  }
  std::string_view s_;
  size_t p_ = 0, start_ = 0;
};

// Reads the items of a body; with `decode` false it only counts, for reserve().
class BodyReader {
 public:
  BodyReader(std::string_view body, ListData& data, bool decode)
      : t_(body), data_(data), decode_(decode) {}

  void run() {
    for (;;) {
      std::string_view w;
      double n;
      char c;
      Tokens::Kind k = t_.next(w, n, c, false);
      if (k == Tokens::kEnd) break;
      if (k == Tokens::kPunct && c == ';') continue;
      if (k != Tokens::kWord)
        t_.fail("a primitive (SP, VP, ..., TY), TIME or INTERPOLATION_SCHEME");
      size_t at = t_.tokenStart();
      if (w == "TIME") {
        expect('{');
        values_.clear();
        numbers('}', values_);
        if (decode_) data_.time.insert(data_.time.end(), values_.begin(), values_.end());
      } else if (w == "INTERPOLATION_SCHEME") {
        interpolation(at);
      } else {
        element(w, at);
      }
      expect(';');
    }
    if (!decode_)
      for (int l = 0; l < kNumLists; ++l)
        if (counts_[l]) data_.reserve(l, counts_[l], strides_[l]);
  }

 private:
  void expect(char p) {
    std::string_view w;
    double n;
    char c = 0;
    if (t_.next(w, n, c, false) != Tokens::kPunct || c != p) t_.fail(std::string("'") + p + "'");
  }
  void numbers(char close, std::vector<double>& out) { t_.numberList(close, out, decode_); }
  void element(std::string_view type, size_t at) {
    bool order2;
    int list = findList(type, order2);
    if (list < 0) throw TextError(at, "unknown primitive '" + std::string(type) + "'");
    expect('(');
    coords_.clear();
    numbers(')', coords_);
    expect('{');
    values_.clear();
    numbers('}', values_);
    if (!decode_) {
      ++counts_[list];
      strides_[list] = coords_.size() + values_.size();
      return;
    }
    try {
      data_.addElement(list, order2, coords_, values_);
    } catch (const DataError& e) {
      throw TextError(at, e.what());
    }
  }
  // INTERPOLATION_SCHEME {{row}, {row}, ...} {{...}} ...;
  void interpolation(size_t at) {
    std::vector<ListData::Matrix> ms;
    for (;;) {
      size_t p = t_.pos();
      std::string_view w;
      double n;
      char c = 0;
      if (t_.next(w, n, c, false) != Tokens::kPunct || c != '{') {
        t_.seek(p);
        break;
      }
      ListData::Matrix m;
      for (;;) {
        expect('{');
        size_t before = m.v.size();
        numbers('}', m.v);
        int cols = int(m.v.size() - before);
        if (m.rows && cols != m.cols)
          throw TextError(at, "INTERPOLATION_SCHEME: rows of different lengths");
        m.cols = cols;
        ++m.rows;
        if (t_.next(w, n, c, false) != Tokens::kPunct || (c != ',' && c != '}'))
          t_.fail("',' or '}'");
        if (c == '}') break;
      }
      ms.push_back(std::move(m));
    }
    if (!decode_) return;
    try {
      data_.setInterpolation(std::move(ms));
    } catch (const DataError& e) {
      throw TextError(at, e.what());
    }
  }

  Tokens t_;
  ListData& data_;
  bool decode_;
  std::vector<double> coords_, values_;
  size_t counts_[kNumLists] = {}, strides_[kNumLists] = {};
};

}  // namespace

void readPlainBody(std::string_view body, ListData& data) {
  BodyReader(body, data, false).run();  // counts, reserves
  BodyReader(body, data, true).run();
}

}  // namespace geovm::post
