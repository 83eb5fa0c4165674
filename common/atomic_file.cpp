// Implementation of atomic output (see atomic_file.h).
#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace geovm {

AtomicFile::~AtomicFile() { abandon(); }

bool AtomicFile::open(const std::string& path, bool append) {
  abandon();
  path_ = path;
  direct_ = false;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device, pipe or socket (-o /dev/null, /dev/stdout): renaming over it would replace
    // it, so it is written in place (there is no half-written file to protect).
    fp_ = std::fopen(path.c_str(), append ? "ab" : "wb");
    if (!fp_) {
      error_ = "cannot write '" + path + "': " + std::strerror(errno);
      return false;
    }
    direct_ = true;
    return true;
  }
  // A symbolic link stays a link: the file it points to is replaced.
  std::string target = path;
  if (char* real = ::realpath(path.c_str(), nullptr)) {
    struct stat lst;
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) target = real;
    std::free(real);
  }
  path_ = target;
  tmp_ = target + ".tmp.XXXXXX";
  int fd = mkstemp(tmp_.data());
  if (fd < 0) {
    error_ = "cannot create '" + path + "': " + std::strerror(errno);
    return false;
  }
  // mkstemp creates 0600 files; give the result the usual permissions (0666 & ~umask).
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  fp_ = fdopen(fd, "wb");
  if (!fp_) {
    error_ = "cannot write '" + path + "': " + std::strerror(errno);
    ::close(fd);
    ::unlink(tmp_.c_str());
    return false;
  }
  static constexpr size_t kBuffer = 1 << 20;
  std::setvbuf(fp_, nullptr, _IOFBF, kBuffer);
  if (append) {
    if (std::FILE* in = std::fopen(path.c_str(), "rb")) {
      char buf[65536];
      size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, in)) > 0) std::fwrite(buf, 1, n, fp_);
      std::fclose(in);
    }
  }
  return true;
}

bool AtomicFile::commit() {
  if (!fp_) return false;
  bool ok = std::fflush(fp_) == 0 && !std::ferror(fp_);
  ok = (std::fclose(fp_) == 0) && ok;
  fp_ = nullptr;
  if (direct_) {
    if (!ok) error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
    return ok;
  }
  if (!ok) {
    error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
    ::unlink(tmp_.c_str());
    return false;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    error_ = "cannot rename to '" + path_ + "': " + std::strerror(errno);
    ::unlink(tmp_.c_str());
    return false;
  }
  tmp_.clear();
  return true;
}

void AtomicFile::abandon() {
  if (fp_) {
    std::fclose(fp_);
    fp_ = nullptr;
  }
  if (!tmp_.empty()) {
    ::unlink(tmp_.c_str());
    tmp_.clear();
  }
}

std::string writeFileAtomically(const std::string& path, const std::string& content, bool append) {
  AtomicFile f;
  if (!f.open(path, append)) return f.error();
  f.write(content);
  if (!f.commit()) return f.error();
  return {};
}

}  // namespace geovm
