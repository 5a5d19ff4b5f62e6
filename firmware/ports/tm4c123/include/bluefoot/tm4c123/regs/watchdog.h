// TM4C123GH6PM Watchdog Timer 0 and the reset cause (datasheet SPMS376E ch. 16 and 5; TivaWare
// inc/hw_watchdog.h, inc/hw_sysctl.h names) [S: TivaWare headers; docs/lower_brain.md].
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t WATCHDOG0_BASE = 0x40000000U;
constexpr uint32_t WDTLOAD = 0x000U;   ///< reload value (counts down at the system clock)
constexpr uint32_t WDTVALUE = 0x004U;  ///< current count
constexpr uint32_t WDTCTL = 0x008U;
constexpr uint32_t WDTICR = 0x00CU;  ///< any write: clear the interrupt, reload the counter
constexpr uint32_t WDTRIS = 0x010U;
constexpr uint32_t WDTTEST = 0x418U;
constexpr uint32_t WDTLOCK = 0xC00U;

constexpr uint32_t WDTCTL_INTEN = 0x00000001U;   ///< start; interrupt on the first time-out
constexpr uint32_t WDTCTL_RESEN = 0x00000002U;   ///< reset on the second time-out
constexpr uint32_t WDTTEST_STALL = 0x00000100U;  ///< stop counting while the debugger halts
constexpr uint32_t WDTLOCK_UNLOCK = 0x1ACCE551U;

constexpr uint32_t SYSCTL_RESC = 0x400FE05CU;  ///< reset cause (sticky until written)
constexpr uint32_t SYSCTL_RESC_WDT0 = 0x00000008U;
constexpr uint32_t SYSCTL_RCGCWD = 0x400FE600U;  ///< run-mode clock gating, watchdogs
constexpr uint32_t SYSCTL_PRWD = 0x400FEA00U;    ///< peripheral ready, watchdogs

constexpr uint32_t INT_WATCHDOG = 34U;  ///< vector number (IRQ 18)

}  // namespace bluefoot::tm4c123::reg
