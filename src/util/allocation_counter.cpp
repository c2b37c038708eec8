// The replaced operator new that counts (util/allocation_counter.h).
#include "util/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include "util/sanitizers.h"

namespace {
thread_local bool counting = false;
std::atomic<std::size_t> allocations{0};
}  // namespace

#if !defined(PHONGLAB_ASAN)
namespace {
void* allocate(std::size_t n) {
    if (counting) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
}  // namespace

// The other forms (nothrow, sized delete) are the library's, which call these.
void* operator new(std::size_t n) {
    return allocate(n);
}
void* operator new[](std::size_t n) {
    return allocate(n);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

namespace phonglab {

bool allocationsCounted() {
#if defined(PHONGLAB_ASAN)
    return false;
#else
    return true;
#endif
}

void countAllocations(bool on) {
    counting = on;
}

std::size_t allocationCount() {
    return allocations.load(std::memory_order_relaxed);
}

void resetAllocationCount() {
    allocations.store(0, std::memory_order_relaxed);
}

}  // namespace phonglab
