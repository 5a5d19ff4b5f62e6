// A simulated register file for host tests of the chip drivers (see mmio.h). Heap-free: a fixed
// table of registers, a fixed log of every write, and per-register hooks (plain function pointers)
// that model side effects such as a data register that pops a receive FIFO when read.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::mmio {

/// Called on a driver's read of a hooked register; returns what the driver sees.
using ReadHook = uint32_t (*)(void* ctx, uint32_t addr, uint32_t stored);
/// Called on a driver's write of a hooked register; may change what is stored.
using WriteHook = void (*)(void* ctx, uint32_t addr, uint32_t value, uint32_t* stored);

/// One logged driver write, in program order.
struct Write {
  uint32_t addr;
  uint32_t value;
};

class RegisterFile {
 public:
  static constexpr size_t kMaxRegisters = 512;
  static constexpr size_t kMaxLog = 8192;

  /// Forget every register, hook and logged write (call at the start of each test).
  static void reset();
  /// Driver-side access (through BF_MMIO32): hooks and the log apply.
  static uint32_t read(uint32_t addr);
  static void write(uint32_t addr, uint32_t value);
  /// Test-side access: no hooks, not logged.
  static uint32_t peek(uint32_t addr);
  static void poke(uint32_t addr, uint32_t value);
  static void set_read_hook(uint32_t addr, ReadHook hook, void* ctx);
  static void set_write_hook(uint32_t addr, WriteHook hook, void* ctx);
  /// The writes since reset(), in order.
  static size_t write_count();
  static Write write_at(size_t i);
  /// Index of the first logged write to `addr` at or after `from`, or write_count() if none.
  static size_t find_write(uint32_t addr, size_t from = 0);
  /// Index of the last logged write to `addr`, or write_count() if none.
  static size_t last_write(uint32_t addr);
  /// Number of driver reads since reset() (to prove a poll loop is bounded).
  static size_t read_count();
};

/// What BF_MMIO32 yields on the host: reads and writes go through RegisterFile.
class RegisterRef {
 public:
  uint32_t addr;
  operator uint32_t() const { return RegisterFile::read(addr); }
  RegisterRef& operator=(uint32_t v) {
    RegisterFile::write(addr, v);
    return *this;
  }
  RegisterRef& operator|=(uint32_t v) { return *this = RegisterFile::read(addr) | v; }
  RegisterRef& operator&=(uint32_t v) { return *this = RegisterFile::read(addr) & v; }
  RegisterRef& operator^=(uint32_t v) { return *this = RegisterFile::read(addr) ^ v; }
};

}  // namespace bluefoot::mmio
