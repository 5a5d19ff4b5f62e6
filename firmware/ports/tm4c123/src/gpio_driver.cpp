#include "bluefoot/tm4c123/gpio_driver.h"

#include "bluefoot/common/check.h"
#include "bluefoot/mmio/mmio.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"
#include "bluefoot/tm4c123/sysctl.h"

namespace bluefoot::tm4c123 {

using namespace reg;  // NOLINT: register names as the datasheet spells them

namespace {

void unlock_if_needed(const Pin& p) {
  gpio_pin_unlock_if_needed(p.port_base, p.pin);
}

bool enable_port(uint32_t base) {
  return sysctl_enable(SYSCTL_RCGCGPIO, SYSCTL_PRGPIO, 1U << gpio_port_index(base));
}

}  // namespace

/// PD7 and PF0 are locked (NMI / JTAG-safe pins): GPIOLOCK key, then GPIOCR (docs/hardware_facts.md
/// 2).
void gpio_pin_unlock_if_needed(uint32_t port_base, uint8_t pin) {
  const bool locked =
      (port_base == GPIO_PORTD_BASE && pin == 7U) || (port_base == GPIO_PORTF_BASE && pin == 0U);
  if (locked) {
    BF_MMIO32(port_base + GPIOLOCK) = GPIO_LOCK_KEY;
    BF_MMIO32(port_base + GPIOCR) |= 1U << pin;
  }
}

void gpio_pin_write(const Pin& p, bool value) {
  const uint32_t mask = 1U << p.pin;
  BF_MMIO32(p.port_base + GPIODATA_MASKED(mask)) = (value != p.active_low) ? mask : 0U;
}

bool gpio_pin_read(const Pin& p) {
  const uint32_t mask = 1U << p.pin;
  const bool high = (BF_MMIO32(p.port_base + GPIODATA_MASKED(mask)) & mask) != 0U;
  return high != p.active_low;
}

void gpio_pin_make_output(const Pin& p) {
  const uint32_t mask = 1U << p.pin;
  unlock_if_needed(p);
  BF_MMIO32(p.port_base + GPIOAFSEL) &= ~mask;
  BF_MMIO32(p.port_base + GPIOAMSEL) &= ~mask;
  BF_MMIO32(p.port_base + GPIODIR) |= mask;
  BF_MMIO32(p.port_base + GPIODEN) |= mask;
}

void gpio_pin_make_input_pullup(const Pin& p) {
  const uint32_t mask = 1U << p.pin;
  unlock_if_needed(p);
  BF_MMIO32(p.port_base + GPIOAFSEL) &= ~mask;
  BF_MMIO32(p.port_base + GPIOAMSEL) &= ~mask;
  BF_MMIO32(p.port_base + GPIODIR) &= ~mask;
  BF_MMIO32(p.port_base + GPIOPUR) |= mask;
  BF_MMIO32(p.port_base + GPIODEN) |= mask;
}

bool Tm4cGpio::init() {
  for (const Pin& p : map_.outputs) {
    if (!enable_port(p.port_base)) {
      return false;
    }
    gpio_pin_write(p, false);  // level before direction: no glitch to "on"
    gpio_pin_make_output(p);
  }
  for (const Pin& p : map_.inputs) {
    if (!enable_port(p.port_base)) {
      return false;
    }
    gpio_pin_make_input_pullup(p);
  }
  for (bool& s : state_) {
    s = false;
  }
  return true;
}

void Tm4cGpio::write(hal::DigitalOut pin, bool value) {
  const int i = static_cast<int>(pin);
  BF_CHECK(i >= 0 && i < kNumOutputs);  // a hal::DigitalOut of this board
  if (i < 0 || i >= kNumOutputs) {
    return;  // not reached on the chip (the check enters the safe state)
  }
  gpio_pin_write(map_.outputs[i], value);
  state_[i] = value;
}

bool Tm4cGpio::read(hal::DigitalIn pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kNumInputs && gpio_pin_read(map_.inputs[i]);
}

bool Tm4cGpio::output_state(hal::DigitalOut pin) const {
  const int i = static_cast<int>(pin);
  return i >= 0 && i < kNumOutputs && state_[i];
}

}  // namespace bluefoot::tm4c123
