// The one register access macro of the chip drivers (style: libopencm3's MMIO32).
//
// On the chips BF_MMIO32(addr) is the volatile 32-bit word at `addr`. When the drivers are
// compiled for the host unit tests (BLUEFOOT_MMIO_SIMULATED), the same expression is a proxy into
// a simulated register file (bluefoot/mmio/register_file.h), so the same driver source runs
// against a model of the peripheral whose writes a test can inspect and whose flag bits a test can
// set. Drivers use only `=`, `|=`, `&=`, `^=` and reads on it.
#pragma once

#include <cstdint>

#if defined(BLUEFOOT_MMIO_SIMULATED)
#include "bluefoot/mmio/register_file.h"
#define BF_MMIO32(addr) (::bluefoot::mmio::RegisterRef{static_cast<uint32_t>(addr)})
#else
#define BF_MMIO32(addr) (*reinterpret_cast<volatile uint32_t*>(static_cast<uintptr_t>(addr)))
#endif
