// GPIO driver and safe state against the register file.
#include "bluefoot/tm4c123/gpio_driver.h"

#include <gtest/gtest.h>

#include "../board/autopilot_board.h"
#include "bluefoot/mmio/register_file.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/sysctl.h"
#include "safe_state.h"

using bluefoot::hal::DigitalIn;
using bluefoot::hal::DigitalOut;
using bluefoot::mmio::RegisterFile;
using namespace bluefoot::tm4c123;       // NOLINT
using namespace bluefoot::tm4c123::reg;  // NOLINT

namespace {

uint32_t masked(uint32_t base, int pin) {
  return base + GPIODATA_MASKED(1U << pin);
}

TEST(Gpio, OutputsStartOffAreOutputsAndWriteThroughTheMaskedAlias) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRGPIO, 0x3F);
  Tm4cGpio gpio(board::kGpio);
  ASSERT_TRUE(gpio.init());
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTC_BASE + GPIODIR) & 0xF0U, 0xF0U);
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTC_BASE + GPIODEN) & 0xF0U, 0xF0U);
  // The level is written before the pin becomes an output (no glitch to "on").
  EXPECT_LT(RegisterFile::find_write(masked(GPIO_PORTC_BASE, 4)),
            RegisterFile::find_write(GPIO_PORTC_BASE + GPIODIR));
  EXPECT_EQ(RegisterFile::peek(masked(GPIO_PORTC_BASE, 4)), 0U);
  gpio.write(DigitalOut::kLegPower1, true);
  EXPECT_EQ(RegisterFile::peek(masked(GPIO_PORTC_BASE, 4)), 1U << 4);
  EXPECT_TRUE(gpio.output_state(DigitalOut::kLegPower1));
  EXPECT_FALSE(gpio.output_state(DigitalOut::kLegPower2));
}

// Writing a pin the board does not have is a programming error, no longer silently ignored.
TEST(GpioDeathTest, WritingAPinOutsideTheBoardFailsItsCheck) {
  RegisterFile::reset();
  Tm4cGpio gpio(board::kGpio);
  EXPECT_DEATH(gpio.write(static_cast<DigitalOut>(200), true),
               "BF_CHECK failed: .*i < kNumOutputs");
}

TEST(Gpio, InputsArePulledUpAndActiveLowSwitchesReadTrueWhenGrounded) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRGPIO, 0x3F);
  Tm4cGpio gpio(board::kGpio);
  ASSERT_TRUE(gpio.init());
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTA_BASE + GPIOPUR) & 0x3CU, 0x3CU);
  EXPECT_EQ(RegisterFile::peek(GPIO_PORTA_BASE + GPIODIR) & 0x3CU, 0U);
  RegisterFile::poke(masked(GPIO_PORTA_BASE, 2), 0U);  // switch closed: pin low
  RegisterFile::poke(masked(GPIO_PORTA_BASE, 3), 1U << 3);
  EXPECT_TRUE(gpio.read(DigitalIn::kFootContact1));
  EXPECT_FALSE(gpio.read(DigitalIn::kFootContact2));
}

TEST(SafeState, PowersEveryServoSwitchOffAndLatchesTheFirstReason) {
  RegisterFile::reset();
  RegisterFile::poke(SYSCTL_PRGPIO, 0x3F);
  Tm4cGpio gpio(board::kGpio);
  ASSERT_TRUE(gpio.init());
  for (int i = 0; i < 6; ++i) {
    gpio.write(static_cast<DigitalOut>(i), true);
  }
  Tm4cSafeState safe(board::kGpio);
  safe.enter(bluefoot::hal::PanicReason::kLowBattery);
  safe.enter(bluefoot::hal::PanicReason::kFault);
  EXPECT_TRUE(safe.active());
  EXPECT_EQ(safe.reason(), bluefoot::hal::PanicReason::kLowBattery);
  for (int i = 0; i < 6; ++i) {
    const Pin& p = board::kGpio.outputs[i];
    EXPECT_EQ(RegisterFile::peek(masked(p.port_base, p.pin)), 0U) << "output " << i;
  }
}

}  // namespace
