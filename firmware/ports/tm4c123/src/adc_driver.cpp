#include "bluefoot/tm4c123/adc_driver.h"

#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/adc.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"
#include "bluefoot/tm4c123/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

bool Tm4cAdc::init() {
  if (!sysctl_enable(SYSCTL_RCGCADC, SYSCTL_PRADC, 1U)) {
    return false;
  }
  for (const Pin& p : map_.pins) {
    if (!sysctl_enable(SYSCTL_RCGCGPIO, SYSCTL_PRGPIO, 1U << gpio_port_index(p.port_base))) {
      return false;
    }
    const uint32_t mask = 1U << p.pin;
    BF_MMIO32(p.port_base + GPIODIR) &= ~mask;
    BF_MMIO32(p.port_base + GPIOAFSEL) |= mask;
    BF_MMIO32(p.port_base + GPIODEN) &= ~mask;
    BF_MMIO32(p.port_base + GPIOAMSEL) |= mask;
  }
  // Sequencer 3 (datasheet 13.4.1): disable, processor trigger, one sample that ends the
  // sequence and sets the raw interrupt flag (polled, not enabled in the NVIC), enable last.
  BF_MMIO32(ADC0_BASE + ADCACTSS) &= ~ADCACTSS_ASEN3;
  BF_MMIO32(ADC0_BASE + ADCEMUX) &= ~ADCEMUX_EM3_M;
  BF_MMIO32(ADC0_BASE + ADCSSCTL3) = ADCSSCTL3_IE0 | ADCSSCTL3_END0;
  BF_MMIO32(ADC0_BASE + ADCIM) &= ~ADCISC_IN3;
  BF_MMIO32(ADC0_BASE + ADCISC) = ADCISC_IN3;
  BF_MMIO32(ADC0_BASE + ADCACTSS) |= ADCACTSS_ASEN3;
  current_ = 0;
  start(current_);
  return true;
}

void Tm4cAdc::start(int ch) {
  BF_MMIO32(ADC0_BASE + ADCSSMUX3) = map_.ain[ch];
  BF_MMIO32(ADC0_BASE + ADCPSSI) = ADCPSSI_SS3;
  pending_ = true;
}

void Tm4cAdc::service() {
  if (!pending_) {
    start(current_);
    return;
  }
  if ((BF_MMIO32(ADC0_BASE + ADCRIS) & ADCRIS_INR3) == 0U) {
    return;  // still converting: try again next tick
  }
  raw_[current_] = static_cast<uint16_t>(BF_MMIO32(ADC0_BASE + ADCSSFIFO3) & ADCSSFIFO3_DATA_M);
  ++count_[current_];
  BF_MMIO32(ADC0_BASE + ADCISC) = ADCISC_IN3;
  pending_ = false;
  current_ = (current_ + 1) % kNumAnalog;
  start(current_);
}

float Tm4cAdc::read_pin_volts(hal::AnalogIn ch) {
  const int i = static_cast<int>(ch);
  if (i < 0 || i >= kNumAnalog) {
    return 0.0F;
  }
  return static_cast<float>(raw_[i]) * (kAdcReference_V / static_cast<float>(kAdcFullScale));
}

uint32_t Tm4cAdc::conversions(hal::AnalogIn ch) const {
  const int i = static_cast<int>(ch);
  return i >= 0 && i < kNumAnalog ? count_[i] : 0U;
}

}  // namespace bluefoot::tm4c123
