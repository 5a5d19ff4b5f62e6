// The board signals of a remote processor cross as lcmt_board_io and arrive as they were written.
#include "harness/board_io.h"

#include <gtest/gtest.h>

namespace bluefoot::sim {
namespace {

using hal::AnalogIn;
using hal::DigitalIn;
using hal::DigitalOut;
using ports::host::HostBoard;
using ports::host::OutputEdge;

TEST(BoardIo, InputsReachTheNodeBoardBitForBit) {
  HostBoard proxy, board;
  proxy.gpio.set_input(DigitalIn::kFootContact2, true);
  proxy.gpio.set_input(DigitalIn::kPowerFault, true);
  proxy.adc.set_pin_volts(AnalogIn::kBatteryComputeNet, 2.9123457f);
  proxy.adc.set_pin_volts(AnalogIn::kBatteryMotorNet, 3.1f);
  hal::ImuSample s{};
  s.stamp_us = 123456789;
  s.gyro_radps[1] = -0.25f;
  s.accel1_mps2[2] = 9.80665f;
  s.accel2_mps2[0] = 1e-7f;
  s.mag_T[2] = 4.5e-5f;
  s.valid = true;
  proxy.imu.set_sample(s);
  const bluefoot::lcmt_board_io io = capture_board_inputs("rm48", proxy, 7000);
  EXPECT_EQ(io.processor, "rm48");
  EXPECT_TRUE(io.imu_fresh);
  apply_board_inputs(io, board);
  for (int i = 0; i < static_cast<int>(DigitalIn::kCount); ++i) {
    EXPECT_EQ(board.gpio.read(static_cast<DigitalIn>(i)),
              proxy.gpio.read(static_cast<DigitalIn>(i)))
        << i;
  }
  EXPECT_EQ(board.adc.read_pin_volts(AnalogIn::kBatteryComputeNet), 2.9123457f);
  EXPECT_EQ(board.adc.read_pin_volts(AnalogIn::kBatteryMotorNet), 3.1f);
  hal::ImuSample got{};
  ASSERT_TRUE(board.imu.read_sample(got));
  EXPECT_EQ(got.stamp_us, s.stamp_us);
  EXPECT_EQ(got.gyro_radps[1], s.gyro_radps[1]);
  EXPECT_EQ(got.accel1_mps2[2], s.accel1_mps2[2]);
  EXPECT_EQ(got.accel2_mps2[0], s.accel2_mps2[0]);
  EXPECT_EQ(got.mag_T[2], s.mag_T[2]);
  EXPECT_TRUE(got.valid);
  // The proxy's sample was taken: the next step carries none, and the board keeps no stale one.
  const bluefoot::lcmt_board_io next = capture_board_inputs("rm48", proxy, 8000);
  EXPECT_FALSE(next.imu_fresh);
  apply_board_inputs(next, board);
  EXPECT_FALSE(board.imu.read_sample(got));
}

TEST(BoardIo, OutputsAndTheDirectionPinsChangesReachTheProxyAtTheirTimes) {
  HostBoard board, proxy;
  board.gpio.watch(DigitalOut::kServoBusTxEnable);
  proxy.gpio.watch(DigitalOut::kServoBusTxEnable);
  board.gpio.write_at(DigitalOut::kLegPower3, true, 1'000'000);
  board.gpio.write_at(DigitalOut::kServoBusTxEnable, true, 1'000'000);
  board.gpio.write_at(DigitalOut::kServoBusTxEnable, false, 1'234'567);
  board.gpio.write_at(DigitalOut::kServoBusTxEnable, true, 1'500'000);
  board.safe_state.enter(hal::PanicReason::kWatchdog);
  const bluefoot::lcmt_board_io io = capture_board_outputs("tm4c", board, 1000);
  ASSERT_EQ(io.num_edges, 3);
  apply_board_outputs(io, proxy);
  for (int i = 0; i < static_cast<int>(DigitalOut::kCount); ++i) {
    EXPECT_EQ(proxy.gpio.output_state(static_cast<DigitalOut>(i)),
              board.gpio.output_state(static_cast<DigitalOut>(i)))
        << i;
  }
  const OutputEdge want[] = {{1'000'000, true}, {1'234'567, false}, {1'500'000, true}};
  for (const OutputEdge& w : want) {
    OutputEdge e{};
    ASSERT_TRUE(proxy.gpio.pop_edge(e));
    EXPECT_EQ(e.t_ns, w.t_ns);
    EXPECT_EQ(e.value, w.value);
  }
  OutputEdge e{};
  EXPECT_FALSE(proxy.gpio.pop_edge(e));
  EXPECT_TRUE(proxy.safe_state.active());
  EXPECT_EQ(proxy.safe_state.reason(), hal::PanicReason::kWatchdog);
  // The node's log was taken: the next answer carries no change twice.
  EXPECT_EQ(capture_board_outputs("tm4c", board, 2000).num_edges, 0);
}

}  // namespace
}  // namespace bluefoot::sim
