// TM4C123GH6PM start-up: the vector table (155 entries: 16 system + 139 IRQ slots, TivaWare
// hw_ints.h, docs/hardware_facts.md 2) with weak handlers an application or the port overrides,
// then the reset sequence: FPU on, .data copy, .bss zero, static constructors, main().
//
// Generated once from the vector numbers of docs/hardware_facts.md 2; entries without a name there
// use Default_Handler (which, like every fault, enters the safe state).
#include <cstdint>

extern "C" {
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
// The application's main(), called by its assembler name (ISO C++ forbids calling main).
int bluefoot_app_main() asm("main");
[[noreturn]] void bluefoot_tm4c_fault();

[[noreturn]] void Reset_Handler();
void Default_Handler() {
  bluefoot_tm4c_fault();
}

void ADC0SS0_Handler() __attribute__((weak, alias("Default_Handler")));
void ADC0SS1_Handler() __attribute__((weak, alias("Default_Handler")));
void ADC0SS2_Handler() __attribute__((weak, alias("Default_Handler")));
void ADC0SS3_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOA_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOB_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOC_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOD_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOE_Handler() __attribute__((weak, alias("Default_Handler")));
void GPIOF_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void TIMER0A_Handler() __attribute__((weak, alias("Default_Handler")));
void UART0_Handler() __attribute__((weak, alias("Default_Handler")));
void UART1_Handler() __attribute__((weak, alias("Default_Handler")));
void UART2_Handler() __attribute__((weak, alias("Default_Handler")));
void UART3_Handler() __attribute__((weak, alias("Default_Handler")));
void UART4_Handler() __attribute__((weak, alias("Default_Handler")));
void UART5_Handler() __attribute__((weak, alias("Default_Handler")));
void UART6_Handler() __attribute__((weak, alias("Default_Handler")));
void UART7_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void WTIMER0A_Handler() __attribute__((weak, alias("Default_Handler")));

[[noreturn]] void Reset_Handler() {
  // CPACR: CP10/CP11 full access before any floating-point instruction (TivaWare FPUEnable()).
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88U) |= 0x00F00000U;
  asm volatile("dsb\n isb" ::: "memory");
  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = _sbss; dst < _ebss;) {
    *dst++ = 0U;
  }
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) {
    (*f)();
  }
  bluefoot_app_main();
  // main() never returns on the chip; if it does, the board goes to its safe state.
  bluefoot_tm4c_fault();
}

using Vector = void (*)();

