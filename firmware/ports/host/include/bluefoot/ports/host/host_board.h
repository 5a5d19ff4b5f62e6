// The host port's composition root: one simulated processor's drivers, built statically, and the
// hal::Hal bundle the application receives (style: ArduPilot AP_HAL_SITL).
#pragma once

#include <array>

#include "bluefoot/hal/hal.h"
#include "bluefoot/ports/host/host_devices.h"
#include "bluefoot/ports/host/host_gpio.h"
#include "bluefoot/ports/host/host_uart.h"

namespace bluefoot::ports::host {

struct HostBoard {
  HostBoard() { gpio.attach_clock(&clock); }
  HostBoard(const HostBoard&) = delete;  // the GPIO points at this board's clock
  HostBoard& operator=(const HostBoard&) = delete;

  std::array<HostUart, static_cast<int>(hal::UartId::kCount)> uart;
  std::array<bool, static_cast<int>(hal::UartId::kCount)> has_uart{};  ///< which exist here
  HostGpio gpio;
  HostAdc adc;
  HostClock clock;
  HostImu imu;
  HostSafeState safe_state;

  HostUart& uart_at(hal::UartId id) { return uart[static_cast<int>(id)]; }
  /// Declares UART `id` present on this processor at `baud_bps`.
  void enable_uart(hal::UartId id, uint32_t baud_bps);
  /// The bundle for the application (pointers into this board; nullptr for absent UARTs).
  hal::Hal hal();
};

}  // namespace bluefoot::ports::host
