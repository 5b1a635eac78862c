#pragma once
// How much a run may hold in memory: what is listed or reserved ahead is refused by name beyond
// a quarter of the machine's memory, instead of ending in std::bad_alloc (or the OOM killer).
#include <unistd.h>

namespace blocksim {

/// A quarter of this machine's physical memory, in bytes.
inline double MemoryBudgetBytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(sysconf(_SC_PAGE_SIZE)) / 4;
}

}  // namespace blocksim
