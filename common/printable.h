// Text from files made safe to print in a message: a script or mesh file given by
// mistake (a binary, a corrupted download) must not write control characters or broken
// UTF-8 to the user's terminal. Bytes that are not printable ASCII, a tab or part of a
// valid UTF-8 sequence are written as \xNN.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace geovm {

// The length of the valid UTF-8 sequence (2 to 4 bytes) starting at s[i], 0 if none.
inline size_t utf8SequenceLength(std::string_view s, size_t i) {
  unsigned char c = static_cast<unsigned char>(s[i]);
  size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

// `s` with every byte that is not printable escaped as \xNN.
inline std::string printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  static const char* const hex = "0123456789abcdef";
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c >= 0x20 && c < 0x7f) || c == '\t') {
      out += char(c), ++i;
    } else if (size_t n = c >= 0x80 ? utf8SequenceLength(s, i) : 0) {
      out.append(s.substr(i, n)), i += n;
    } else {
      out += "\\x", out += hex[c >> 4], out += hex[c & 15], ++i;
    }
  }
  return out;
}

}  // namespace geovm
