// The port contract (bluefoot/hal/port.h) on the host: one board with every Table 2 UART, for an
// application run as a plain host program outside the simulator. Its clock and its control
// period follow the host's monotonic clock (the simulator never calls these: it steps each
// board's application itself, SilHarness, with the simulated time).
#include "bluefoot/hal/port.h"

#include <time.h>

#include "bluefoot/hal/uart_rates.h"
#include "bluefoot/ports/host/host_board.h"
#include "bluefoot/ports/host/host_port.h"
#include "bluefoot/ports/period_schedule.h"

namespace bluefoot::ports::host {
namespace {

HostBoard g_board;
uint32_t g_period_us = kDefaultPortPeriod_us;
PeriodSchedule g_schedule(kDefaultPortPeriod_us);
hal::Hal g_hal{};
// A period is at most ~10^5 one-microsecond-or-longer sleeps; more wake-ups than this without
// the period arriving means the clock has stopped.
constexpr uint32_t kMaxWakeupsPerPeriod = 100000000U;

uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000U + static_cast<uint64_t>(ts.tv_nsec) / 1000U;
}

uint32_t ticks_us() {
  const uint64_t now = monotonic_us();
  g_board.clock.set_now_us(now);
  return static_cast<uint32_t>(now);  // the schedule works modulo 2^32 (period_schedule.h)
}

}  // namespace

void set_port_period_us(uint32_t period_us) {
  g_period_us = period_us;
}

HostBoard& port_board() {
  return g_board;
}

}  // namespace bluefoot::ports::host

namespace bluefoot::port {

using namespace bluefoot::ports::host;  // NOLINT: the port's own statics

const hal::Hal& port_init() {
  for (int i = 0; i < static_cast<int>(hal::UartId::kCount); ++i) {
    const auto id = static_cast<hal::UartId>(i);
    g_board.enable_uart(id, hal::uart_baud_bps(id));
  }
  g_schedule = ports::PeriodSchedule(g_period_us);
  g_schedule.start(ticks_us());
  g_hal = g_board.hal();
  return g_hal;
}

uint32_t port_wait_period() {
  return ports::wait_period(
      g_schedule, kMaxWakeupsPerPeriod, [] { return ticks_us(); },
      [](uint32_t now) {
        const uint32_t left = g_schedule.next_tick() - now;
        const timespec ts{static_cast<time_t>(left / 1000000U),
                          static_cast<long>(left % 1000000U) * 1000L};
        nanosleep(&ts, nullptr);
      },
      [] { g_board.safe_state.enter(hal::PanicReason::kWatchdog); });
}

}  // namespace bluefoot::port
