// Composition root of the RM48 port: static drivers, the IRQ dispatch, the HAL bundle.
#include "bluefoot/rm48/port.h"

#include "../board/autopilot_board.h"
#include "bluefoot/hal/safe_state.h"
#include "bluefoot/mmio/mmio.h"
#include "bluefoot/ports/period_schedule.h"
#include "bluefoot/rm48/imu12.h"
#include "bluefoot/rm48/regs/vim.h"
#include "bluefoot/rm48/rti_clock.h"
#include "bluefoot/rm48/sci_uart.h"

namespace bluefoot::rm48 {
namespace {

Rm48Sci g_lin(board::kSciLowerBrain, reg::kVclk_Hz);
Rm48Sci g_sci(board::kSciUpperBrain, reg::kVclk_Hz);
RtiClock g_clock;
Rm48SpiBus g_imu_bus(board::kImuBus, reg::kVclk_Hz);
Rm48SpiBus g_imu2_bus(board::kImu2Bus, reg::kVclk_Hz);
void wait_us(uint32_t us);
Imu12 g_imu(g_imu_bus, g_imu2_bus, wait_us, g_clock);

/// The motion brain's safe state: stop commanding the lower brain (which then times out and
/// powers the servos down on its own, thesis 3.1.1 safety routine).
class Rm48SafeState final : public hal::SafeState {
 public:
  void enter(hal::PanicReason reason) override {
    g_lin.block_tx();
    if (!active_) {
      reason_ = reason;
    }
    active_ = true;
  }
  bool active() const override { return active_; }

 private:
  volatile bool active_ = false;
  hal::PanicReason reason_ = hal::PanicReason::kFault;
};

Rm48SafeState g_safe;
PortHealth g_health{};
ports::PeriodSchedule g_period(board::kControlPeriod_us / board::kTick_us);
// WFI also wakes on SCI interrupts. More wake-ups than this without the period arriving means
// the tick has stopped.
constexpr uint32_t kMaxWakeupsPerPeriod = 1000000U;

hal::Hal g_hal{
    {nullptr, nullptr, nullptr, &g_lin, &g_sci}, nullptr, nullptr, nullptr, &g_clock, &g_safe};

/// Start-up waits of the IMU on the RTI tick (1 ms; bounded by the wake-up limit).
void wait_us(uint32_t us) {
  const uint32_t start = g_clock.ticks();
  const uint32_t ticks = us / board::kTick_us + 1U;
  for (uint32_t k = 0; k < kMaxWakeupsPerPeriod && g_clock.ticks() - start < ticks; ++k) {
    asm volatile("wfi");
  }
}

}  // namespace

const PortHealth& port_health() {
  return g_health;
}

Rm48SpiBus& port_imu_bus() {
  return g_imu_bus;
}

}  // namespace bluefoot::rm48

extern "C" bool bluefoot_rm48_clock_ok;  // set by the start-up code (startup/c_start.cpp)

namespace bluefoot::port {

using namespace bluefoot::rm48;  // NOLINT: the port's own statics

const hal::Hal& port_init() {
  const bool clock_ok = bluefoot_rm48_clock_ok;
  g_health.clock_220mhz = clock_ok;
  g_lin.init();
  g_sci.init();
  g_imu_bus.init();
  g_imu2_bus.init();
  g_health.tick = g_clock.init(reg::kVclk_Hz, board::kTick_us);
  g_period.start(g_clock.ticks());
  asm volatile("cpsie i");
  if (!clock_ok || !g_health.tick) {
    g_safe.enter(hal::PanicReason::kFault);
  } else if (g_imu.init()) {
    g_hal.imu = &g_imu;  // absent or failing its self-test: no IMU (nullptr), as before
  }
  return g_hal;
}

uint32_t port_wait_period() {
  return ports::wait_period(
      g_period, kMaxWakeupsPerPeriod, [] { return g_clock.ticks(); },
      [](uint32_t) { asm volatile("wfi"); }, [] { g_safe.enter(hal::PanicReason::kWatchdog); });
}

}  // namespace bluefoot::port

extern "C" {

/// Called by the IRQ entry (startup/startup_rm48.S) in IRQ mode: VIM IRQINDEX names the channel.
void bluefoot_rm48_irq_dispatch() {
  using namespace bluefoot::rm48;  // NOLINT
  const uint32_t index = BF_MMIO32(reg::VIM_IRQINDEX);
  if (index == 0U) {
    return;  // phantom interrupt
  }
  switch (index - 1U) {
    case reg::VIM_CH_RTI_COMP0:
      g_clock.isr();
      break;
    case reg::VIM_CH_LIN_LVL0:
      g_lin.isr();
      break;
    case reg::VIM_CH_SCI_LVL0:
      g_sci.isr();
      break;
    default:
      break;
  }
}

/// Aborts, undefined instructions, unexpected SVC/FIQ: safe state, then stop here.
[[noreturn]] void bluefoot_rm48_fault() {
  asm volatile("cpsid if");
  bluefoot::rm48::g_safe.enter(bluefoot::hal::PanicReason::kFault);
  for (;;) {
  }
}

void bluefoot_check_failed(const char* file, int line, const char* expr) {
  (void)file;
  (void)line;
  (void)expr;
  bluefoot::rm48::g_safe.enter(bluefoot::hal::PanicReason::kCheckFailed);
  bluefoot_rm48_fault();
}

void __cxa_pure_virtual() {
  bluefoot_rm48_fault();
}
}
