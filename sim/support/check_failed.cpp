// bluefoot_check_failed() for host programs and tests: a failed BF_CHECK in firmware code running
// on the host is a bug; print where and abort loudly (a gtest then fails as a crashed test).
#include <cstdio>
#include <cstdlib>

extern "C" void bluefoot_check_failed(const char* file, int line, const char* expr) {
  std::fprintf(stderr, "BF_CHECK failed: %s:%d: %s\n", file, line, expr);
  std::abort();
}
