// OdroidCrossing over memq:// (the same messages as over udpm, without a network): what one side
// sends arrives on the other with its bytes, arrival times and the exact trunk pose, and both
// sides count what the lockstep waits for.
#include "sil/odroid_crossing.h"

#include <gtest/gtest.h>

#include <cstring>

namespace bluefoot::upper {
namespace {

void handle_all(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

struct Ends {
  lcm::LCM net{"memq://"};
  int64_t now_ns = 0;
  sim::UartLine sim_line{sim::LineConfig{}}, node_line{sim::LineConfig{}};
  SimSerialPort sim_port{sim_line, &now_ns}, node_port{node_line, &now_ns};
  OdroidCrossing simulator{net, true, sim_port}, node{net, false, node_port};
};

TEST(OdroidCrossing, UrgBytesCrossBothWaysWithTheirArrivalTimes) {
  Ends e;
  std::vector<std::pair<std::string, int64_t>> notes;
  e.simulator.set_note([&](const std::string& ch, int64_t n) { notes.emplace_back(ch, n); });
  // The URG's reply on its way to the ODROID (what SimSerialPort::arrive() takes in one process).
  e.simulator.send_urg({{'M', 2000000}, {'D', 2000100}, {'\n', 5000000}}, 1000);
  e.simulator.send_urg({}, 2000);  // nothing sent: no message
  handle_all(e.net);
  ASSERT_EQ(e.node.received(),
            (ChannelCounts{{kUrgToOdroidChannel, 1}, {kCameraExposureChannel, 0}}));
  ASSERT_EQ(notes, (ChannelCounts{{kUrgToOdroidChannel, 1}}));
  e.node_port.open();
  uint8_t buf[8];
  e.now_ns = 2000100;  // the third byte has not arrived yet
  ASSERT_EQ(e.node_port.read(buf, sizeof buf, 0), 2);
  EXPECT_EQ(std::memcmp(buf, "MD", 2), 0);
  e.now_ns = 5000000;
  ASSERT_EQ(e.node_port.read(buf, sizeof buf, 0), 1);
  EXPECT_EQ(buf[0], '\n');
  // The driver's command goes the other way, all of it, with its line times.
  e.node_port.write(reinterpret_cast<const uint8_t*>("GD"), 2, 0);
  const std::vector<sim::LineByte> sent = e.node_port.outbound();
  ASSERT_EQ(sent.size(), 2u);
  e.node.send_commands(5000);
  EXPECT_TRUE(e.node_port.outbound().empty());
  EXPECT_EQ(e.node.published(), (ChannelCounts{{kOdroidToUrgChannel, 1}}));
  handle_all(e.net);
  ASSERT_EQ(e.simulator.received(), (ChannelCounts{{kOdroidToUrgChannel, 1}}));
  ASSERT_EQ(e.sim_port.outbound().size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(e.sim_port.outbound()[i].value, sent[i].value);
    EXPECT_EQ(e.sim_port.outbound()[i].arrival_ns, sent[i].arrival_ns);
  }
}

TEST(OdroidCrossing, AnExposureCarriesTheTrunkPoseBitForBit) {
  Ends e;
  Eigen::Isometry3d T;
  EXPECT_FALSE(e.node.exposure(&T));  // none yet: the node's own (unstepped) world stands in
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  T_WB.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, -0.2, 1.0).normalized()).toRotationMatrix();
  T_WB.translation() = Eigen::Vector3d(0.123456789012345, -1.0 / 3.0, 0.1717);
  e.simulator.send_exposure(20000, T_WB);
  handle_all(e.net);
  ASSERT_TRUE(e.node.exposure(&T));
  // Not approximately: the node renders from it and must render the in-process frame.
  EXPECT_EQ(std::memcmp(T.matrix().data(), T_WB.matrix().data(), sizeof(double) * 16), 0);
  EXPECT_EQ(e.node.received(),
            (ChannelCounts{{kUrgToOdroidChannel, 0}, {kCameraExposureChannel, 1}}));
  EXPECT_EQ(e.simulator.published(),
            (ChannelCounts{{kUrgToOdroidChannel, 0}, {kCameraExposureChannel, 1}}));
}

}  // namespace
}  // namespace bluefoot::upper
