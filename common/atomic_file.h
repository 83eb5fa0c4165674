// Atomic output: every file geovm writes is written under a temporary name in the
// destination folder and renamed over the final name only once it is complete, so
// an error never leaves a half-written mesh behind. Targets that are not regular files
// (/dev/null, pipes) are written in place; symbolic links keep pointing to the new file.
#pragma once
#include <cstdio>
#include <string>

namespace geovm {

class AtomicFile {
 public:
  AtomicFile() = default;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Opens a temporary file beside `path` (binary mode; `append` copies the current
  // content of `path` first, for Printf's ">>"). Returns false and sets error() on failure.
  bool open(const std::string& path, bool append = false);
  std::FILE* file() const { return fp_; }
  bool isOpen() const { return fp_ != nullptr; }

  void write(const void* data, size_t n) { std::fwrite(data, 1, n, fp_); }
  void write(const std::string& s) { write(s.data(), s.size()); }

  // Flushes, closes and renames the temporary file to the final name.
  bool commit();
  // Drops the temporary file; the final name is left untouched.
  void abandon();

  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  std::FILE* fp_ = nullptr;
  std::string path_, tmp_, error_;
  bool direct_ = false;  // writing in place (the target is not a regular file)
};

// Writes `content` to `path` atomically. Returns an empty string or the error.
std::string writeFileAtomically(const std::string& path, const std::string& content,
                                bool append = false);

}  // namespace geovm
