// Simulated register file (host tests only; see register_file.h).
#include "bluefoot/mmio/register_file.h"

#include <cstdio>
#include <cstdlib>

namespace bluefoot::mmio {
namespace {

struct Slot {
  uint32_t addr;
  uint32_t value;
  ReadHook read_hook;
  void* read_ctx;
  WriteHook write_hook;
  void* write_ctx;
};

Slot g_slots[RegisterFile::kMaxRegisters];
size_t g_used = 0;
Write g_log[RegisterFile::kMaxLog];
size_t g_log_len = 0;
size_t g_reads = 0;

Slot& slot(uint32_t addr) {
  for (size_t i = 0; i < g_used; ++i) {
    if (g_slots[i].addr == addr) {
      return g_slots[i];
    }
  }
  if (g_used == RegisterFile::kMaxRegisters) {
    std::fprintf(stderr, "register file full (%zu registers)\n", g_used);
    std::abort();
  }
  g_slots[g_used] = Slot{addr, 0U, nullptr, nullptr, nullptr, nullptr};
  return g_slots[g_used++];
}

}  // namespace

void RegisterFile::reset() {
  g_used = 0;
  g_log_len = 0;
  g_reads = 0;
}

uint32_t RegisterFile::read(uint32_t addr) {
  ++g_reads;
  Slot& s = slot(addr);
  return s.read_hook != nullptr ? s.read_hook(s.read_ctx, addr, s.value) : s.value;
}

void RegisterFile::write(uint32_t addr, uint32_t value) {
  if (g_log_len == kMaxLog) {
    std::fprintf(stderr, "register write log full (%zu writes)\n", g_log_len);
    std::abort();
  }
  g_log[g_log_len++] = Write{addr, value};
  Slot& s = slot(addr);
  if (s.write_hook != nullptr) {
    s.write_hook(s.write_ctx, addr, value, &s.value);
  } else {
    s.value = value;
  }
}

uint32_t RegisterFile::peek(uint32_t addr) {
  return slot(addr).value;
}
void RegisterFile::poke(uint32_t addr, uint32_t value) {
  slot(addr).value = value;
}

void RegisterFile::set_read_hook(uint32_t addr, ReadHook hook, void* ctx) {
  Slot& s = slot(addr);
  s.read_hook = hook;
  s.read_ctx = ctx;
}

void RegisterFile::set_write_hook(uint32_t addr, WriteHook hook, void* ctx) {
  Slot& s = slot(addr);
  s.write_hook = hook;
  s.write_ctx = ctx;
}

size_t RegisterFile::write_count() {
  return g_log_len;
}
Write RegisterFile::write_at(size_t i) {
  return i < g_log_len ? g_log[i] : Write{0U, 0U};
}

size_t RegisterFile::find_write(uint32_t addr, size_t from) {
  for (size_t i = from; i < g_log_len; ++i) {
    if (g_log[i].addr == addr) {
      return i;
    }
  }
  return g_log_len;
}

size_t RegisterFile::last_write(uint32_t addr) {
  for (size_t i = g_log_len; i > 0; --i) {
    if (g_log[i - 1].addr == addr) {
      return i - 1;
    }
  }
  return g_log_len;
}

size_t RegisterFile::read_count() {
  return g_reads;
}

}  // namespace bluefoot::mmio
