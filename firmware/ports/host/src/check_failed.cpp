// bluefoot_check_failed() of the host port: the one definition for every host program (the
// simulator, its SIL processors, the host builds of the chip drivers and their tests). A failed
// BF_CHECK in firmware code running on the host is a bug: print where, then abort loudly, so a
// gtest fails as a crashed test and a death test (EXPECT_DEATH) sees the message.
#include <cstdio>
#include <cstdlib>

extern "C" void bluefoot_check_failed(const char* file, int line, const char* expr) {
  std::fprintf(stderr, "BF_CHECK failed: %s:%d: %s\n", file, line, expr);
  std::fflush(stderr);
  std::abort();
}
