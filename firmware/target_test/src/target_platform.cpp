// Target half of the on-target test runtime (both QEMU machines): output and exit through
// semihosting, the C++ runtime hooks a bare-metal image needs, and the cycle counters.
#include <cstdint>

#include "bluefoot/target_test/target_test.h"
#include "semihosting.h"
#include "target_test_platform.h"

namespace bluefoot::target_test {

void platform_write_line(const char* text) {
  semihosting::write0(text);
  semihosting::write0("\n");
}

namespace {

#if defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
// SysTick (ARMv7-M ARM B3.3): SYST_CSR 0xE000E010, SYST_RVR 0xE000E014, SYST_CVR 0xE000E018.
// mps2-an386 clocks it at 25 MHz (QEMU hw/arm/mps2.c); with -icount shift=0 one instruction is
// one virtual nanosecond, so one count is 40 instructions. A 24-bit down-counter.
constexpr uint32_t kInstructionsPerCount = 40;
volatile uint32_t& syst(uint32_t addr) {
  return *reinterpret_cast<volatile uint32_t*>(addr);
}
void counter_start() {
  syst(0xE000E014U) = 0x00FFFFFFU;
  syst(0xE000E018U) = 0U;
  syst(0xE000E010U) = 0x5U;  // ENABLE | CLKSOURCE (processor clock), no interrupt
}
uint32_t counter_read() {
  return syst(0xE000E018U);
}
uint32_t counts_between(uint32_t earlier, uint32_t later) {
  return (earlier - later) & 0x00FFFFFFU;  // down-counter
}
#else
// ARMv7-R PMU cycle counter PMCCNTR (c9, c13, 0); QEMU counts it at 1 GHz of virtual time, which
// under -icount shift=0 is one count per instruction. A 32-bit up-counter.
constexpr uint32_t kInstructionsPerCount = 1;
void counter_start() {
  uint32_t pmcr = 0;
  asm volatile("mrc p15, 0, %0, c9, c12, 0" : "=r"(pmcr));
  pmcr |= 0x5U;  // E (enable) | C (reset cycle counter)
  asm volatile("mcr p15, 0, %0, c9, c12, 0" ::"r"(pmcr));
  asm volatile("mcr p15, 0, %0, c9, c12, 1" ::"r"(0x80000000U));  // PMCNTENSET.C
}
uint32_t counter_read() {
  uint32_t now = 0;
  asm volatile("mrc p15, 0, %0, c9, c13, 0" : "=r"(now));
  return now;
}
uint32_t counts_between(uint32_t earlier, uint32_t later) {
  return later - earlier;
}
#endif

// The hardware counter extended to 64 bits in software by adding the counts since the previous
// read, which is exact as long as reads come less than one counter wrap apart.
bool g_started = false;
uint32_t g_last = 0;
uint64_t g_total = 0;

}  // namespace

uint64_t cycle_counter() {
  if (!g_started) {
    counter_start();
    g_started = true;
    g_last = counter_read();
  }
  const uint32_t now = counter_read();
  g_total += counts_between(g_last, now);
  g_last = now;
  return g_total;
}

uint32_t instructions_per_count() {
  return kInstructionsPerCount;
}

}  // namespace bluefoot::target_test

extern "C" {

// Static constructors, run by the start-up code (no crt0: -nostartfiles).
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

[[noreturn]] void bluefoot_target_test_start() {
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  bluefoot::semihosting::exit(bluefoot::target_test::run_all());
}

/// Any CPU fault ends the test run with a recognisable exit code (100 + kind).
[[noreturn]] void bluefoot_target_test_fault(uint32_t kind) {
  bluefoot::semihosting::write0("FAULT: CPU exception in on-target test\n");
  bluefoot::semihosting::exit(100 + static_cast<int>(kind));
}

void bluefoot_check_failed(const char* file, int line, const char* expr) {
  (void)line;
  bluefoot::semihosting::write0("FAIL BF_CHECK ");
  bluefoot::semihosting::write0(file);
  bluefoot::semihosting::write0(": ");
  bluefoot::semihosting::write0(expr);
  bluefoot::semihosting::write0("\n");
  bluefoot::semihosting::exit(3);
}

void __cxa_pure_virtual() {
  bluefoot_target_test_fault(9);
}

}  // extern "C"
