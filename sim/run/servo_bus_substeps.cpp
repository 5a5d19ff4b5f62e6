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
  // Inside the loop only `servos` and `to_servos` publish (the master's poll and the delivery
  // touch the HAL, never LCM), so after a drain the queue stays empty until one of them does:
  // an LCM poll of an empty memq queue is a select() that dispatches nothing, and skipping it
  // leaves every handler call and its order as it was (two of them per sub-step were ~10 % of a
  // default run's time, measured with perf).
  const auto published = [&] { return servos.published() + to_servos.published(); };
  handle_all(lcm);  // what the harness published before this phase
  int64_t drained_at = published();
  // Exactly the messages published since the drain: no trailing poll that finds the queue empty.
  const auto handle_new = [&] {
    for (int64_t n = published() - drained_at; n > 0 && lcm.handleTimeout(0) > 0; --n) {
    }
    drained_at = published();
  };
  for (int64_t s = t_us; s < end_us; s += sub_us) {
    const int64_t e = s + sub_us < end_us ? s + sub_us : end_us;
    // The servos take what the master sent and release their replies up to e.
    handle_new();
    servos.pump(s * 1000, e * 1000);
    handle_new();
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
