#pragma once
// Counts heap allocations: the test binary that includes this (once, in one source file)
// replaces the global operator new, so `AllocationCount()` sees every allocation.

#include <atomic>
#include <cstdlib>
#include <new>

namespace blocksim::testing {
inline std::atomic<long> allocation_count{0};
inline long AllocationCount() { return allocation_count.load(); }
}  // namespace blocksim::testing

void* operator new(std::size_t size) {
  ++blocksim::testing::allocation_count;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
