// The lower brain's TM4C123 image: the port's drivers under the lower brain application. The
// scheduler of the AX-12 bus runs on every wake-up (UART interrupts wake the WFI), the rest of
// the application on every 1 ms SysTick tick; the watchdog is fed after each tick's step, so a
// hung step resets the chip, which comes back in the safe state (power off, torque off).
#include "bluefoot/apps/lower_brain/lower_brain_app.h"
#include "bluefoot/hal/port.h"
#include "bluefoot/tm4c123/port.h"

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::port::port_init();
  const bool after_watchdog = bluefoot::tm4c123::port_reset_was_watchdog();
  static bluefoot::apps::LowerBrainApp app(hal, bluefoot::apps::lower_brain_default_model(),
                                           bluefoot::bluefoot_default_model(), after_watchdog);
  bluefoot::tm4c123::port_watchdog_start(bluefoot::tm4c123::kWatchdogTimeout_us);
  for (;;) {
    if (bluefoot::tm4c123::port_wait_event()) {
      app.step();
      bluefoot::tm4c123::port_watchdog_feed();
    } else {
      app.poll_bus();
    }
  }
}
