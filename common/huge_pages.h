// Transparent huge pages (Linux) for large, long-lived allocations: the one place where
// geovm advises memory. Page faults are slow on the shared virtual machines geovm runs
// on; a 2 MiB huge page replaces 512 of them. Elsewhere the calls do nothing special.
#pragma once
#include <cstddef>

namespace geovm {

inline constexpr size_t kHugePageSize = size_t(2) << 20;  // 2 MiB

// Advises the whole huge pages inside [p, p + size) (none if the range holds none).
void adviseHugePages(const void* p, size_t size);

// Gives the whole huge pages inside [p, p + size) back to the system (they read as zeros
// afterwards): for a large buffer read once, front to back.
void releaseHugePages(const void* p, size_t size);

// Moves the pages of the whole huge pages inside [from, from + size) into the whole huge
// pages inside [to, to + room), as many as fit, with their bytes (no copy, no zero fill:
// the bytes at `to` are to be overwritten), fresh pages taking their place at `from`; the
// rest of [from, from + size) is released as releaseHugePages does. Both ranges must be
// private anonymous memory of the process (malloc's). Returns the bytes moved.
size_t moveHugePages(const void* from, size_t size, void* to, size_t room);

// `size` bytes (a multiple of kHugePageSize) aligned on a huge page and advised, to be
// released with std::free; nullptr when the allocation fails.
void* allocateHugePages(size_t size);

}  // namespace geovm
