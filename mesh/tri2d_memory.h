// Memory for the 2D kernel's large flat arrays: an allocator that backs allocations of a
// few megabytes with transparent huge pages (Linux: a 2 MiB-aligned anonymous mapping
// advised MADV_HUGEPAGE), so that filling a 600,000-triangle mesh takes a few hundred page
// faults instead of tens of thousands; on a shared virtual machine the faults were a
// third of the meshing time. Smaller allocations (and other systems) use operator new.
#pragma once
#include <cstddef>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace geovm::mesh::tri2d {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHuge = size_t(2) << 20;  // 2 MiB
  static constexpr size_t kMin = size_t(512) << 10;  // below this: operator new

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  static size_t mappedSize(size_t n) { return (n * sizeof(T) + kHuge - 1) / kHuge * kHuge; }

  T* allocate(size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kMin) {
      const size_t size = mappedSize(n);
      // Map one huge page more, then trim to a 2 MiB-aligned start.
      void* raw = mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                       -1, 0);
      if (raw == MAP_FAILED) throw std::bad_alloc();
      char* base = static_cast<char*>(raw);
      const size_t skip = (kHuge - reinterpret_cast<size_t>(base) % kHuge) % kHuge;
      if (skip) munmap(base, skip);
      if (kHuge - skip) munmap(base + skip + size, kHuge - skip);
      madvise(base + skip, size, MADV_HUGEPAGE);
      return reinterpret_cast<T*>(base + skip);
    }
#endif
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }

  void deallocate(T* p, size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kMin) {
      munmap(p, mappedSize(n));
      return;
    }
#endif
    ::operator delete(p);
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

// A flat array of the kernel (vertices, triangles, per-triangle and per-vertex data).
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace geovm::mesh::tri2d
