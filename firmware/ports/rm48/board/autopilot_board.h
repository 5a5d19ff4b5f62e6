// The AutoPilot board, RM48L952 side: which peripheral does what (thesis Table 2), in one place.
// LIN (SCI1, SCI-compatible mode) <-> TM4C UART1 and SCI (SCI2) <-> ODROID through the FTDI
// USB-serial, both 223 400 baud nominal. The IMU bus (thesis 2.3.1) is assumed to be MibSPI1
// [U: the schematic is not available; no IMU driver is written yet, see docs/firmware.md].
#pragma once

#include "bluefoot/rm48/regs/sci.h"
#include "bluefoot/rm48/regs/sys.h"
#include "bluefoot/rm48/regs/vim.h"
#include "bluefoot/rm48/sci_uart.h"

namespace bluefoot::rm48::board {

/// Control period of the motion brain: the thesis's ~100 Hz loop (3.1.1).
constexpr uint32_t kControlPeriod_us = 10000U;
/// RTI tick: 1 kHz.
constexpr uint32_t kTick_us = 1000U;

constexpr SciConfig kSciLowerBrain{reg::SCILIN_BASE, reg::VIM_CH_LIN_LVL0, 223400U};
constexpr SciConfig kSciUpperBrain{reg::SCI_BASE, reg::VIM_CH_SCI_LVL0, 223400U};

}  // namespace bluefoot::rm48::board
