#include "harness/hal_demo_setup.h"

#include <gtest/gtest.h>

namespace bluefoot::sim {
namespace {

nlohmann::json run_demo(const HalDemoOptions& opt, int64_t ticks) {
  lcm::LCM lcm("memq://");
  SilHarness h(lcm);
  HalDemo demo(h, opt, true, true);
  for (int64_t k = 0; k < ticks; ++k) {
    h.step();
  }
  return demo.metrics();
}

HalDemoOptions clean() {
  HalDemoOptions o;
  o.tm4c_to_rm48.baud_bps = o.rm48_to_tm4c.baud_bps = 223400;
  return o;
}

TEST(HalDemo, CleanLinkDeliversEveryPacketWithItsContent) {
  const nlohmann::json j = run_demo(clean(), 2000);
  for (const char* side : {"tm4c", "rm48"}) {
    EXPECT_EQ(j[side]["steps"], 200) << side;
    EXPECT_EQ(j[side]["frames_sent"], 200) << side;
    // The last packet is still on the line when the run ends.
    EXPECT_EQ(j[side]["exi"]["delivered"], 199) << side;
    EXPECT_EQ(j[side]["content_errors"], 0) << side;
    EXPECT_EQ(j[side]["exi"]["bad_crc"], 0) << side;
    EXPECT_EQ(j[side]["exi"]["seq_gaps"], 0) << side;
    EXPECT_EQ(j[side]["led_toggles"], 200) << side;
  }
  // The RM48 side saw the battery the simulator put on the TM4C's ADC (12.3 V at 1.99 s) and the
  // foot pattern (leg 4 lifted in 1.75-2.0 s).
  EXPECT_EQ(j["rm48"]["last_battery_dV"], 123);
  EXPECT_EQ(j["rm48"]["last_contacts"], 0x7);
}

TEST(HalDemo, LinkFaultsShowUpInTheExiCounters) {
  HalDemoOptions o = clean();
  o.tm4c_to_rm48.faults.bit_error_rate = 2e-4;
  o.tm4c_to_rm48.faults.drop_probability = 1e-3;
  o.tm4c_to_rm48.faults.cut_start_ns = 500000000;  // 0.5 .. 0.6 s: about 10 packets
  o.tm4c_to_rm48.faults.cut_end_ns = 600000000;
  const nlohmann::json j = run_demo(o, 2000);
  const nlohmann::json& rx = j["rm48"]["exi"];
  const nlohmann::json& line = j["links"]["UART_TM4C_TO_RM48"];
  EXPECT_GT(line["bits_flipped"].get<int>(), 0);
  EXPECT_GE(line["bytes_cut"].get<int>(), 500);  // 0.1 s at 22 340 bytes/s, of which half used
  EXPECT_GT(rx["bad_crc"].get<int>() + rx["bad_header_crc"].get<int>(), 0);
  EXPECT_GE(rx["seq_gaps"].get<int>(), 10);
  EXPECT_LT(j["rm48"]["exi"]["delivered"].get<int>(), 199);
  EXPECT_EQ(j["rm48"]["content_errors"], 0);  // a damaged packet is never delivered
  // The other direction is clean.
  EXPECT_EQ(j["tm4c"]["exi"]["delivered"], 199);
  // Seeded: the same run gives the same counters, another seed others.
  EXPECT_EQ(run_demo(o, 2000), j);
  o.seed = 2;
  EXPECT_NE(run_demo(o, 2000)["rm48"]["exi"], rx);
}

}  // namespace
}  // namespace bluefoot::sim
