// The source buffer and the line table (see source.h). A 10 MB script read into
// ordinary memory costs thousands of page faults and a zero fill before the read; here
// the buffer is allocated uninitialised, 2 MiB-aligned and advised as huge pages when
// large, and filled by read(2) directly.
#include "lang/source.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <new>

#include <fmt/format.h>

#include "common/huge_pages.h"

namespace geovm::lang {

namespace {
constexpr size_t kHuge = kHugePageSize;
}  // namespace

SourceText::~SourceText() {
  if (owned_) std::free(data_);
}

SourceText::SourceText(SourceText&& o) noexcept
    : data_(o.data_), size_(o.size_), cap_(o.cap_), owned_(o.owned_) {
  o.data_ = const_cast<char*>("");
  o.size_ = o.cap_ = 0;
  o.owned_ = false;
}

void SourceText::reserve(size_t cap) {
  if (cap <= cap_) return;
  char* p;
  if (cap >= kHuge) {
    cap = (cap + kHuge - 1) / kHuge * kHuge;
    p = static_cast<char*>(allocateHugePages(cap));
  } else {
    p = static_cast<char*>(std::malloc(cap));
  }
  if (!p) throw std::bad_alloc();
  if (size_) std::memcpy(p, data_, size_);
  if (owned_) std::free(data_);
  data_ = p;
  cap_ = cap;
  owned_ = true;
}

void SourceText::assign(std::string_view text) {
  size_ = 0;
  reserve(text.size() + 1);
  std::memcpy(data_, text.data(), text.size());
  size_ = text.size();
  data_[size_] = 0;
}

bool SourceText::read(int fd, std::string* why) {
  size_ = 0;
  struct stat st;
  size_t expect = fstat(fd, &st) == 0 && st.st_size > 0 ? size_t(st.st_size) : 0;
  // Offsets are 32-bit (tokens, spans, the line table): a bigger text cannot be parsed,
  // and is refused before anything is read.
  if (expect > kMaxSourceSize) {
    if (why)
      *why = fmt::format("{} bytes, more than the {} a script may have", expect, kMaxSourceSize);
    return false;
  }
  reserve(std::max<size_t>(expect + 1, 4096));
  for (;;) {  // until end of file (a file may hold more than its size announced)
    if (size_ + 1 == cap_) reserve(cap_ * 2);
    // In pieces of at most 1 MiB: a NUL byte (a binary file given as a script) ends the
    // reading there, and the lexer reports it at its line and column without the rest of
    // a possibly huge file being read.
    size_t room = std::min<size_t>(cap_ - 1 - size_, size_t(1) << 20);
    ssize_t n = ::read(fd, data_ + size_, room);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      if (why) *why = std::strerror(errno);
      return false;
    }
    if (n == 0) break;
    if (const void* nul = std::memchr(data_ + size_, 0, size_t(n))) {
      size_ = size_t(static_cast<const char*>(nul) - data_) + 1;  // keeps the NUL in the text
      break;
    }
    size_ += size_t(n);
    if (size_ > kMaxSourceSize) {
      if (why) *why = fmt::format("more than the {} bytes a script may have", kMaxSourceSize);
      return false;
    }
  }
  data_[size_] = 0;
  return true;
}

void LineTable::locate(uint32_t off, uint32_t& line, uint32_t& col, uint32_t& hint) const {
  if (off == kNoOffset) {
    line = col = 0;
    return;
  }
  uint32_t n = uint32_t(starts.size());
  uint32_t i = hint < n ? hint : 0;
  if (starts[i] <= off && (i + 1 == n || off < starts[i + 1])) {
    // the hinted line
  } else if (i + 1 < n && starts[i + 1] <= off && (i + 2 == n || off < starts[i + 2])) {
    ++i;  // the next one
  } else {
    i = uint32_t(std::upper_bound(starts.begin(), starts.end(), off) - starts.begin()) - 1;
  }
  hint = i;
  line = i + 1;
  col = off - starts[i] + 1;
}

}  // namespace geovm::lang
