// ADC driver against the register file: sequencer 3 set-up and the non-blocking conversions.
#include "bluefoot/tm4c123/adc_driver.h"

#include <gtest/gtest.h>

#include "../board/autopilot_board.h"
#include "bluefoot/mmio/register_file.h"
#include "bluefoot/tm4c123/regs/adc.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"

using bluefoot::hal::AnalogIn;
using bluefoot::mmio::RegisterFile;
using namespace bluefoot::tm4c123;       // NOLINT
using namespace bluefoot::tm4c123::reg;  // NOLINT

namespace {

TEST(Adc, ConvertsEachChannelInTurnWithoutWaiting) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRADC, 1);
  RegisterFile::poke(SYSCTL_PRGPIO, 0x3F);
  Tm4cAdc adc(board::kAdc);
  ASSERT_TRUE(adc.init());
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTE_BASE + GPIOAMSEL) & 0xCU, 0xCU);
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTE_BASE + GPIODEN) & 0xCU, 0U);
  EXPECT_EQ(RegisterFile::peek(ADC0_BASE + ADCSSCTL3), ADCSSCTL3_IE0 | ADCSSCTL3_END0);
  EXPECT_NE(RegisterFile::peek(ADC0_BASE + ADCACTSS) & ADCACTSS_ASEN3, 0U);
  EXPECT_EQ(RegisterFile::peek(ADC0_BASE + ADCSSMUX3), 0U);  // AIN0 first
  // Not finished: service() returns at once and keeps the old value.
  adc.service();
  EXPECT_EQ(adc.conversions(AnalogIn::kBatteryComputeNet), 0U);
  // Finished: 2048 of 4095 at 3.3 V.
  RegisterFile::poke(ADC0_BASE + ADCRIS, ADCRIS_INR3);
  RegisterFile::poke(ADC0_BASE + ADCSSFIFO3, 2048);
  adc.service();
  EXPECT_EQ(adc.conversions(AnalogIn::kBatteryComputeNet), 1U);
  EXPECT_NEAR(adc.read_pin_volts(AnalogIn::kBatteryComputeNet), 2048.0F * 3.3F / 4095.0F, 1e-6F);
  EXPECT_EQ(RegisterFile::peek(ADC0_BASE + ADCSSMUX3), 1U);  // next: AIN1
  EXPECT_EQ(RegisterFile::peek(ADC0_BASE + ADCPSSI), ADCPSSI_SS3);
}

}  // namespace
