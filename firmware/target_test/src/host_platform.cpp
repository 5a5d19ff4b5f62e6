// Host half of the on-target test runtime: the same test source as a native program.
#include <cstdio>
#include <cstdlib>

#include "bluefoot/target_test/target_test.h"
#include "target_test_platform.h"

namespace bluefoot::target_test {

void platform_write_line(const char* text) {
  std::fputs(text, stdout);
  std::fputc('\n', stdout);
}

uint64_t cycle_counter() {
  return 0;
}
uint32_t instructions_per_count() {
  return 1;
}

}  // namespace bluefoot::target_test

extern "C" void bluefoot_check_failed(const char* file, int line, const char* expr) {
  std::printf("FAIL %s:%d: BF_CHECK(%s)\n", file, line, expr);
  std::fflush(stdout);
  std::_Exit(3);
}

int main() {
  const int rc = bluefoot::target_test::run_all();
  std::fflush(stdout);
  return rc;
}
