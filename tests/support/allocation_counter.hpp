#pragma once
// An allocation counter for "does not allocate" tests: operator new replaced for the test
// program that includes this (once, in one file). Weak, so that another file of the same
// program may replace it too without a link error; a test checks that this counter is the one
// in use (allocate once, see it count) and skips otherwise.
#include <atomic>
#include <cstdlib>
#include <new>

namespace occ_test {
inline std::atomic<long> g_allocations{0};
}

__attribute__((weak)) void* operator new(std::size_t n) {
    occ_test::g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
__attribute__((weak)) void* operator new[](std::size_t n) {
    occ_test::g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
__attribute__((weak)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((weak)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((weak)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((weak)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
