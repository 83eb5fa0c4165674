// The reader of plain parsed-view bodies (see pos_text.h).
#include "post/io/pos_text.h"

#include "common/huge_pages.h"
#include "common/mapped_file.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

namespace geovm::post {

namespace {

// Decodes the literal at [b, e) into v: plain decimals of at most 19 digits with a
// decimal exponent within 22 of them are exact products or quotients of two doubles
// (Clinger's fast path: the mantissa below 2^53, 10^k exact), the rest goes to
// std::from_chars. Returns the end of the literal, or null when there is none.
const char* decodeNumber(const char* b, const char* e, double& v) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* p = b;
  uint64_t m = 0;
  int digits = 0, exp10 = 0;
  for (; p < e && *p >= '0' && *p <= '9'; ++p, ++digits) m = m * 10 + uint64_t(*p - '0');
  if (p < e && *p == '.') {
    for (++p; p < e && *p >= '0' && *p <= '9'; ++p, ++digits, --exp10)
      m = m * 10 + uint64_t(*p - '0');
  }
  bool plain = digits > 0 && digits <= 19 && (p >= e || (*p != 'e' && *p != 'E'));
  if (plain && m < (uint64_t(1) << 53) && exp10 >= -22) {
    v = exp10 < 0 ? double(m) / kPow10[-exp10] : double(m);
    return p;
  }
  auto r = std::from_chars(b, e, v);
  if (r.ec == std::errc::result_out_of_range)
    v = std::strtod(std::string(b, r.ptr).c_str(), nullptr);
  else if (r.ec != std::errc())
    return nullptr;
  return r.ptr;
}

// A tokenizer of plain bodies: words, numbers (with their signs) and punctuation.
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  enum Kind { kEnd, kWord, kNumber, kPunct };
  size_t pos() const { return p_; }
  void seek(size_t p) { p_ = p; }

