// The heap hook itself can fail: a new and a malloc while a counter lives are both counted, and
// nothing is counted after it ends. The no-allocation tests of the libraries rely on this.
#include <gtest/gtest.h>

#include <cstdlib>

#include "alloc_hook.h"

namespace bluefoot::test {
namespace {

TEST(AllocHook, SeesNewAndMallocOnlyWhileArmed) {
  int seen = 0;
  {
    AllocationCounter a;
    int* volatile p = new int(3);
    delete p;
    void* volatile q = std::malloc(16);
    std::free(q);
    seen = a.count();
  }
  EXPECT_EQ(seen, 2);
  int* volatile p = new int(4);  // disarmed: not counted by the next counter
  delete p;
  AllocationCounter b;
  EXPECT_EQ(b.count(), 0);
}

}  // namespace
}  // namespace bluefoot::test
