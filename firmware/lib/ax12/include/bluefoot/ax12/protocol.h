// Dynamixel Protocol 1.0 as the AX-12A speaks it (ROBOTIS e-Manual "Protocol 1.0" and "AX-12A";
// docs/lower_brain.md "The AX-12A protocol"): packet layout, checksum, instructions, status error
// bits, control table addresses, and the encoders of the four instructions the bus master uses.
//
//   instruction: 0xFF 0xFF ID LEN INSTR P1..PN CHK     status: 0xFF 0xFF ID LEN ERR P1..PN CHK
//   LEN = N + 2; CHK = ~(ID + LEN + INSTR/ERR + P1 + ... + PN) & 0xFF; bytes on the wire = LEN + 4.
//
// Plain functions over caller-owned buffers: no heap, no HAL, host and both chips.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::ax12 {

inline constexpr uint8_t kHeader = 0xFF;
inline constexpr uint8_t kBroadcastId = 0xFE;
inline constexpr uint8_t kMaxId = 0xFD;  ///< ids 0..253 address one servo
/// Largest LEN a packet can declare (one byte); so at most 253 parameters.
inline constexpr size_t kMaxLen = 255;
inline constexpr size_t kMaxParams = kMaxLen - 2;
/// Bytes around the parameters: two header bytes, ID, LEN, INSTR/ERR, CHK.
inline constexpr size_t kOverhead = 6;
inline constexpr size_t kMaxPacket = kMaxLen + 4;

/// Instruction codes (e-Manual Protocol 1.0, "Instruction").
enum class Instruction : uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kReset = 0x06,
  kSyncWrite = 0x83,
};
/// True for the seven codes above.
bool instruction_known(uint8_t code);
/// "PING", "READ", ... or nullptr for an unknown code.
const char* instruction_name(uint8_t code);

/// Status packet error byte bits (e-Manual Protocol 1.0, "Status Packet"). Bit 7 is always 0.
enum ErrorBit : uint8_t {
  kErrInputVoltage = 1u << 0,
  kErrAngleLimit = 1u << 1,
  kErrOverheating = 1u << 2,
  kErrRange = 1u << 3,
  kErrChecksum = 1u << 4,
  kErrOverload = 1u << 5,
  kErrInstruction = 1u << 6,
};
/// Name of error bit `bit` (0..6): "input_voltage", "angle_limit", ... ; nullptr for bit 7.
const char* error_bit_name(int bit);

/// AX-12A control table addresses (e-Manual AX-12A, "Control Table"); sizes in bytes in comments.
enum Address : uint8_t {
  kModelNumber = 0,          ///< 2, read-only (12)
  kFirmwareVersion = 2,      ///< 1
  kId = 3,                   ///< 1, EEPROM
  kBaudRate = 4,             ///< 1, EEPROM, bps = 2 Mbps / (value + 1)
  kReturnDelayTime = 5,      ///< 1, EEPROM, 2 us per unit, default 250 (500 us)
  kCwAngleLimit = 6,         ///< 2
  kCcwAngleLimit = 8,        ///< 2
  kStatusReturnLevel = 16,   ///< 1, EEPROM, 0 PING only, 1 + READ, 2 all (default)
  kTorqueEnable = 24,        ///< 1, RAM, 0 at power-up
  kGoalPosition = 30,        ///< 2
  kMovingSpeed = 32,         ///< 2
  kTorqueLimit = 34,         ///< 2
  kPresentPosition = 36,     ///< 2
  kPresentSpeed = 38,        ///< 2
  kPresentLoad = 40,         ///< 2, bit 10 direction, bits 0..9 0.1 % of max torque
  kPresentVoltage = 42,      ///< 1, 0.1 V
  kPresentTemperature = 43,  ///< 1, deg C
};

/// Protocol 1.0 checksum of `n` bytes starting at the ID byte (ID, LEN, INSTR/ERR, params).
uint8_t checksum(const uint8_t* from_id, size_t n);

/// Writes one instruction packet (header, ID, LEN, instruction, params, checksum) into out[0..cap)
/// and returns its size, or 0 if it does not fit in `cap` or n_params > kMaxParams.
size_t encode_instruction(uint8_t id, uint8_t instruction, const uint8_t* params, size_t n_params,
                          uint8_t* out, size_t cap);
/// The same layout for a status packet (the servo's side; for tests and the tools).
size_t encode_status(uint8_t id, uint8_t error, const uint8_t* params, size_t n_params,
                     uint8_t* out, size_t cap);

size_t encode_ping(uint8_t id, uint8_t* out, size_t cap);
size_t encode_read(uint8_t id, uint8_t address, uint8_t length, uint8_t* out, size_t cap);
size_t encode_write(uint8_t id, uint8_t address, const uint8_t* data, size_t n, uint8_t* out,
                    size_t cap);
/// SYNC_WRITE to the broadcast id: `count` servos, each `ids[i]` followed by its `length` bytes
/// data[i * length .. (i + 1) * length). 0 if it does not fit or LEN would exceed kMaxLen.
size_t encode_sync_write(uint8_t address, uint8_t length, const uint8_t* ids, const uint8_t* data,
                         size_t count, uint8_t* out, size_t cap);

/// Bytes on the wire of a packet with `n_params` parameters.
constexpr size_t packet_size(size_t n_params) {
  return n_params + kOverhead;
}

}  // namespace bluefoot::ax12
