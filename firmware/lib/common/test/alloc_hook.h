// A heap hook for the host tests that prove a library allocates nothing (style: Drake's "a test
// that proves an evaluation allocates nothing"). Linking bluefoot_alloc_hook_test replaces operator
// new/delete and wraps malloc, calloc, realloc, aligned_alloc and posix_memalign (linker --wrap,
// set by the target), so every heap entry of the program is seen while an AllocationCounter lives.
// One per test program; never linked into firmware.
#pragma once

namespace bluefoot::test {

/// Counts heap entries from construction to destruction (not nestable: one at a time).
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Heap entries (new, malloc & co.) since construction.
  int count() const;
};

}  // namespace bluefoot::test
