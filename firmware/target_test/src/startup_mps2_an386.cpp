// Start-up of on-target test programs on QEMU's mps2-an386 (Cortex-M4F; docs/toolchain_notes.md 4):
// vector table, .data copy, .bss zero, FPU on, then the test runtime. Not the TM4C image's start-up
// (firmware/ports/tm4c123/startup): the memory map differs, the instruction set is the same.
#include <cstdint>

extern "C" {
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
[[noreturn]] void bluefoot_target_test_start();
[[noreturn]] void bluefoot_target_test_fault(uint32_t kind);

[[noreturn]] void Reset_Handler() {
  // CPACR (0xE000ED88): CP10 and CP11 full access before any float instruction (ARMv7-M B3.2.20).
  *reinterpret_cast<volatile uint32_t*>(0xE000ED88U) |= 0x00F00000U;
  asm volatile("dsb\n isb" ::: "memory");
  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = _sbss; dst < _ebss;) {
    *dst++ = 0U;
  }
  bluefoot_target_test_start();
}

[[noreturn]] void Fault_Handler() {
  bluefoot_target_test_fault(1);
}

__attribute__((section(".isr_vector"), used)) void* const g_test_vectors[16] = {
    _estack,
    reinterpret_cast<void*>(Reset_Handler),
    reinterpret_cast<void*>(Fault_Handler),  // NMI
    reinterpret_cast<void*>(Fault_Handler),  // HardFault
    reinterpret_cast<void*>(Fault_Handler),  // MemManage
    reinterpret_cast<void*>(Fault_Handler),  // BusFault
    reinterpret_cast<void*>(Fault_Handler),  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    reinterpret_cast<void*>(Fault_Handler),  // SVCall
    reinterpret_cast<void*>(Fault_Handler),  // DebugMonitor
    nullptr,
    reinterpret_cast<void*>(Fault_Handler),  // PendSV
    reinterpret_cast<void*>(Fault_Handler),  // SysTick (never enabled with TICKINT)
};
}
