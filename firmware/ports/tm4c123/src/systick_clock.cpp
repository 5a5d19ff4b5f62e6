#include "bluefoot/tm4c123/systick_clock.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/core.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool SysTickClock::init(uint32_t clock_hz, uint32_t tick_hz) {
  if (tick_hz == 0U || clock_hz / tick_hz == 0U || clock_hz / tick_hz - 1U > 0x00FFFFFFU) {
    return false;
  }
  reload_ = clock_hz / tick_hz - 1U;
  us_per_tick_ = 1000000U / tick_hz;
  counts_per_us_ = clock_hz / 1000000U;
  BF_MMIO32(NVIC_ST_CTRL) = 0U;
  BF_MMIO32(NVIC_ST_RELOAD) = reload_;
  BF_MMIO32(NVIC_ST_CURRENT) = 0U;  // any write clears it and COUNT
  BF_MMIO32(NVIC_ST_CTRL) = NVIC_ST_CTRL_CLK_SRC | NVIC_ST_CTRL_INTEN | NVIC_ST_CTRL_ENABLE;
  return true;
}

uint64_t SysTickClock::now_us() const {
  // The tick count and the down-counter are read twice if a tick interrupt came in between.
  uint32_t t = ticks_;
  uint32_t cur = BF_MMIO32(NVIC_ST_CURRENT);
  if (ticks_ != t) {
    t = ticks_;
    cur = BF_MMIO32(NVIC_ST_CURRENT);
  }
  const uint32_t into_tick = (reload_ - (cur & 0x00FFFFFFU)) / counts_per_us_;
  uint64_t now = static_cast<uint64_t>(t) * us_per_tick_ + into_tick;
  // With interrupts masked the counter can wrap before the tick is counted: never go back.
  if (now < last_us_) {
    now = last_us_;
  }
  last_us_ = now;
  return now;
}

}  // namespace bluefoot::tm4c123
