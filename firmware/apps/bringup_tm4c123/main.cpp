// TM4C123 bring-up image: the port's drivers under the bring-up application, one step per
// 20 ms control period. Status on UART0 (XBee) once a second.
#include "bluefoot/bringup/bringup.h"
#include "bluefoot/hal/port.h"

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::port::port_init();
  bluefoot::bringup::Bringup app(hal, {50U, bluefoot::hal::UartId::kGroundStation});
  for (;;) {
    app.step(bluefoot::port::port_wait_period());
  }
}
