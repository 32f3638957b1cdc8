// A global operator new that counts heap allocations (one relaxed atomic increment each),
// for the benchmarks' allocs_per_iter and the fork-allocation test. It replaces the global
// operator new of the binary, so include it from exactly one source file of that binary.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace counting_new {
inline std::atomic<uint64_t> allocations{0};
// Off while several threads allocate: one counter shared by every thread would bounce its
// cache line between cores on every allocation and slow the measured code down.
inline std::atomic<bool> counting{true};
}  // namespace counting_new

// Out of line, so that GCC does not pair the inlined malloc with a delete expression
// (-Wmismatched-new-delete).
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (counting_new::counting.load(std::memory_order_relaxed))
    counting_new::allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) {
  return ::operator new(size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
