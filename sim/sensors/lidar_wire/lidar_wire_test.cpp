// The emulators against the byte facts of the SCIP 2.0 and XV-11 documents (docs/upper_brain.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lidar_wire/scip_encoder.h"
#include "lidar_wire/urg_emulator.h"
#include "lidar_wire/xv11_emulator.h"

namespace bluefoot::lidar_wire {
namespace {

std::string drain(UrgEmulator& e) {
  std::string s;
  uint8_t b[256];
  size_t n;
  while ((n = e.transmit(b, sizeof b)) > 0) {
    s.append(reinterpret_cast<char*>(b), n);
  }
  return s;
}

void send(UrgEmulator& e, const std::string& s) {
  e.receive(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

TEST(ScipEncoder, ChecksumsOfTheDocumentedStatusLines) {
  EXPECT_EQ(scip_checksum("00"), 'P');
  EXPECT_EQ(scip_checksum("99"), 'b');
  EXPECT_EQ(scip_checksum("0E"), 'e');
}

TEST(ScipEncoder, ThreeCharacterEncoding) {
  // 5432 mm = 1*4096 + 20*64 + 56 -> '1', 'D', 'h'.
  EXPECT_EQ(scip_encode(5432, 3), "1Dh");
  EXPECT_EQ(scip_encode(0, 3), "000");
  EXPECT_EQ(scip_encode(262143, 3), "ooo");
}

TEST(ScipEncoder, DataBlockLinesAreAtMost64CharsPlusSum) {
  std::vector<uint32_t> v(682, 1000);
  const std::string b = scip_data_block(v.data(), v.size());
  // 2046 characters: 31 full lines and one of 62, each + sum + LF.
  EXPECT_EQ(b.size(), 2046u + 32u * 2u);
  EXPECT_EQ(b.find('\n'), 65u);
}

TEST(UrgEmulator, Scip11UntilSwitchedThenScip20) {
  UrgEmulator e;
  send(e, "BM\n");
  EXPECT_EQ(drain(e), "BM\nE\n\n");
  send(e, "SCIP2.0\n");
  EXPECT_EQ(drain(e), "SCIP2.0\n0\n\n");
  send(e, "SCIP2.0\n");
  EXPECT_EQ(drain(e), "SCIP2.0\n0Ee\n\n");
  send(e, "BM\n");
  EXPECT_EQ(drain(e), "BM\n00P\n\n");
  EXPECT_TRUE(e.laser_on());
}

TEST(UrgEmulator, MdStreamsScansWithRemainingCount) {
  UrgEmulator e(UrgGeometry{}, false);
  send(e, "MD0044072501002\n");
  EXPECT_EQ(drain(e), "MD0044072501002\n00P\n\n");
  std::vector<float> r(682, 1.0f);
  e.sweep(r.data(), r.size(), 0x123456);
  const std::string s1 = drain(e);
  EXPECT_EQ(s1.substr(0, 20), "MD0044072501001\n99b\n");
  const std::string ts = scip_encode(0x123456, 4);
  EXPECT_EQ(s1.substr(20, 6), ts + scip_checksum(ts) + "\n");
  EXPECT_EQ(s1.size(), 26u + 2046u + 64u + 1u);
  e.sweep(r.data(), r.size(), 0x123456 + 100);
  EXPECT_EQ(drain(e).substr(0, 16), "MD0044072501000\n");
  e.sweep(r.data(), r.size(), 0x123456 + 200);
  EXPECT_EQ(drain(e), "");  // count reached
}

TEST(UrgEmulator, RejectsBadParametersAndGdWithoutLaser) {
  UrgEmulator e(UrgGeometry{}, false);
  send(e, "MD0044099901000\n");
  EXPECT_EQ(drain(e), "MD0044099901000\n02R\n\n");
  send(e, "GD0044072501\n");
  EXPECT_EQ(drain(e), "GD0044072501\n10Q\n\n");
  send(e, "XX\n");
  EXPECT_EQ(drain(e), "XX\n0Ee\n\n");
}

TEST(UrgEmulator, ClusterTakesNearestValidRange) {
  UrgEmulator e(UrgGeometry{}, false);
  send(e, "BM\n");
  drain(e);
  send(e, "GD0044004703\n");  // steps 44..47 in clusters of 3 -> 2 values
  std::vector<float> r(682, 0.0f);
  r[0] = 2.0f;
  r[1] = 1.5f;
  r[2] = 0.0f;  // no echo
  r[3] = 0.0f;
  e.sweep(r.data(), r.size(), 7);
  const std::string s = drain(e);
  const std::string data = scip_encode(1500, 3) + scip_encode(1, 3);
  EXPECT_NE(s.find(data + scip_checksum(data) + "\n\n"), std::string::npos) << s;
}

TEST(Xv11, ChecksumAndLayout) {
  Xv11Reading r[4];
  r[0].distance_mm = 1234;
  r[0].strength = 300;
  r[1].invalid = true;
  r[1].error_code = 0x21;
  r[2].distance_mm = 16383;
  r[2].weak = true;
  const auto p = xv11_packet(0xA5, 300.0, r);
  EXPECT_EQ(p[0], 0xFA);
  EXPECT_EQ(p[1], 0xA5);
  EXPECT_EQ(p[2] | p[3] << 8, 300 * 64);
  EXPECT_EQ(p[4] | (p[5] & 0x3F) << 8, 1234);
  EXPECT_EQ(p[9], 0x80);
  EXPECT_EQ(p[8], 0x21);
  EXPECT_EQ(p[13], 0x3F | 0x40);
  EXPECT_EQ(p[20] | p[21] << 8, xv11_checksum(p.data()));
  // Hand computation of the fold for an all-zero packet but the start byte: 0xFA -> 0xFA << 9.
  uint8_t z[20] = {0xFA};
  EXPECT_EQ(xv11_checksum(z), ((0xFAu << 9) & 0x7FFFu) + ((0xFAu << 9) >> 15));
}

}  // namespace
}  // namespace bluefoot::lidar_wire
