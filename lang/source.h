// The text of a parsed file and its line table. Source spans in the AST and tokens are
// byte offsets; lines and columns are found from the offsets through the line table the
// lexer fills (so neither tokens nor nodes carry them).
#pragma once
#include <cstddef>
#include <cstdint>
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
  ~SourceText();
  // The text followed by its NUL: data()[size() - 1] == 0.
  const char* data() const { return data_; }
  size_t size() const { return size_ + 1; }
  // Copies `text`.
  void assign(std::string_view text);
  // Reads the whole file open as `fd`; false on a read error.
  bool read(int fd);

 private:
  void reserve(size_t cap);  // keeps the first size_ bytes
  char* data_ = const_cast<char*>("");
  size_t size_ = 0, cap_ = 0;
  bool owned_ = false;
};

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
