// RM48 start-up, C++ half (after startup_rm48.S has initialised the registers, the stacks, the
// VFP and the RAM ECC): clocks, .data copy, .bss zero, static constructors, main().
#include <cstdint>

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/rm48/regs/sys.h"
#include "bluefoot/rm48/system.h"

extern "C" {
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int bluefoot_app_main() asm("main");
[[noreturn]] void bluefoot_rm48_fault();

/// Whether PLL1 locked (read by port::port_init(), src/port.cpp).
bool bluefoot_rm48_clock_ok = false;
/// SYSESR at reset (0x8000 = power-on [S]; other bits watchdog, debug, software reset [U]).
uint32_t bluefoot_rm48_reset_cause = 0;

[[noreturn]] void bluefoot_rm48_c_start() {
  // Reset cause first, then clear it (write 1 to clear) so the next reset reports its own.
  const uint32_t cause = BF_MMIO32(bluefoot::rm48::reg::SYS_SYSESR);
  BF_MMIO32(bluefoot::rm48::reg::SYS_SYSESR) = cause;
  const bool clock_ok = bluefoot::rm48::system_clock_220mhz();
  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = _sbss; dst < _ebss;) {
    *dst++ = 0U;
  }
  bluefoot_rm48_clock_ok = clock_ok;
  bluefoot_rm48_reset_cause = cause;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  bluefoot_app_main();
  bluefoot_rm48_fault();
}
}
