// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0): the check of every EXI
// header and frame (docs/protocol.md "CRC"). Check value: crc16_ccitt_false("123456789") == 0x29B1.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::exi {

/// Initial value of a CRC before its first byte.
inline constexpr uint16_t kCrcInit = 0xFFFF;
/// CRC of the nine ASCII bytes "123456789" (the catalogue's check value).
inline constexpr uint16_t kCrcCheckValue = 0x29B1;

/// CRC-16/CCITT-FALSE of data[0..n), continued from `crc` (kCrcInit starts one afresh).
/// Table-driven: one lookup per byte, 512 bytes of constant table.
uint16_t crc16_ccitt_false(const uint8_t* data, size_t n, uint16_t crc = kCrcInit);

}  // namespace bluefoot::exi
