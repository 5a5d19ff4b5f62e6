#include "run/servo_bus_substeps.h"

namespace bluefoot::sim {

namespace {
void handle_all(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}
}  // namespace

void exchange_servo_bus_substeps(lcm::LCM& lcm, ServoBusEndpoint& servos, LcmUartSender& to_servos,
                                 LcmUartReceiver& from_servos, SimProcessor& master, int64_t t_us,
                                 int64_t step_us, int64_t sub_us) {
  const int64_t end_us = t_us + step_us;
  for (int64_t s = t_us; s < end_us; s += sub_us) {
    const int64_t e = s + sub_us < end_us ? s + sub_us : end_us;
    // The servos take what the master sent and release their replies up to e.
    handle_all(lcm);
    servos.pump(s * 1000, e * 1000);
    handle_all(lcm);
    if (e >= end_us || !master.poll || master.board.safe_state.active()) {
      continue;  // at end_us the master's next step takes over (the harness delivers first)
    }
    // The replies that have arrived by e reach the master, which reacts at once.
    from_servos.deliver(e * 1000);
    master.board.clock.set_now_us(static_cast<uint64_t>(e));
    master.poll();
    to_servos.pump(e * 1000, end_us * 1000);
  }
}

}  // namespace bluefoot::sim
