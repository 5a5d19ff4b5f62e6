// TM4C123 system control: the 80 MHz clock and peripheral clock gating.
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123 {

constexpr uint32_t kSystemClock_Hz = 80000000U;  ///< after sysctl_clock_80mhz()
constexpr uint32_t kDefaultPolls = 100000U;      ///< bound of every wait-for-hardware loop

/// 16 MHz crystal -> PLL 400 MHz -> /5 = 80 MHz through RCC2 (docs/hardware_facts.md 2, steps 1-9
/// [S]). Returns false if the PLL does not report lock within `max_polls` reads of SYSCTL_RIS; the
/// clock then stays on the bypassed oscillator (16 MHz) and the caller enters the safe state.
bool sysctl_clock_80mhz(uint32_t max_polls = kDefaultPolls);

/// Gate a peripheral's run-mode clock on (RCGCx |= bit) and wait for its PRx ready bit.
/// False if not ready within `max_polls` reads.
bool sysctl_enable(uint32_t rcgc_addr, uint32_t pr_addr, uint32_t bit,
                   uint32_t max_polls = kDefaultPolls);

}  // namespace bluefoot::tm4c123
