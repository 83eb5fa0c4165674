// Read-only file mappings (see mapped_file.h).
#include "common/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace geovm {

MappedFile::~MappedFile() {
  if (data_ && size_) munmap(const_cast<char*>(data_), size_);
}

bool MappedFile::open(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    error_ = std::strerror(errno);
    return false;
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    error_ = std::strerror(errno);
    ::close(fd);
    return false;
  }
  size_ = size_t(st.st_size);
  if (size_ == 0) {
    ::close(fd);
    data_ = "";
    return true;
  }
  // Populated at once: the readers read every page, and one call beats a fault per page.
  void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    error_ = std::strerror(errno);
    size_ = 0;
    return false;
  }
  madvise(p, size_, MADV_SEQUENTIAL);
  data_ = static_cast<const char*>(p);
  return true;
}

void MappedFile::release(size_t from, size_t to) const {
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const size_t begin = (from + page - 1) / page * page, end = std::min(to, size_) / page * page;
  if (end > begin) madvise(const_cast<char*>(data_) + begin, end - begin, MADV_DONTNEED);
}

}  // namespace geovm
