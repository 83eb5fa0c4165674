// Memory for the 2D kernel's large flat arrays: allocations of a few megabytes come from
// the heap like any other (so that a later stage, the node arrays or the output writer,
// reuses them once freed: fresh pages are slow to fault in on the shared virtual machine)
// and their whole 2 MiB pages are advised transparent huge pages (Linux), so that filling
// a 600,000-triangle mesh takes a few hundred page faults instead of tens of thousands.
// app/main.cpp advises the heap's first 64 MiB already; this covers larger meshes.
#pragma once
#include <cstddef>
#include <cstdint>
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

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    void* p = ::operator new(n * sizeof(T));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const auto begin = (a + kHuge - 1) / kHuge * kHuge, end = (a + n * sizeof(T)) / kHuge * kHuge;
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, size_t) { ::operator delete(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

// A flat array of the kernel (vertices, triangles, per-triangle and per-vertex data).
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace geovm::mesh::tri2d
