// RM48 bring-up image: the port's drivers under the bring-up application, one step per 10 ms
// control period. Status on SCI2 (to the ODROID) once a second.
#include "bluefoot/bringup/bringup.h"
#include "bluefoot/rm48/port.h"

extern "C" bool bluefoot_rm48_clock_ok;

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::rm48::port_init(bluefoot_rm48_clock_ok);
  bluefoot::bringup::Bringup app(hal, {100U, bluefoot::hal::UartId::kUpperBrain});
  for (;;) {
    app.step(bluefoot::rm48::port_wait_period());
  }
}
