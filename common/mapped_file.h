// A read-only view of a file's bytes mapped into memory (Linux mmap), for the readers
// that decode a large range of a file once, in order (a .pos file's view bodies): no
// copy of the text is made, and release() lets the pages already decoded go, so the
// text never stays resident beside the data decoded from it.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace geovm {

class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  // Maps the whole file; false (error() says why) when it cannot be opened or mapped.
  bool open(const std::string& path);
  std::string_view text() const { return {data_, size_}; }
  // Drops the resident pages wholly inside [from, to) (offsets in the file): reading
  // them again reads the file again.
  void release(size_t from, size_t to) const;
  const std::string& error() const { return error_; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  std::string error_;
};

}  // namespace geovm
