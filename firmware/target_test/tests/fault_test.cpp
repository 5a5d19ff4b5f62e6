// Deliberately executes an undefined instruction: the on-target runtime must report the CPU fault
// and end QEMU with exit code 100 + kind instead of hanging or passing (ctest
// qemu.fault_is_reported, chip presets only).
#include "bluefoot/target_test/target_test.h"

void bluefoot_target_test_run() {
  BF_EXPECT(true);
  asm volatile("udf #0");
  BF_EXPECT(false);  // never reached
}
