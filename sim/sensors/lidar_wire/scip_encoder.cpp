#include "lidar_wire/scip_encoder.h"

#include <algorithm>

namespace bluefoot::lidar_wire {

char scip_checksum(const std::string& line) {
  unsigned sum = 0;
  for (char c : line) {
    sum += static_cast<unsigned char>(c);
  }
  return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

std::string scip_encode(uint32_t value, int chars) {
  std::string s(static_cast<size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    s[static_cast<size_t>(i)] = static_cast<char>((value & 0x3Fu) + 0x30u);
    value >>= 6;
  }
  return s;
}

std::string scip_line_with_sum(const std::string& line) {
  return line + scip_checksum(line) + '\n';
}

std::string scip_data_block(const uint32_t* values, size_t n) {
  std::string data;
  data.reserve(n * 3);
  for (size_t i = 0; i < n; ++i) {
    data += scip_encode(values[i], 3);
  }
  std::string out;
  for (size_t at = 0; at < data.size(); at += 64) {
    out += scip_line_with_sum(data.substr(at, std::min<size_t>(64, data.size() - at)));
  }
  return out;
}

}  // namespace bluefoot::lidar_wire
