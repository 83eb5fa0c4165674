// Atomic output: every file geovm writes is written under a temporary name in the
// destination folder and renamed over the final name only once it is complete, so
// an error never leaves a half-written mesh behind. The temporary file is unnamed
// (O_TMPFILE) where the file system allows, so that a crash, a signal or a full disk
// leaves nothing behind either. A replaced file keeps its permissions; a read-only one is
// refused; one with other hard links is rewritten in place once the new content is
// complete. Targets that are not regular files (/dev/null, pipes) are written in place;
// symbolic links keep pointing to the new file.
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
  bool nameUnnamed();

  std::FILE* fp_ = nullptr;
  std::string path_, tmp_, error_;  // tmp_: the temporary's name, empty while unnamed
  bool direct_ = false;             // writing in place (the target is not a regular file)
  bool unnamed_ = false;            // the temporary is an O_TMPFILE file
  bool linked_ = false;             // the target has other hard links: copied into at commit
};

// Why `path` could not be written now (a missing or unwritable folder, a read-only file,
// a folder of that name), empty if it could: checked before long work whose result
// would be lost.
std::string writeProblem(const std::string& path);

// Writes `content` to `path` atomically. Returns an empty string or the error.
std::string writeFileAtomically(const std::string& path, const std::string& content,
                                bool append = false);

}  // namespace geovm