__attribute__((section(".isr_vector"), used)) const Vector g_vectors[155] = {
    reinterpret_cast<Vector>(_stack_top),  // 0: initial main stack pointer
    Reset_Handler,                         // 1
    NMI_Handler,                           // 2
    HardFault_Handler,                     // 3
    MemManage_Handler,                     // 4
    BusFault_Handler,                      // 5
    UsageFault_Handler,                    // 6
    nullptr,                               // 7: reserved
    nullptr,                               // 8: reserved
    nullptr,                               // 9: reserved
    nullptr,                               // 10: reserved
    SVC_Handler,                           // 11
    DebugMon_Handler,                      // 12
    nullptr,                               // 13: reserved
    PendSV_Handler,                        // 14
    SysTick_Handler,                       // 15
    GPIOA_Handler,                         // 16 (IRQ 0)
    GPIOB_Handler,                         // 17 (IRQ 1)
    GPIOC_Handler,                         // 18 (IRQ 2)
    GPIOD_Handler,                         // 19 (IRQ 3)
    GPIOE_Handler,                         // 20 (IRQ 4)
    UART0_Handler,                         // 21 (IRQ 5)
    UART1_Handler,                         // 22 (IRQ 6)
    Default_Handler,                       // 23 (IRQ 7)
    Default_Handler,                       // 24 (IRQ 8)
    Default_Handler,                       // 25 (IRQ 9)
    Default_Handler,                       // 26 (IRQ 10)
    Default_Handler,                       // 27 (IRQ 11)
    Default_Handler,                       // 28 (IRQ 12)
    Default_Handler,                       // 29 (IRQ 13)
    ADC0SS0_Handler,                       // 30 (IRQ 14)
    ADC0SS1_Handler,                       // 31 (IRQ 15)
    ADC0SS2_Handler,                       // 32 (IRQ 16)
    ADC0SS3_Handler,                       // 33 (IRQ 17)
    Default_Handler,                       // 34 (IRQ 18)
    TIMER0A_Handler,                       // 35 (IRQ 19)
    Default_Handler,                       // 36 (IRQ 20)
    Default_Handler,                       // 37 (IRQ 21)
    Default_Handler,                       // 38 (IRQ 22)
    Default_Handler,                       // 39 (IRQ 23)
    Default_Handler,                       // 40 (IRQ 24)
    Default_Handler,                       // 41 (IRQ 25)
    Default_Handler,                       // 42 (IRQ 26)
    Default_Handler,                       // 43 (IRQ 27)
    Default_Handler,                       // 44 (IRQ 28)
    Default_Handler,                       // 45 (IRQ 29)
    GPIOF_Handler,                         // 46 (IRQ 30)
    Default_Handler,                       // 47 (IRQ 31)
    Default_Handler,                       // 48 (IRQ 32)
    UART2_Handler,                         // 49 (IRQ 33)
    Default_Handler,                       // 50 (IRQ 34)
    Default_Handler,                       // 51 (IRQ 35)
    Default_Handler,                       // 52 (IRQ 36)
    Default_Handler,                       // 53 (IRQ 37)
    Default_Handler,                       // 54 (IRQ 38)
    Default_Handler,                       // 55 (IRQ 39)
    Default_Handler,                       // 56 (IRQ 40)
    Default_Handler,                       // 57 (IRQ 41)
    Default_Handler,                       // 58 (IRQ 42)
    Default_Handler,                       // 59 (IRQ 43)
    Default_Handler,                       // 60 (IRQ 44)
    Default_Handler,                       // 61 (IRQ 45)
    Default_Handler,                       // 62 (IRQ 46)
    Default_Handler,                       // 63 (IRQ 47)
    Default_Handler,                       // 64 (IRQ 48)
    Default_Handler,                       // 65 (IRQ 49)
    Default_Handler,                       // 66 (IRQ 50)
    Default_Handler,                       // 67 (IRQ 51)
    Default_Handler,                       // 68 (IRQ 52)
    Default_Handler,                       // 69 (IRQ 53)
    Default_Handler,                       // 70 (IRQ 54)
    Default_Handler,                       // 71 (IRQ 55)
    Default_Handler,                       // 72 (IRQ 56)
    Default_Handler,                       // 73 (IRQ 57)
    Default_Handler,                       // 74 (IRQ 58)
    UART3_Handler,                         // 75 (IRQ 59)
    UART4_Handler,                         // 76 (IRQ 60)
    UART5_Handler,                         // 77 (IRQ 61)
    UART6_Handler,                         // 78 (IRQ 62)
    UART7_Handler,                         // 79 (IRQ 63)
    Default_Handler,                       // 80 (IRQ 64)
    Default_Handler,                       // 81 (IRQ 65)
    Default_Handler,                       // 82 (IRQ 66)
    Default_Handler,                       // 83 (IRQ 67)
    Default_Handler,                       // 84 (IRQ 68)
    Default_Handler,                       // 85 (IRQ 69)
    Default_Handler,                       // 86 (IRQ 70)
    Default_Handler,                       // 87 (IRQ 71)
    Default_Handler,                       // 88 (IRQ 72)
    Default_Handler,                       // 89 (IRQ 73)
    Default_Handler,                       // 90 (IRQ 74)
    Default_Handler,                       // 91 (IRQ 75)
    Default_Handler,                       // 92 (IRQ 76)
    Default_Handler,                       // 93 (IRQ 77)
    Default_Handler,                       // 94 (IRQ 78)
    Default_Handler,                       // 95 (IRQ 79)
    Default_Handler,                       // 96 (IRQ 80)
    Default_Handler,                       // 97 (IRQ 81)
    Default_Handler,                       // 98 (IRQ 82)
    Default_Handler,                       // 99 (IRQ 83)
    Default_Handler,                       // 100 (IRQ 84)
    Default_Handler,                       // 101 (IRQ 85)
    Default_Handler,                       // 102 (IRQ 86)
    Default_Handler,                       // 103 (IRQ 87)
    Default_Handler,                       // 104 (IRQ 88)
    Default_Handler,                       // 105 (IRQ 89)
    Default_Handler,                       // 106 (IRQ 90)
    Default_Handler,                       // 107 (IRQ 91)
    Default_Handler,                       // 108 (IRQ 92)
    Default_Handler,                       // 109 (IRQ 93)
    WTIMER0A_Handler,                      // 110 (IRQ 94)
    Default_Handler,                       // 111 (IRQ 95)
    Default_Handler,                       // 112 (IRQ 96)
    Default_Handler,                       // 113 (IRQ 97)
    Default_Handler,                       // 114 (IRQ 98)
    Default_Handler,                       // 115 (IRQ 99)
    Default_Handler,                       // 116 (IRQ 100)
    Default_Handler,                       // 117 (IRQ 101)
    Default_Handler,                       // 118 (IRQ 102)
    Default_Handler,                       // 119 (IRQ 103)
    Default_Handler,                       // 120 (IRQ 104)
    Default_Handler,                       // 121 (IRQ 105)
    Default_Handler,                       // 122 (IRQ 106)
    Default_Handler,                       // 123 (IRQ 107)
    Default_Handler,                       // 124 (IRQ 108)
    Default_Handler,                       // 125 (IRQ 109)
    Default_Handler,                       // 126 (IRQ 110)
    Default_Handler,                       // 127 (IRQ 111)
    Default_Handler,                       // 128 (IRQ 112)
    Default_Handler,                       // 129 (IRQ 113)
    Default_Handler,                       // 130 (IRQ 114)
    Default_Handler,                       // 131 (IRQ 115)
    Default_Handler,                       // 132 (IRQ 116)
    Default_Handler,                       // 133 (IRQ 117)
    Default_Handler,                       // 134 (IRQ 118)
    Default_Handler,                       // 135 (IRQ 119)
    Default_Handler,                       // 136 (IRQ 120)
    Default_Handler,                       // 137 (IRQ 121)
    Default_Handler,                       // 138 (IRQ 122)
    Default_Handler,                       // 139 (IRQ 123)
    Default_Handler,                       // 140 (IRQ 124)
    Default_Handler,                       // 141 (IRQ 125)
    Default_Handler,                       // 142 (IRQ 126)
    Default_Handler,                       // 143 (IRQ 127)
    Default_Handler,                       // 144 (IRQ 128)
    Default_Handler,                       // 145 (IRQ 129)
    Default_Handler,                       // 146 (IRQ 130)
    Default_Handler,                       // 147 (IRQ 131)
    Default_Handler,                       // 148 (IRQ 132)
    Default_Handler,                       // 149 (IRQ 133)
    Default_Handler,                       // 150 (IRQ 134)
    Default_Handler,                       // 151 (IRQ 135)
    Default_Handler,                       // 152 (IRQ 136)
    Default_Handler,                       // 153 (IRQ 137)
    Default_Handler,                       // 154 (IRQ 138)
};
}  // extern "C"
