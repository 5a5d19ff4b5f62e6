// RM48 motion brain image: the port's drivers under the motion brain application, one step per
// 10 ms control period (thesis 3.1.1). Everything static: no heap.
#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/hal/port.h"

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::port::port_init();
  static bluefoot::apps::MotionBrainApp app(hal, bluefoot::bluefoot_default_model(),
                                            bluefoot::apps::kMotionBrainDefaults);
  for (;;) {
    bluefoot::port::port_wait_period();
    app.step();
  }
}
