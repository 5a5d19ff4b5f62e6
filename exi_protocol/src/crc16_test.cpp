#include "bluefoot/exi/crc16.h"

#include <gtest/gtest.h>

namespace bluefoot::exi {
namespace {

TEST(Crc16, CheckValueOfCatalogue) {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16_ccitt_false(text, sizeof text), kCrcCheckValue);
  EXPECT_EQ(kCrcCheckValue, 0x29B1);
}

TEST(Crc16, EmptyInputIsInit) {
  EXPECT_EQ(crc16_ccitt_false(nullptr, 0), 0xFFFF);
}

TEST(Crc16, ContinuesAcrossChunks) {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  const uint16_t first = crc16_ccitt_false(text, 4);
  EXPECT_EQ(crc16_ccitt_false(text + 4, 5, first), kCrcCheckValue);
}

}  // namespace
}  // namespace bluefoot::exi
