// RM48 real-time interrupt module (TRM SPNU503 "RTI"; docs/hardware_facts.md 3). RTICLK = VCLK and
// "FRC0 counts RTICLK / (CPUC0 + 1)" are [U].
#pragma once

#include <cstdint>

namespace bluefoot::rm48::reg {

constexpr uint32_t RTI_BASE = 0xFFFFFC00U;
constexpr uint32_t RTIGCTRL = RTI_BASE + 0x00U;
constexpr uint32_t RTITBCTRL = RTI_BASE + 0x04U;
constexpr uint32_t RTICAPCTRL = RTI_BASE + 0x08U;
constexpr uint32_t RTICOMPCTRL = RTI_BASE + 0x0CU;
constexpr uint32_t RTIFRC0 = RTI_BASE + 0x10U;
constexpr uint32_t RTIUC0 = RTI_BASE + 0x14U;
constexpr uint32_t RTICPUC0 = RTI_BASE + 0x18U;
constexpr uint32_t RTICOMP0 = RTI_BASE + 0x50U;
constexpr uint32_t RTIUDCP0 = RTI_BASE + 0x54U;
constexpr uint32_t RTISETINTENA = RTI_BASE + 0x80U;
constexpr uint32_t RTICLEARINTENA = RTI_BASE + 0x84U;
constexpr uint32_t RTIINTFLAG = RTI_BASE + 0x88U;

constexpr uint32_t RTIGCTRL_CNT0EN = 0x1U;
constexpr uint32_t RTIINT_COMP0 = 0x1U;
constexpr uint32_t RTIINTFLAG_ALL = 0x0007000FU;

}  // namespace bluefoot::rm48::reg
