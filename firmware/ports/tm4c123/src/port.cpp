// Composition root of the TM4C123 port (style: ArduPilot's HAL_ChibiOS): static drivers, the
// interrupt handlers that feed them, the HAL bundle.
#include "bluefoot/tm4c123/port.h"

#include "../board/autopilot_board.h"
#include "bluefoot/ports/period_schedule.h"
#include "bluefoot/tm4c123/adc_driver.h"
#include "bluefoot/tm4c123/gpio_driver.h"
#include "bluefoot/tm4c123/sysctl.h"
#include "bluefoot/tm4c123/systick_clock.h"
#include "bluefoot/tm4c123/uart_driver.h"
#include "bluefoot/tm4c123/watchdog_driver.h"
#include "safe_state.h"

namespace bluefoot::tm4c123 {
namespace {

// The clock the drivers are set up for; port_init() lowers it if the PLL does not lock.
uint32_t g_clock_hz = kSystemClock_Hz;

Tm4cUart g_uart0(board::kUartGroundStation, kSystemClock_Hz);
Tm4cUart g_uart1(board::kUartMotionBrain, kSystemClock_Hz);
Tm4cUart g_uart2(board::kUartServoBus, kSystemClock_Hz);
Tm4cGpio g_gpio(board::kGpio);
Tm4cAdc g_adc(board::kAdc);
SysTickClock g_clock;
Tm4cSafeState g_safe(board::kGpio);
Tm4cWatchdog g_watchdog;
PortHealth g_health{};
uint32_t g_event_tick = 0;
ports::PeriodSchedule g_period(board::kControlPeriod_us / (1000000U / board::kTick_Hz));

hal::Hal g_hal{
    {&g_uart0, &g_uart1, &g_uart2, nullptr, nullptr}, &g_gpio, &g_adc, nullptr, &g_clock, &g_safe};

// A period is 20 ticks; WFI also wakes on UART interrupts. More wake-ups than this without the
// period arriving means the tick has stopped.
constexpr uint32_t kMaxWakeupsPerPeriod = 1000000U;

}  // namespace

const PortHealth& port_health() {
  return g_health;
}

}  // namespace bluefoot::tm4c123

namespace bluefoot::port {

using namespace bluefoot::tm4c123;  // NOLINT: the port's own statics

const hal::Hal& port_init() {
  g_health.clock_80mhz = sysctl_clock_80mhz();
  // GPIO first: servo power is driven off before anything else can fail.
  g_health.gpio = g_gpio.init();
  if (!g_health.clock_80mhz) {
    g_clock_hz = 16000000U;
  }
  g_health.uart[0] = g_uart0.init();
  g_health.uart[1] = g_uart1.init();
  g_health.uart[2] = g_uart2.init();
  g_health.adc = g_adc.init();
  g_health.tick = g_clock.init(g_clock_hz, board::kTick_Hz);
  g_period.start(g_clock.ticks());
  const bool ok = g_health.clock_80mhz && g_health.gpio && g_health.uart[0] && g_health.uart[1] &&
                  g_health.uart[2] && g_health.adc && g_health.tick;
  if (!ok) {
    g_safe.enter(hal::PanicReason::kFault);
  }
  return g_hal;
}

uint32_t port_wait_period() {
  uint32_t last_tick = g_clock.ticks();
  return ports::wait_period(
      g_period, kMaxWakeupsPerPeriod, [] { return g_clock.ticks(); },
      [&last_tick](uint32_t now) {
        if (now != last_tick) {  // once per tick: collect the ADC conversion, start the next
          last_tick = now;
          g_adc.service();
        }
        asm volatile("wfi");
      },
      [] { g_safe.enter(hal::PanicReason::kWatchdog); });
}

}  // namespace bluefoot::port

namespace bluefoot::tm4c123 {

bool port_wait_event() {
  asm volatile("wfi");
  const uint32_t now = g_clock.ticks();
  if (now == g_event_tick) {
    return false;
  }
  g_event_tick = now;
  g_adc.service();  // once per tick: collect the conversion, start the next
  return true;
}

bool port_watchdog_start(uint32_t timeout_us) {
  if (!g_watchdog.start(g_clock_hz, timeout_us)) {
    g_safe.enter(hal::PanicReason::kWatchdog);
    return false;
  }
  return true;
}

void port_watchdog_feed() {
  g_watchdog.feed();
}

bool port_reset_was_watchdog() {
  return Tm4cWatchdog::take_reset_cause();
}

}  // namespace bluefoot::tm4c123

// Interrupt handlers (names of the vector table in startup/startup_tm4c123.cpp).
extern "C" {
void SysTick_Handler() {
  bluefoot::tm4c123::g_clock.isr();
}
void UART0_Handler() {
  bluefoot::tm4c123::g_uart0.isr();
}
void UART1_Handler() {
  bluefoot::tm4c123::g_uart1.isr();
}
void UART2_Handler() {
  bluefoot::tm4c123::g_uart2.isr();
}

/// Every CPU fault and unexpected interrupt: servo power off, then stop here (the debugger or a
/// reset takes it from there). Repeats the power-off so a half-ready GPIO port still gets it.
[[noreturn]] void bluefoot_tm4c_fault() {
  asm volatile("cpsid i");
  for (;;) {
    bluefoot::tm4c123::safe_state_power_off(bluefoot::tm4c123::board::kGpio);
  }
}

/// A failed BF_CHECK: safe state through the HAL object (latches the reason), then halt.
void bluefoot_check_failed(const char* file, int line, const char* expr) {
  (void)file;
  (void)line;
  (void)expr;
  bluefoot::tm4c123::g_safe.enter(bluefoot::hal::PanicReason::kCheckFailed);
  bluefoot_tm4c_fault();
}

void __cxa_pure_virtual() {
  bluefoot_tm4c_fault();
}
}
