// A cursor over the text of a data file (MSH data sections, POS 1.x views): lines,
// numbers as text or as raw binary values, and errors located by file and line (ASCII)
// or byte offset (binary). Shared by msh_data.cpp and pos_read.cpp.
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "common/source_loc.h"
#include "mesh/io/io_common.h"

namespace geovm::post {

class DataCursor {
 public:
  DataCursor(const std::string& path, std::string_view t) : path_(path), t_(t) {}

  [[noreturn]] void fail(const std::string& what) const {
    if (binary_) throw ScriptError(SourceLoc{path_, 0, 0}, fmt::format("byte {}: {}", pos_, what));
    throw ScriptError(mesh::io::locOf(path_, t_, pos_), what);
  }
  bool atEnd() const { return pos_ >= t_.size(); }
  size_t left() const { return t_.size() - std::min(pos_, t_.size()); }
  // The next line (without its end of line); the cursor moves past it.
  std::string_view line() {
    size_t b = pos_, e = t_.find('\n', pos_);
    if (e == std::string_view::npos) e = t_.size();
    pos_ = std::min(e + 1, t_.size());
    std::string_view l = t_.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  }
  void skipWs() {
    while (pos_ < t_.size() &&
           (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t'))
      ++pos_;
  }
  // The next blank-separated word (text).
  std::string_view word() {
    skipWs();
    size_t b = pos_;
    while (pos_ < t_.size() && !std::strchr(" \t\r\n", t_[pos_])) ++pos_;
    return t_.substr(b, pos_ - b);
  }
  // A number written as text, whatever the mode.
  template <class T>
  T text(const char* what) {
    skipWs();
    T v{};
    auto r = std::from_chars(t_.data() + pos_, t_.data() + t_.size(), v);
    if (r.ec != std::errc()) fail(fmt::format("expected {}", what));
    pos_ = size_t(r.ptr - t_.data());
    return v;
  }
  // A number as text, or its raw bytes in binary mode.
  template <class T>
  T number(const char* what) {
    if (!binary_) return text<T>(what);
    if (left() < sizeof(T)) fail(fmt::format("unexpected end of file reading {}", what));
    T v;
    std::memcpy(&v, t_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  // The first number of the next line (Gmsh reads each MSH data tag on its own line).
  template <class T>
  T lineNumber(const char* what) {
    size_t at = pos_;
    std::string_view l = line();
    size_t b = l.find_first_not_of(" \t");
    T v{};
    if (b == std::string_view::npos ||
        std::from_chars(l.data() + b, l.data() + l.size(), v).ec != std::errc()) {
      pos_ = at;
      fail(fmt::format("expected {}", what));
    }
    return v;
  }
  void readDoubles(double* out, size_t n) {
    if (binary_) {
      if (left() / sizeof(double) < n) fail("unexpected end of file reading values");
      std::memcpy(out, t_.data() + pos_, n * sizeof(double));
      pos_ += n * sizeof(double);
      return;
    }
    for (size_t i = 0; i < n; ++i) out[i] = text<double>("a value (a number)");
  }
  // Skips blanks to the end of the current line, and its end (a header line's rest).
  void endLine() {
    while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\t' || t_[pos_] == '\r')) ++pos_;
    if (pos_ < t_.size() && t_[pos_] == '\n') ++pos_;
  }

  bool binary_ = false;
  std::string path_;
  std::string_view t_;
  size_t pos_ = 0;
};

}  // namespace geovm::post
