// RM48 clocks: PLL1 to 220 MHz, flash wait states, VCLK divider (values [U], see regs/sys.h).
#pragma once

#include <cstdint>

namespace bluefoot::rm48 {

constexpr uint32_t kDefaultPolls = 1000000U;

/// HALCoGen systemInit() order: flash wait states for the target speed first, PLL1 configured
/// and enabled, wait for it to be valid (bounded), then GCLK/HCLK/VCLK from PLL1 and VCLK =
/// HCLK / 2. False if PLL1 is not valid within `max_polls` reads (clocks stay on the oscillator).
bool system_clock_220mhz(uint32_t max_polls = kDefaultPolls);

}  // namespace bluefoot::rm48
