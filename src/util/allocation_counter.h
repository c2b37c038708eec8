// Counting C++ allocations through a replaced global operator new: the tests hold a steady
// frame to none, on the desktop (tests/gl/frame_allocation_test) and in the web page (its
// pl_allocations). Linked only into the programs that count, never into the libraries: it
// replaces operator new for the whole program. Under AddressSanitizer nothing is replaced (its
// own operator new variants would pair with these deletes) and allocationsCounted() is false.
#pragma once

#include <cstddef>

namespace phonglab {

// Whether this build counts (false under AddressSanitizer).
bool allocationsCounted();
// Counts this thread's allocations from now (on) or stops (off). A driver's own threads, and
// allocations before, are not counted.
void countAllocations(bool on);
// The allocations counted so far; reset with resetAllocationCount.
std::size_t allocationCount();
void resetAllocationCount();

}  // namespace phonglab
