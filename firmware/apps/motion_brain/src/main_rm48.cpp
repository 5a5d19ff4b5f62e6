// RM48 motion brain image: the port's drivers under the motion brain application, one step per
// 10 ms control period (thesis 3.1.1). Everything static: no heap.
#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/rm48/port.h"

extern "C" bool bluefoot_rm48_clock_ok;

int main() {
  const bluefoot::hal::Hal& hal = bluefoot::rm48::port_init(bluefoot_rm48_clock_ok);
  static bluefoot::apps::MotionBrainApp app(hal, bluefoot::bluefoot_default_model(),
                                            bluefoot::apps::kMotionBrainDefaults);
  for (;;) {
    bluefoot::rm48::port_wait_period();
    app.step();
  }
}
