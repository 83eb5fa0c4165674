// The process's memory budget (-max_memory): a limit on the private memory the process
// may allocate (RLIMIT_DATA: the heap and anonymous mappings; mapped input files and
// thread stacks are not counted), so that a script or a file asking for more memory than
// the budget gets a clear "Out of memory" error at the statement that asked for it
// instead of the kernel's out-of-memory killer taking the process (or another one) down.
#pragma once
#include <cstdint>
#include <string>

namespace geovm {

// What an allocation that failed is reported as (at the statement when a script ran it).
inline constexpr const char* kOutOfMemoryMessage =
    "Out of memory (the command needs more memory than is available; -max_memory sets the "
    "limit)";

// The machine's physical memory in bytes (0 if unknown): the default budget.
uint64_t physicalMemoryBytes();

// Limits the process (and the children it starts, which inherit it) to `bytes` of
// private memory; 0 removes the limit. Returns false with a message in `error`.
// Builds with AddressSanitizer ignore it (the sanitizer's shadow memory needs terabytes
// of address space) and return true.
bool setMemoryLimit(uint64_t bytes, std::string& error);

}  // namespace geovm
