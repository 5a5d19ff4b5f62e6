// TM4C123GH6PM GPIO (datasheet ch. 10; TivaWare inc/hw_gpio.h; docs/hardware_facts.md 2). APB
// apertures.
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t GPIO_PORTA_BASE = 0x40004000U;
constexpr uint32_t GPIO_PORTB_BASE = 0x40005000U;
constexpr uint32_t GPIO_PORTC_BASE = 0x40006000U;
constexpr uint32_t GPIO_PORTD_BASE = 0x40007000U;
constexpr uint32_t GPIO_PORTE_BASE = 0x40024000U;
constexpr uint32_t GPIO_PORTF_BASE = 0x40025000U;

/// GPIODATA is address-masked: address bits 9:2 select which pins a read or write touches.
constexpr uint32_t GPIODATA_MASKED(uint32_t pin_mask) {
  return (pin_mask & 0xFFU) << 2;
}
constexpr uint32_t GPIODATA_ALL = 0x3FCU;
constexpr uint32_t GPIODIR = 0x400U;
constexpr uint32_t GPIOIS = 0x404U;
constexpr uint32_t GPIOIBE = 0x408U;
constexpr uint32_t GPIOIEV = 0x40CU;
constexpr uint32_t GPIOIM = 0x410U;
constexpr uint32_t GPIORIS = 0x414U;
constexpr uint32_t GPIOICR = 0x41CU;
constexpr uint32_t GPIOAFSEL = 0x420U;
constexpr uint32_t GPIODR2R = 0x500U;
constexpr uint32_t GPIOODR = 0x50CU;
constexpr uint32_t GPIOPUR = 0x510U;
constexpr uint32_t GPIOPDR = 0x514U;
constexpr uint32_t GPIODEN = 0x51CU;
constexpr uint32_t GPIOLOCK = 0x520U;
constexpr uint32_t GPIOCR = 0x524U;
constexpr uint32_t GPIOAMSEL = 0x528U;
constexpr uint32_t GPIOPCTL = 0x52CU;

constexpr uint32_t GPIO_LOCK_KEY = 0x4C4F434BU;  ///< unlocks GPIOCR of PD7 and PF0

/// Port index (A = 0 .. F = 5) of an APB GPIO base, the bit of RCGCGPIO / PRGPIO.
constexpr uint32_t gpio_port_index(uint32_t base) {
  return base >= GPIO_PORTE_BASE ? 4U + ((base - GPIO_PORTE_BASE) >> 12)
                                 : (base - GPIO_PORTA_BASE) >> 12;
}

}  // namespace bluefoot::tm4c123::reg
