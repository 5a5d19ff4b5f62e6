// Pin assignments of the AutoPilot's TM4C123 (see autopilot_board.h for what is confirmed).
#include "autopilot_board.h"

#include "bluefoot/hal/uart_rates.h"
#include "bluefoot/tm4c123/regs/core.h"
#include "bluefoot/tm4c123/regs/gpio.h"
#include "bluefoot/tm4c123/regs/uart.h"

namespace bluefoot::tm4c123::board {

using namespace reg;  // NOLINT: register names as the datasheet spells them

// Servo-bus direction pin (tristate buffer enable, high = transmit) [U].
constexpr Pin kServoDir{GPIO_PORTD_BASE, 2, false};

const UartConfig kUartGroundStation{
    UART0_BASE,      1U << 0, INT_UART0, hal::uart_baud_bps(hal::UartId::kGroundStation),
    GPIO_PORTA_BASE, 0,       1,         1,
    false,           0U,      0};
const UartConfig kUartMotionBrain{
    UART1_BASE,      1U << 1, INT_UART1, hal::uart_baud_bps(hal::UartId::kMotionBrain),
    GPIO_PORTB_BASE, 0,       1,         1,
    false,           0U,      0};
// PD7 (U2TX) is a locked pin: the UART driver unlocks it (GPIOLOCK key, GPIOCR) before muxing.
const UartConfig kUartServoBus{UART2_BASE,
                               1U << 2,
                               INT_UART2,
                               hal::uart_baud_bps(hal::UartId::kServoBus),
                               GPIO_PORTD_BASE,
                               6,
                               7,
                               1,
                               true,
                               kServoDir.port_base,
                               kServoDir.pin};

// Order = hal::DigitalOut / hal::DigitalIn order.
const GpioMap kGpio{
    {
        {GPIO_PORTC_BASE, 4, false},  // kLegPower1 [U]
        {GPIO_PORTC_BASE, 5, false},  // kLegPower2 [U]
        {GPIO_PORTC_BASE, 6, false},  // kLegPower3 [U]
        {GPIO_PORTC_BASE, 7, false},  // kLegPower4 [U]
        {GPIO_PORTE_BASE, 0, false},  // kAuxPower1 [U]
        {GPIO_PORTE_BASE, 1, false},  // kAuxPower2 [U]
        kServoDir,                    // kServoBusTxEnable (also driven by the UART2 driver)
        {GPIO_PORTF_BASE, 1, false},  // kStatusLed [U] (red LED on the EK-TM4C123GXL)
    },
    {
        {GPIO_PORTA_BASE, 2, true},  // kFootContact1, switch to ground [U]
        {GPIO_PORTA_BASE, 3, true},  // kFootContact2 [U]
        {GPIO_PORTA_BASE, 4, true},  // kFootContact3 [U]
        {GPIO_PORTA_BASE, 5, true},  // kFootContact4 [U]
        {GPIO_PORTB_BASE, 5, true},  // kPowerFault, open-drain fault flag [U]
    },
};

// Battery dividers on AIN0 (PE3) and AIN1 (PE2) [U].
const AdcMap kAdc{
    {
        {GPIO_PORTE_BASE, 3, false},  // kBatteryComputeNet
        {GPIO_PORTE_BASE, 2, false},  // kBatteryMotorNet
    },
    {0, 1},
};

}  // namespace bluefoot::tm4c123::board
