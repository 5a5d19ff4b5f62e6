#include "bluefoot/ports/host/host_board.h"

#include "bluefoot/common/check.h"

namespace bluefoot::ports::host {

void HostBoard::enable_uart(hal::UartId id, uint32_t baud_bps) {
  const int i = static_cast<int>(id);
  BF_CHECK(i >= 0 && i < static_cast<int>(uart.size()));  // a logical UART, not kCount
  if (i < 0 || i >= static_cast<int>(uart.size())) {
    return;
  }
  has_uart[i] = true;
  uart[i].set_baud(baud_bps);
}

hal::Hal HostBoard::hal() {
  hal::Hal h{};
  for (int i = 0; i < static_cast<int>(uart.size()); ++i) {
    h.uart[i] = has_uart[i] ? &uart[i] : nullptr;
  }
  h.gpio = &gpio;
  h.adc = &adc;
  h.imu = &imu;
  h.clock = &clock;
  h.safe_state = &safe_state;
  return h;
}

}  // namespace bluefoot::ports::host
