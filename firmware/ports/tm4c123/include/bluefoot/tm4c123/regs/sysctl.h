// TM4C123GH6PM System Control (datasheet SPMS376E ch. 5; TivaWare inc/hw_sysctl.h names;
// docs/hardware_facts.md 2). Addresses and bits marked [S] there unless noted [U].
#pragma once

#include <cstdint>

namespace bluefoot::tm4c123::reg {

constexpr uint32_t SYSCTL_BASE = 0x400FE000U;
constexpr uint32_t SYSCTL_RIS = SYSCTL_BASE + 0x050U;  ///< raw interrupt status
constexpr uint32_t SYSCTL_RCC = SYSCTL_BASE + 0x060U;
constexpr uint32_t SYSCTL_GPIOHBCTL = SYSCTL_BASE + 0x06CU;
constexpr uint32_t SYSCTL_RCC2 = SYSCTL_BASE + 0x070U;
constexpr uint32_t SYSCTL_RCGCGPIO = SYSCTL_BASE + 0x608U;  ///< run-mode clock gating, GPIO
constexpr uint32_t SYSCTL_RCGCUART = SYSCTL_BASE + 0x618U;
constexpr uint32_t SYSCTL_RCGCADC = SYSCTL_BASE + 0x638U;
constexpr uint32_t SYSCTL_PRGPIO = SYSCTL_BASE + 0xA08U;  ///< peripheral ready, GPIO
constexpr uint32_t SYSCTL_PRUART = SYSCTL_BASE + 0xA18U;
constexpr uint32_t SYSCTL_PRADC = SYSCTL_BASE + 0xA38U;

constexpr uint32_t SYSCTL_RIS_PLLLRIS = 0x00000040U;  ///< PLL lock

constexpr uint32_t SYSCTL_RCC_XTAL_M = 0x000007C0U;
constexpr uint32_t SYSCTL_RCC_XTAL_16MHZ = 0x00000540U;

constexpr uint32_t SYSCTL_RCC2_USERCC2 = 0x80000000U;
constexpr uint32_t SYSCTL_RCC2_DIV400 = 0x40000000U;
constexpr uint32_t SYSCTL_RCC2_SYSDIV2_M = 0x1F800000U;  ///< SYSDIV2 bits 28:23
constexpr uint32_t SYSCTL_RCC2_SYSDIV2LSB = 0x00400000U;
constexpr uint32_t SYSCTL_RCC2_SYSDIV2_S =
    22U;  ///< SYSDIV2:SYSDIV2LSB as one 7-bit field with DIV400
constexpr uint32_t SYSCTL_RCC2_PWRDN2 = 0x00002000U;
constexpr uint32_t SYSCTL_RCC2_BYPASS2 = 0x00000800U;
constexpr uint32_t SYSCTL_RCC2_OSCSRC2_M = 0x00000070U;  ///< 0 = main oscillator

}  // namespace bluefoot::tm4c123::reg
