// The AutoPilot board, RM48L952 side: which peripheral does what (thesis Table 2), in one place.
// LIN (SCI1, SCI-compatible mode) <-> TM4C UART1 and SCI (SCI2) <-> ODROID through the FTDI
// USB-serial, both 223 400 baud nominal. The IMU bus (thesis 2.3.1) is assumed to be MibSPI1
// [U: the schematic is not available]; the IMU parts are assumed (an MPU-9250 and an ADXL355,
// Imu12, docs/firmware.md).
#pragma once

#include "bluefoot/hal/uart_rates.h"
#include "bluefoot/rm48/regs/sci.h"
#include "bluefoot/rm48/regs/spi.h"
#include "bluefoot/rm48/regs/sys.h"
#include "bluefoot/rm48/regs/vim.h"
#include "bluefoot/rm48/sci_uart.h"
#include "bluefoot/rm48/spi_bus.h"
#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::rm48::board {

/// Control period of the motion brain: the thesis's ~100 Hz loop (3.1.1), from the model.
constexpr uint32_t kControlPeriod_us = period_us_from_hz(kControlRates.rm48_hz);
/// RTI tick: 1 kHz.
constexpr uint32_t kTick_us = 1000U;

constexpr SciConfig kSciLowerBrain{reg::SCILIN_BASE, reg::VIM_CH_LIN_LVL0,
                                   hal::uart_baud_bps(hal::UartId::kLowerBrain)};
constexpr SciConfig kSciUpperBrain{reg::SCI_BASE, reg::VIM_CH_SCI_LVL0,
                                   hal::uart_baud_bps(hal::UartId::kUpperBrain)};

/// IMU bus [U]: MibSPI1, SCS0, 1 MHz, mode 3 (CPOL 1, CPHA 0 in TI's phase convention), the
/// usual set-up of MEMS IMUs; check against the sensor parts once they are known.
constexpr SpiConfig kImuBus{reg::MIBSPI1_BASE, 1000000U, true, false, 0};
/// Second accelerometer (ADXL355, SPI mode 0) [U]: MibSPI3, SCS0, 1 MHz. Parts: rm48/imu12.h.
constexpr SpiConfig kImu2Bus{reg::MIBSPI3_BASE, 1000000U, false, false, 0};

}  // namespace bluefoot::rm48::board