  // The next token; a number is only skipped (numbers are read by numberList, and
  // one anywhere else is an error the caller reports).
  Kind next(std::string_view& word, char& punct) {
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
      double v;
      signedNumber(v);
      return kNumber;
    }
    punct = c;
    ++p_;
    return kPunct;
  }
  // Numbers separated by commas up to `close` (the opening is read), appended to `out`.
  // The hot loop of the reader.
  void numberList(char close, std::vector<double>& out) {
    skipBlanks();
    if (p_ < s_.size() && s_[p_] == close) {
      ++p_;
      return;
    }
    for (;;) {
      skipBlanks();
      start_ = p_;
      double v;
      signedNumber(v);
      out.push_back(v);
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
  size_t size() const { return s_.size(); }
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
  // A literal with the signs (and blanks) before it.
  void signedNumber(double& v) {
    bool negative = false;
    while (p_ < s_.size() && (s_[p_] == '+' || s_[p_] == '-' || isBlank(s_[p_]))) {
      if (s_[p_] == '-') negative = !negative;
      ++p_;
    }
    const char* end = decodeNumber(s_.data() + p_, s_.data() + s_.size(), v);
    if (!end) fail("a number");
    p_ = size_t(end - s_.data());
    if (negative) v = -v;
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

// Reads the items of a body into the view's lists.
class BodyReader {
 public:
  BodyReader(std::string_view body, ListData& data, const BodyProgress& progress)
      : t_(body), data_(data), progress_(progress) {}

  void run() {
    size_t reported = 0;
    for (;;) {
      if (progress_ && t_.pos() - reported >= kProgressStep) progress_(reported = t_.pos());
      std::string_view w;
      char c;
      Tokens::Kind k = t_.next(w, c);
      if (k == Tokens::kEnd) break;
      if (k == Tokens::kPunct && c == ';') continue;
      if (k != Tokens::kWord)
        t_.fail("a primitive (SP, VP, ..., TY), TIME or INTERPOLATION_SCHEME");
      size_t at = t_.tokenStart();
      if (w == "TIME") {
        expect('{');
        values_.clear();
        numbers('}', values_);
        data_.time.insert(data_.time.end(), values_.begin(), values_.end());
      } else if (w == "INTERPOLATION_SCHEME") {
        interpolation(at);
      } else {
        element(w, at);
      }
      expect(';');
    }
  }

 private:
  void expect(char p) {
    std::string_view w;
    char c = 0;
    if (t_.next(w, c) != Tokens::kPunct || c != p) t_.fail(std::string("'") + p + "'");
  }
  void numbers(char close, std::vector<double>& out) { t_.numberList(close, out); }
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
    if (!data_.lists[size_t(list)].count) reserveList(list, at);
    try {
      data_.addElement(list, order2, coords_, values_);
    } catch (const DataError& e) {
      throw TextError(at, e.what());
    }
  }
  // Room, at the list's first element, for as many elements of its size as the rest of
  // the body could hold (each number takes at least a digit and a separator): the list
  // never grows by copying, and the pages of the room not used are never touched, so
  // they cost address space only (no counting pass over the text).
  void reserveList(int list, size_t at) {
    size_t stride = coords_.size() + values_.size();
    size_t most = (t_.size() - at) / (2 * stride + 5) + 1;
    try {
      data_.reserve(list, most, stride);
    } catch (const std::bad_alloc&) {  // no address space that large: grow as needed
    }
  }
  // INTERPOLATION_SCHEME {{row}, {row}, ...} {{...}} ...;
  void interpolation(size_t at) {
    std::vector<ListData::Matrix> ms;
    for (;;) {
      size_t p = t_.pos();
      std::string_view w;
      char c = 0;
      if (t_.next(w, c) != Tokens::kPunct || c != '{') {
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
        if (t_.next(w, c) != Tokens::kPunct || (c != ',' && c != '}')) t_.fail("',' or '}'");
        if (c == '}') break;
      }
      ms.push_back(std::move(m));
    }
    try {
      data_.setInterpolation(std::move(ms));
    } catch (const DataError& e) {
      throw TextError(at, e.what());
    }
  }

  static constexpr size_t kProgressStep = size_t(4) << 20;
  Tokens t_;
  ListData& data_;
  BodyProgress progress_;
  std::vector<double> coords_, values_;
};

}  // namespace

void readPlainBody(std::string_view body, ListData& data, const BodyProgress& progress) {
  BodyReader(body, data, progress).run();
}

void readPlainBodyFile(const std::string& path, size_t offset, size_t length, uint64_t fileSize,
                       ListData& data) {
  MappedFile f;
  if (!f.open(path)) throw std::runtime_error("Cannot read '" + path + "': " + f.error());
  if (f.text().size() != fileSize || offset + length > fileSize)
    throw std::runtime_error("'" + path + "' changed since it was read: its views cannot be read");
  std::string_view body = f.text().substr(offset, length);
  // The text read goes as the reading advances: the pages decoded are dropped.
  BodyProgress release = [&](size_t upTo) { f.release(offset, offset + upTo); };
  try {
    readPlainBody(body, data, release);
  } catch (TextError& e) {
    e.locate(body);
    throw;
  }
}

void readPlainBodyOnce(std::string_view text, size_t offset, size_t length, ListData& data) {
  if (offset + length > text.size()) throw std::runtime_error("a view body outside its file");
  std::string_view body = text.substr(offset, length);
  // The whole huge pages of the text decoded so far go, as the reading advances, into the
  // room of the list with the most of it, after the pages already moved there (they stay
  // resident once: the text's bytes are overwritten by the data's).
  const auto pageDown = [](const void* p) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    return reinterpret_cast<char*>(a / kHugePageSize * kHugePageSize);
  };
  const char* done = body.data();
  const double* roomOf = nullptr;
  char* movedTo = nullptr;
  BodyProgress release = [&](size_t upTo) {
    std::vector<double>* room = &data.lists[0].data;
    for (ElementList& l : data.lists)
      if (l.data.capacity() - l.data.size() > room->capacity() - room->size()) room = &l.data;
    if (room->data() != roomOf) roomOf = room->data(), movedTo = nullptr;
    char* end = reinterpret_cast<char*>(room->data() + room->capacity());
    // Past the pages moved before, the writer is on fresh pages: the next ones go a margin
    // ahead of it (the data may grow a little faster than the text is read).
    char* writer = reinterpret_cast<char*>(room->data() + room->size());
    char* at = movedTo > writer ? movedTo : writer + 2 * kHugePageSize;
    const char* to = pageDown(body.data() + upTo);
    if (to <= done) return;
    if (at < end) {
      size_t moved = moveHugePages(done, size_t(to - done), at, size_t(end - at));
      if (moved) movedTo = pageDown(at + kHugePageSize - 1) + moved;
    } else {
      releaseHugePages(done, size_t(to - done));
    }
    done = to;
  };
  try {
    readPlainBody(body, data, release);
  } catch (TextError& e) {
    e.locate(body);
    throw;
  }
}

void TextError::locate(std::string_view body) {
  size_t end = std::min(offset, body.size());
  for (size_t i = 0; i < end; ++i)
    if (body[i] == '\n')
      ++newlines, column = 0;
    else
      ++column;
}

}  // namespace geovm::post
