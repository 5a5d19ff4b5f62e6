// ARM semihosting (ARM "Semihosting for AArch32 and AArch64", as QEMU 7.2 implements it;
// docs/hardware_facts.md 4): the trap differs per profile and instruction set.
#pragma once

#include <cstdint>

namespace bluefoot::semihosting {

constexpr uint32_t kSysWrite0 = 0x04;        ///< r1 -> NUL-terminated string
constexpr uint32_t kSysExitExtended = 0x20;  ///< r1 -> {reason, exit code}
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

inline uint32_t call(uint32_t op, const void* arg) {
  register uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
#if defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
#elif defined(__thumb__)
  asm volatile("svc 0xab" : "+r"(r0) : "r"(r1) : "memory");
#else
  asm volatile("svc 0x123456" : "+r"(r0) : "r"(r1) : "memory");
#endif
  return r0;
}

inline void write0(const char* text) {
  call(kSysWrite0, text);
}

/// Ends the QEMU process with `code`. The block lives on the stack: QEMU reads it from memory that
/// must already be initialised (docs/hardware_facts.md 4).
[[noreturn]] inline void exit(int code) {
  const uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(code)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace bluefoot::semihosting
