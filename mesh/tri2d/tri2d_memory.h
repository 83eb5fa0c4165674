// Memory for the 2D kernel's large flat arrays: allocations of a few megabytes come from
// the heap like any other (so that a later stage, the node arrays or the output writer,
// reuses them once freed: fresh pages are slow to fault in on the shared virtual machine)
// and their whole 2 MiB pages are advised transparent huge pages (Linux), so that filling
// a 600,000-triangle mesh takes a few hundred page faults instead of tens of thousands.
// app/main.cpp advises the heap's first 64 MiB already; this covers larger meshes.
#pragma once
#include <cstddef>
#include <new>
#include <vector>

#include "common/huge_pages.h"

namespace geovm::mesh::tri2d {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    void* p = ::operator new(n * sizeof(T));
    adviseHugePages(p, n * sizeof(T));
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
