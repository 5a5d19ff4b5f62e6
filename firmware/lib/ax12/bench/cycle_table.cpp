// Prints the bus cycle the scheduler achieves against the fake servos (simulated time, exact and
// deterministic) for several scheduler call periods and Return Delay Times, next to the limit
// computed from the byte counts (docs/lower_brain.md "Bus timing budget"):
//   build/host/firmware/lib/ax12/ax12_cycle_table
#include <cstdio>

#include "bluefoot/ax12/bus_scheduler.h"
#include "bluefoot/ax12/fake_servos.h"

namespace {

using namespace bluefoot::ax12;  // NOLINT: a small program

// One SYNC_WRITE of 16 goals (56 B), 16 READs (8 B + RDT + 8 B reply), one of them the slow
// rotation's 14-byte reply: the cycle the wire allows, us.
double limit_us(int rdt_units) {
  return 10.0 * 56 + 16 * (10.0 * 16 + 2.0 * rdt_units) + 10.0 * 6;
}

void row(uint32_t call_us, uint8_t rdt) {
  BusModel m = ax12_default_bus_model();
  m.return_delay_units = rdt;

  BusScheduler bus(m, bluefoot::bluefoot_default_model().servo);
  testing::FakeBus fake;
  bus.set_torque(true);
  for (int k = 0; k < kMaxServos; ++k) {
    bus.set_goal_rad(k, 0.0f);
  }
  uint8_t rx[64];
  uint8_t tx[BusScheduler::kMaxTxBytes];
  uint32_t c0 = 0;
  for (uint64_t t = 0; t < 3000000; t += call_us) {
    if (t == 1000000) {
      c0 = bus.counters().full_cycles;
    }
    const size_t n = fake.receive(t, rx, sizeof rx);
    fake.transmit(t, tx, bus.step(t, rx, n, tx, sizeof tx));
  }
  const double hz = (bus.counters().full_cycles - c0) / 2.0;
  std::printf("| %7u | %3u (%3u us) | %8.0f | %6.1f | %8u | %6.1f |\n", call_us, rdt, 2U * rdt,
              limit_us(rdt), 1e6 / limit_us(rdt), bus.counters().last_cycle_us, hz);
}

}  // namespace

int main() {
  std::printf("| call period us | RDT (delay) | limit us | limit Hz | cycle us | achieved Hz |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (uint32_t call : {10U, 100U, 250U, 1000U}) {
    row(call, 10);
  }
  row(10, 0);
  row(10, 250);
  return 0;
}
