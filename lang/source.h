// The text of a parsed file and its line table. Source spans in the AST and tokens are
// byte offsets; lines and columns are found from the offsets through the line table the
// lexer fills (so neither tokens nor nodes carry them).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace geovm::lang {

// The bytes of a file, NUL-terminated. Large texts live in huge-page-backed memory;
// the buffer is never zero-filled before it is read into.
class SourceText {
 public:
  SourceText() = default;
  SourceText(const SourceText&) = delete;
  SourceText& operator=(const SourceText&) = delete;
  SourceText(SourceText&& o) noexcept;  // takes o's buffer, o is left empty
  ~SourceText();
  // The text followed by its NUL: data()[size() - 1] == 0.
  const char* data() const { return data_; }
  size_t size() const { return size_ + 1; }
  // Copies `text`.
  void assign(std::string_view text);
  // Reads the file open as `fd`, up to and including its first NUL byte if it has one
  // (the lexer stops there with an error); false on a read error or a file larger than
  // kMaxSourceSize, with the reason in *why.
  bool read(int fd, std::string* why = nullptr);

 private:
  void reserve(size_t cap);  // keeps the first size_ bytes
  char* data_ = const_cast<char*>("");
  size_t size_ = 0, cap_ = 0;
  bool owned_ = false;
};

// The largest script, in bytes: offsets into it are 32-bit and kNoOffset is reserved.
inline constexpr size_t kMaxSourceSize = 0xfffffff0u;

// The offset of no position: LineTable::locate gives line 0, column 0 for it.
inline constexpr uint32_t kNoOffset = 0xffffffffu;

// The start offset of every line (starts[0] == 0), appended to by the lexer in order.
struct LineTable {
  std::vector<uint32_t> starts{0};

  void newline(uint32_t nextLineStart) { starts.push_back(nextLineStart); }
  // Line and column (1-based; columns count bytes) of byte offset `off`.
  void locate(uint32_t off, uint32_t& line, uint32_t& col) const {
    uint32_t hint = 0;
    locate(off, line, col, hint);
  }
  // The same, starting the search at line index `hint` (updated): O(1) when offsets
  // are visited in about increasing order, as the compiler does.
  void locate(uint32_t off, uint32_t& line, uint32_t& col, uint32_t& hint) const;
};

}  // namespace geovm::lang
