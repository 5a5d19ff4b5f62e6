// TM4C123GH6PM ADC (datasheet ch. 13; TivaWare inc/hw_adc.h; docs/hardware_facts.md 2). Sequencer 3
// (one sample per trigger) is used, started by the processor (PSSI). FIFO depths [U].
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t ADC0_BASE = 0x40038000U;
constexpr uint32_t ADCACTSS = 0x000U;
constexpr uint32_t ADCRIS = 0x004U;
constexpr uint32_t ADCIM = 0x008U;
constexpr uint32_t ADCISC = 0x00CU;
constexpr uint32_t ADCEMUX = 0x014U;
constexpr uint32_t ADCSSPRI = 0x020U;
constexpr uint32_t ADCPSSI = 0x028U;
constexpr uint32_t ADCSSMUX3 = 0x0A0U;
constexpr uint32_t ADCSSCTL3 = 0x0A4U;
constexpr uint32_t ADCSSFIFO3 = 0x0A8U;
constexpr uint32_t ADCPC = 0xFC4U;

constexpr uint32_t ADCACTSS_ASEN3 = 0x8U;
constexpr uint32_t ADCRIS_INR3 = 0x8U;
constexpr uint32_t ADCISC_IN3 = 0x8U;
constexpr uint32_t ADCEMUX_EM3_M = 0xF000U;  ///< 0 = processor trigger
constexpr uint32_t ADCPSSI_SS3 = 0x8U;
constexpr uint32_t ADCSSCTL3_IE0 = 0x4U;
constexpr uint32_t ADCSSCTL3_END0 = 0x2U;
constexpr uint32_t ADCSSFIFO3_DATA_M = 0xFFFU;  ///< 12-bit result

constexpr float kAdcReference_V = 3.3F;  ///< VDDA reference on the AutoPilot [U: board]
constexpr uint32_t kAdcFullScale = 4095U;

}  // namespace bluefoot::tm4c123::reg
