// RM48L952 system module, flash wrapper and ESM (TRM SPNU503; HALCoGen reg_system.h names;
// docs/hardware_facts.md 3). Register offsets from HALCoGen headers [S] where
// docs/hardware_facts.md gives them; the others, and every PLL / divider VALUE, are [U]: check
// against SPNU503 before running on a board.
#pragma once

#include <cstdint>

namespace bluefoot::rm48::reg {

constexpr uint32_t SYS1_BASE = 0xFFFFFF00U;            ///< system frame 1 (systemREG1) [S]
constexpr uint32_t SYS_CSDIS = SYS1_BASE + 0x30U;      ///< clock source disable [U offset]
constexpr uint32_t SYS_GHVSRC = SYS1_BASE + 0x48U;     ///< GCLK/HCLK/VCLK source [U offset]
constexpr uint32_t SYS_CSVSTAT = SYS1_BASE + 0x54U;    ///< clock source valid [U offset]
constexpr uint32_t SYS_MINITGCR = SYS1_BASE + 0x5CU;   ///< memory init global control [U offset]
constexpr uint32_t SYS_MSINENA = SYS1_BASE + 0x60U;    ///< memory init enable [U offset]
constexpr uint32_t SYS_MSTCGSTAT = SYS1_BASE + 0x68U;  ///< memory self-test/init status [U offset]
constexpr uint32_t SYS_PLLCTL1 = SYS1_BASE + 0x70U;    ///< [S: docs/hardware_facts.md 3]
constexpr uint32_t SYS_PLLCTL2 = SYS1_BASE + 0x74U;    ///< [S: docs/hardware_facts.md 3]
constexpr uint32_t SYS_CLKCNTL = SYS1_BASE + 0xD0U;    ///< peripheral enable, VCLK ratio [U offset]
constexpr uint32_t SYS_SYSESR = SYS1_BASE + 0xE4U;     ///< reset cause [U offset]

constexpr uint32_t SYS_CSDIS_PLL1 = 0x2U;            ///< clock source 1 = PLL1 [U]
constexpr uint32_t SYS_CSVSTAT_PLL1 = 0x2U;          ///< [U]
constexpr uint32_t SYS_MINITGCR_ENABLE = 0xAU;       ///< [S: docs/hardware_facts.md 3]
constexpr uint32_t SYS_MINITGCR_DISABLE = 0x5U;      ///< [S]
constexpr uint32_t SYS_MSINENA_CPU_RAM = 0x1U;       ///< bit 0 = CPU RAM [U]
constexpr uint32_t SYS_MSTCGSTAT_MINIDONE = 0x100U;  ///< [S]
constexpr uint32_t SYS_CLKCNTL_PENA = 0x100U;        ///< peripherals out of reset [U]
constexpr uint32_t SYS_CLKCNTL_VCLKR_S = 16U;        ///< VCLK = HCLK / (VCLKR + 1) [U]

/// PLL1 for 220 MHz from a 16 MHz oscillator [U: values as HALCoGen's RM48 default, from memory]:
/// f = 16 MHz / NR * NF / OD / R = 16 / 6 * 165 / 2 / 1 = 220 MHz (VCO 440 MHz).
constexpr uint32_t kPllNr = 6U;
constexpr uint32_t kPllNf = 165U;
constexpr uint32_t kPllOd = 2U;
constexpr uint32_t kPllR = 1U;
constexpr uint32_t SYS_PLLCTL1_VALUE = 0x20000000U /* ROF: no reset on slip [U] */ |
                                       ((kPllR - 1U) << 24) | ((kPllNr - 1U) << 16) |
                                       ((kPllNf - 1U) << 8);
constexpr uint32_t SYS_PLLCTL2_VALUE =
    (255U << 22) /* spreading off [U] */ | (7U << 12) | ((kPllOd - 1U) << 9) | 61U;
/// GCLK, HCLK and VCLK all from clock source 1 (PLL1) [U].
constexpr uint32_t SYS_GHVSRC_PLL1 = 0x01010001U;

constexpr uint32_t FLASH_BASE_REG = 0xFFF87000U;    ///< flash wrapper [U base]
constexpr uint32_t FLASH_FRDCNTL = FLASH_BASE_REG;  ///< read control, offset 0 [U]
/// 3 wait states, address wait state, pipeline mode, for 180-220 MHz [S: docs/hardware_facts.md 3].
constexpr uint32_t FLASH_FRDCNTL_220MHZ = (3U << 8) | (1U << 4) | 1U;

constexpr uint32_t kHclk_Hz = 220000000U;
/// VCLK = HCLK / 2 = 110 MHz [U: the datasheet may cap VCLK at 100 MHz (docs/hardware_facts.md 3);
/// then run HCLK at 200 MHz or VCLK at HCLK / 3 and recompute the SCI and RTI values].
constexpr uint32_t kVclkDivider = 2U;
constexpr uint32_t kVclk_Hz = kHclk_Hz / kVclkDivider;

}  // namespace bluefoot::rm48::reg
