// On-target unit tests: one test source runs natively on the host and under QEMU on both ISAs
// (docs/firmware.md "On-target tests"). No gtest on the target: these few helpers count failed
// expectations and print reported values, which tools/bluefoot_cli/qemu.py (`compare`) checks
// between the host run and the QEMU run (float32 tolerance).
//
// A test source defines bluefoot_target_test_run(); the runtime calls it, prints a summary line and
// exits with the number of failed expectations (0 = pass), through semihosting on the target.
#pragma once

#include <cstdint>

/// Defined by each test program: run every check once.
void bluefoot_target_test_run();

namespace bluefoot::target_test {

/// Record one expectation; prints file:line and the expression when it fails.
void expect(bool ok, const char* expr, const char* file, int line);
/// Record |actual - expected| <= tol; prints both values when it fails.
void expect_near(float actual, float expected, float tol, const char* expr, const char* file,
                 int line);
/// Print `VALUE <name> <float32 bits in hex>`: the comparison with the other platform's run.
void report_value(const char* name, float value);
/// Print `INT <name> <decimal>`: compared exactly with the other platform's run.
void report_int(const char* name, int32_t value);
/// Print `BENCH <name> <count>` (instruction counts; see cycle_counter()). Not compared.
void report_bench(const char* name, uint64_t count);
/// Free-running instruction/cycle counter of the platform: on the R5F the PMU cycle counter, on
/// the M4 SysTick; under `qemu -icount shift=0` both advance with retired instructions. The
/// host returns 0 (benchmarks there belong in Google Benchmark).
uint64_t cycle_counter();
/// Instructions per cycle_counter() tick (M4: SysTick counts at 25 MHz while QEMU's
/// -icount shift=0 retires one instruction per ns: 40).
uint32_t instructions_per_count();
/// Write a NUL-terminated line (a newline is appended).
void print_line(const char* text);

/// Number of failed expectations so far.
int failures();
/// Number of expectations so far.
int checks();

}  // namespace bluefoot::target_test

#define BF_EXPECT(cond) ::bluefoot::target_test::expect((cond), #cond, __FILE__, __LINE__)
#define BF_EXPECT_NEAR(actual, expected, tol) \
  ::bluefoot::target_test::expect_near((actual), (expected), (tol), #actual, __FILE__, __LINE__)
