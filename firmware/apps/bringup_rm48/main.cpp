// RM48 bring-up image: the port's drivers under the bring-up application, one step per 10 ms
// control period. Status on SCI2 (to the ODROID) once a second.
#include "bluefoot/bringup/bringup.h"
#include "bluefoot/hal/port.h"

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::port::port_init();
  bluefoot::bringup::Bringup app(hal, {100U, bluefoot::hal::UartId::kUpperBrain});
  for (;;) {
    app.step(bluefoot::port::port_wait_period());
  }
}
