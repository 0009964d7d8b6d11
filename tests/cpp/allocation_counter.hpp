#pragma once
// Counts heap allocations by replacing the global operator new, so a test can assert that a hot
// loop allocates nothing. Replacement functions must not be inline: include this header in
// exactly one source file of a test executable.

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // malloc/free pair by design
#endif

namespace chairnav::testing {
/// Number of operator new calls so far in this process.
inline std::atomic<long> g_allocations{0};
}  // namespace chairnav::testing

void* operator new(std::size_t n) {
  ++chairnav::testing::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
