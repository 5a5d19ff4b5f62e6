#include "link/rm48_link.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bluefoot::upper {
namespace {

TEST(Rm48Link, StatesRoundTripAndDamageIsCounted) {
  StateSample s;
  s.orientation_rad = {0.01f, -0.02f, 1.5f};
  s.trunk_position_m = {0.3f, -0.1f, 0.12f};
  s.foot_contacts = 0x0B;
  uint8_t buf[256];
  const size_t n = Rm48Link::encode_state(s, 7, buf, sizeof buf);
  ASSERT_GT(n, 0u);
  Rm48Link link;
  std::vector<StateSample> out;
  link.receive(buf, n, 2.5, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].t_s, 2.5);
  EXPECT_EQ(out[0].orientation_rad, s.orientation_rad);
  EXPECT_EQ(out[0].trunk_position_m, s.trunk_position_m);
  EXPECT_EQ(out[0].foot_contacts, 0x0B);
  buf[20] ^= 0x10;
  link.receive(buf, n, 2.6, &out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(link.counters().rejected_frames, 1u);
}

TEST(Rm48Link, NonFiniteCommandsAreNeverSent) {
  Rm48Link link;
  std::vector<uint8_t> bytes;
  UpperCommand c;
  c.forward_velocity_mps = 0.05f;
  EXPECT_TRUE(link.encode(c, &bytes));
  EXPECT_EQ(bytes.size(), 12u + 87u);  // frame overhead + Table 8 payload
  Rm48Peer peer;
  std::vector<UpperCommand> got;
  peer.receive(bytes.data(), bytes.size(), &got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].forward_velocity_mps, 0.05f);
  c.foothold_m[4] = NAN;
  EXPECT_FALSE(link.encode(c, &bytes));
  EXPECT_TRUE(bytes.empty());
  EXPECT_EQ(link.counters().commands_refused, 1u);
}

}  // namespace
}  // namespace bluefoot::upper
