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

namespace {

// The folder holding `path` ("." for a bare name).
std::string folderOf(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Copies the file open as `from` (read from its start) into `to`; false on an error.
bool copyInto(int from, int to) {
  char buf[1 << 16];
  if (::lseek(from, 0, SEEK_SET) != 0) return false;
  for (;;) {
    ssize_t n = ::read(from, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n == 0;
    for (ssize_t done = 0; done < n;) {
      ssize_t w = ::write(to, buf + done, size_t(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w < 0) return false;
      done += w;
    }
  }
}

bool isReadOnly(const std::string& path, const struct stat& st) {
  return ::access(path.c_str(), W_OK) != 0 || (st.st_mode & 0222) == 0;
}

}  // namespace

std::string writeProblem(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return "cannot write '" + path + "': it is a folder";
    if (S_ISREG(st.st_mode) && isReadOnly(path, st))
      return "cannot write '" + path + "': the file is read-only";
    if (S_ISREG(st.st_mode) && ::access(folderOf(path).c_str(), W_OK | X_OK) != 0)
      return "cannot write '" + path + "': " + std::strerror(errno);
    return {};
  }
  if (errno != ENOENT) return "cannot write '" + path + "': " + std::strerror(errno);
  if (::access(folderOf(path).c_str(), W_OK | X_OK) != 0)
    return "cannot create '" + path + "': " + std::strerror(errno);
  return {};
}

bool AtomicFile::open(const std::string& path, bool append) {
  abandon();
  path_ = path;
  direct_ = linked_ = false;
  struct stat st;
  bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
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
  // A read-only file is refused, as writing it in place would be (even for root, who
  // could write it: replacing it by rename would ignore its protection).
  if (exists && isReadOnly(path, st)) {
    error_ = "cannot write '" + path + "': the file is read-only";
    return false;
  }
  // A symbolic link stays a link: the file it points to is replaced.
  std::string target = path;
  if (char* real = ::realpath(path.c_str(), nullptr)) {
    struct stat lst;
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) target = real;
    std::free(real);
  }
  path_ = target;
  // The new file gets the replaced file's permissions, else the usual 0666 & ~umask.
  mode_t mask = umask(0);
  umask(mask);
  mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~mask);
  // A file with other hard links is rewritten in place once complete (renaming over it
  // would split it from its other names).
  linked_ = exists && st.st_nlink > 1;
  // An unnamed file in the destination folder (O_TMPFILE): until commit() links it, a
  // crash, a kill or a full disk leaves nothing behind. Folders whose file system has
  // no unnamed files get a named temporary (mkstemp), removed on every error.
  int fd = ::open(folderOf(target).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, mode);
  if (fd >= 0) {
    tmp_.clear();
    unnamed_ = true;
  } else {
    unnamed_ = false;
    tmp_ = target + ".tmp.XXXXXX";
    fd = mkstemp(tmp_.data());
    if (fd < 0) {
      error_ = "cannot create '" + path + "': " + std::strerror(errno);
      tmp_.clear();
      return false;
    }
  }
  fchmod(fd, mode);  // mkstemp creates 0600 files, and O_TMPFILE applies the umask
  fp_ = fdopen(fd, "w+b");
  if (!fp_) {
    error_ = "cannot write '" + path + "': " + std::strerror(errno);
    ::close(fd);
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
    tmp_.clear();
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

// Gives the complete unnamed file a name beside the target (a fresh random one) and
// returns true; the rename onto the target follows.
bool AtomicFile::nameUnnamed() {
  std::string proc = "/proc/self/fd/" + std::to_string(fileno(fp_));
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = path_ + ".tmp.XXXXXX";
    int probe = mkstemp(name.data());  // reserves a fresh name ...
    if (probe < 0) break;
    ::close(probe);
    ::unlink(name.c_str());  // ... that linkat then takes (it fails if someone else did)
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      tmp_ = name;
      return true;
    }
    if (errno != EEXIST) break;
  }
  error_ = "cannot create '" + path_ + "': " + std::strerror(errno);
  return false;
}

bool AtomicFile::commit() {
  if (!fp_) return false;
  bool ok = std::fflush(fp_) == 0 && !std::ferror(fp_);
  if (!ok) error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
  if (ok && !direct_ && linked_) {
    // Rewritten in place: the whole content exists before the target is touched.
    int to = ::open(path_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    ok = to >= 0 && copyInto(fileno(fp_), to);
    if (!ok) error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
    if (to >= 0 && ::close(to) != 0 && ok) {
      ok = false;
      error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
    }
  } else if (ok && !direct_ && unnamed_) {
    ok = nameUnnamed();
  }
  bool closed = std::fclose(fp_) == 0;
  fp_ = nullptr;
  if (ok && !closed) {
    ok = false;
    error_ = "error while writing '" + path_ + "': " + std::strerror(errno);
  }
  if (direct_) return ok;
  if (ok && !linked_ && std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    ok = false;
    error_ = "cannot rename to '" + path_ + "': " + std::strerror(errno);
  }
  if (!tmp_.empty() && (!ok || linked_)) ::unlink(tmp_.c_str());
  tmp_.clear();
  return ok;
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
