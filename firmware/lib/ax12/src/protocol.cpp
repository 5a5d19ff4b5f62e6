#include "bluefoot/ax12/protocol.h"

namespace bluefoot::ax12 {

bool instruction_known(uint8_t code) {
  return instruction_name(code) != nullptr;
}

const char* instruction_name(uint8_t code) {
  switch (static_cast<Instruction>(code)) {
    case Instruction::kPing:
      return "PING";
    case Instruction::kRead:
      return "READ";
    case Instruction::kWrite:
      return "WRITE";
    case Instruction::kRegWrite:
      return "REG_WRITE";
    case Instruction::kAction:
      return "ACTION";
    case Instruction::kReset:
      return "RESET";
    case Instruction::kSyncWrite:
      return "SYNC_WRITE";
  }
  return nullptr;
}

const char* error_bit_name(int bit) {
  static const char* const kNames[7] = {"input_voltage", "angle_limit", "overheating", "range",
                                        "checksum",      "overload",    "instruction"};
  return bit >= 0 && bit < 7 ? kNames[bit] : nullptr;
}

uint8_t checksum(const uint8_t* from_id, size_t n) {
  unsigned sum = 0;
  for (size_t i = 0; i < n; ++i) {
    sum += from_id[i];
  }
  return static_cast<uint8_t>(~sum & 0xFFu);
}

size_t encode_instruction(uint8_t id, uint8_t instruction, const uint8_t* params, size_t n_params,
                          uint8_t* out, size_t cap) {
  const size_t size = packet_size(n_params);
  if (n_params > kMaxParams || size > cap || (n_params > 0 && params == nullptr)) {
    return 0;
  }
  out[0] = kHeader;
  out[1] = kHeader;
  out[2] = id;
  out[3] = static_cast<uint8_t>(n_params + 2);
  out[4] = instruction;
  for (size_t i = 0; i < n_params; ++i) {
    out[5 + i] = params[i];
  }
  out[size - 1] = checksum(out + 2, size - 3);
  return size;
}

size_t encode_status(uint8_t id, uint8_t error, const uint8_t* params, size_t n_params,
                     uint8_t* out, size_t cap) {
  return encode_instruction(id, error, params, n_params, out, cap);
}

size_t encode_ping(uint8_t id, uint8_t* out, size_t cap) {
  return encode_instruction(id, static_cast<uint8_t>(Instruction::kPing), nullptr, 0, out, cap);
}

size_t encode_read(uint8_t id, uint8_t address, uint8_t length, uint8_t* out, size_t cap) {
  const uint8_t p[2] = {address, length};
  return encode_instruction(id, static_cast<uint8_t>(Instruction::kRead), p, 2, out, cap);
}

size_t encode_write(uint8_t id, uint8_t address, const uint8_t* data, size_t n, uint8_t* out,
                    size_t cap) {
  // Parameters: address, then the data (assembled in place after the 5 header bytes).
  const size_t size = packet_size(n + 1);
  if (n + 1 > kMaxParams || size > cap || (n > 0 && data == nullptr)) {
    return 0;
  }
  out[5] = address;
  for (size_t i = 0; i < n; ++i) {
    out[6 + i] = data[i];
  }
  return encode_instruction(id, static_cast<uint8_t>(Instruction::kWrite), out + 5, n + 1, out,
                            cap);
}

size_t encode_sync_write(uint8_t address, uint8_t length, const uint8_t* ids, const uint8_t* data,
                         size_t count, uint8_t* out, size_t cap) {
  // Parameters: address, L, then count x (ID, L data bytes); LEN = (L + 1) count + 4.
  const size_t n_params = 2 + count * (1u + length);
  const size_t size = packet_size(n_params);
  if (length == 0 || n_params > kMaxParams || size > cap || (count > 0 && ids == nullptr) ||
      (count > 0 && data == nullptr)) {
    return 0;
  }
  uint8_t* p = out + 5;
  p[0] = address;
  p[1] = length;
  size_t at = 2;
  for (size_t i = 0; i < count; ++i) {
    p[at++] = ids[i];
    for (size_t b = 0; b < length; ++b) {
      p[at++] = data[i * length + b];
    }
  }
  return encode_instruction(kBroadcastId, static_cast<uint8_t>(Instruction::kSyncWrite), p,
                            n_params, out, cap);
}

}  // namespace bluefoot::ax12
