#include <gtest/gtest.h>

#include <time.h>

#include <cmath>

#include "bluefoot/hal/port.h"
#include "bluefoot/ports/host/host_board.h"
#include "bluefoot/ports/host/host_port.h"

namespace bluefoot::ports::host {
namespace {

TEST(HostUart, WriteIsBoundedByTheRingAndReadIsFifo) {
  HostUart u(1000000);
  uint8_t buf[HostUart::kTxRingBytes + 10];
  for (size_t i = 0; i < sizeof(buf); ++i) {
    buf[i] = static_cast<uint8_t>(i);
  }
  EXPECT_EQ(u.write(buf, sizeof(buf)), HostUart::kTxRingBytes);
  EXPECT_FALSE(u.tx_complete());
  uint8_t b = 0;
  ASSERT_TRUE(u.pop_tx(b));
  EXPECT_EQ(b, 0);
  ASSERT_TRUE(u.push_rx(7));
  ASSERT_TRUE(u.push_rx(8));
  uint8_t out[4] = {};
  EXPECT_EQ(u.available(), 2u);
  EXPECT_EQ(u.read(out, 4), 2u);
  EXPECT_EQ(out[0], 7);
  EXPECT_EQ(out[1], 8);
  EXPECT_EQ(u.write(nullptr, 3), 0u);
}

TEST(HostUart, FullReceiveRingCountsOverruns) {
  HostUart u(57600);
  for (size_t i = 0; i < HostUart::kRxRingBytes; ++i) {
    ASSERT_TRUE(u.push_rx(1));
  }
  EXPECT_FALSE(u.push_rx(2));
  EXPECT_FALSE(u.push_rx(3));
  EXPECT_EQ(u.rx_overruns(), 2u);
}

TEST(HostUart, TxCompleteWaitsForTheLine) {
  HostUart u(1000000);
  EXPECT_TRUE(u.tx_complete());
  const uint8_t x = 0x55;
  u.write(&x, 1);
  uint8_t b;
  u.pop_tx(b);
  u.set_line_busy(true);
  EXPECT_FALSE(u.tx_complete());
  u.set_line_busy(false);
  EXPECT_TRUE(u.tx_complete());
}

TEST(HostGpio, TheWatchedPinLogsItsChangesWithTheBoardClock) {
  HostBoard board;
  const auto dir = hal::DigitalOut::kServoBusTxEnable;
  board.gpio.write(dir, true);  // not watched yet: not logged
  board.gpio.watch(dir);
  board.clock.set_now_us(100);
  board.gpio.write(dir, false);
  board.gpio.write(dir, true);                          // same instant: merged, the last level wins
  board.gpio.write(hal::DigitalOut::kStatusLed, true);  // another pin: not logged
  board.clock.set_now_us(200);
  board.gpio.write(dir, true);  // no change
  board.gpio.write_at(dir, false, 250500);
  OutputEdge e{};
  ASSERT_TRUE(board.gpio.pop_edge(e));
  EXPECT_EQ(e.t_ns, 100000u);
  EXPECT_TRUE(e.value);
  ASSERT_TRUE(board.gpio.pop_edge(e));
  EXPECT_EQ(e.t_ns, 250500u);
  EXPECT_FALSE(e.value);
  EXPECT_FALSE(board.gpio.pop_edge(e));
  // A full log drops the oldest change and counts it.
  for (uint64_t i = 0; i < HostGpio::kEdgeLogSize + 3; ++i) {
    board.gpio.write_at(dir, i % 2 == 0, 1000000 + i);
  }
  EXPECT_EQ(board.gpio.edges_lost(), 3u);
  ASSERT_TRUE(board.gpio.pop_edge(e));
  EXPECT_EQ(e.t_ns, 1000003u);
}

TEST(HostUart, HalfDuplexDrivesThePinFromTheWriteToTheLastStopBit) {
  HostBoard board;
  const auto dir = hal::DigitalOut::kServoBusTxEnable;
  HostUart& u = board.uart_at(hal::UartId::kServoBus);
  u.set_half_duplex(&board.gpio, dir);
  board.gpio.watch(dir);
  board.clock.set_now_us(40);
  const uint8_t req[3] = {1, 2, 3};
  ASSERT_EQ(u.write(req, 3), 3u);
  EXPECT_TRUE(board.gpio.output_state(dir));
  uint8_t b = 0;
  ASSERT_TRUE(u.pop_tx(b));
  u.line_idle_at(50000);  // the ring still holds bytes: no turn-around
  EXPECT_TRUE(board.gpio.output_state(dir));
  ASSERT_TRUE(u.pop_tx(b));
  ASSERT_TRUE(u.pop_tx(b));
  EXPECT_FALSE(u.tx_complete());  // the turn-around has not happened yet
  u.line_idle_at(70000);
  EXPECT_FALSE(board.gpio.output_state(dir));
  EXPECT_TRUE(u.tx_complete());
  OutputEdge e{};
  ASSERT_TRUE(board.gpio.pop_edge(e));
  EXPECT_EQ(e.t_ns, 40000u);
  ASSERT_TRUE(board.gpio.pop_edge(e));
  EXPECT_EQ(e.t_ns, 70000u);
  EXPECT_FALSE(e.value);
}

TEST(HostBoard, HalBundleHasOnlyEnabledUarts) {
  HostBoard board;
  board.enable_uart(hal::UartId::kMotionBrain, 223400);
  hal::Hal h = board.hal();
  EXPECT_EQ(h.uart_for(hal::UartId::kServoBus), nullptr);
  ASSERT_NE(h.uart_for(hal::UartId::kMotionBrain), nullptr);
  EXPECT_EQ(h.uart_for(hal::UartId::kMotionBrain)->baud(), 223400u);
  board.clock.set_now_us(1234);
  EXPECT_EQ(h.clock->now_us(), 1234u);
  h.gpio->write(hal::DigitalOut::kStatusLed, true);
  h.gpio->write(hal::DigitalOut::kStatusLed, false);
  EXPECT_EQ(board.gpio.toggles(hal::DigitalOut::kStatusLed), 2u);
  board.gpio.set_input(hal::DigitalIn::kFootContact3, true);
  EXPECT_TRUE(h.gpio->read(hal::DigitalIn::kFootContact3));
  EXPECT_FALSE(h.gpio->read(hal::DigitalIn::kFootContact1));
}

// The host port's preconditions fire (host check: message, abort), as the chips' do.
TEST(HostBoardDeathTest, PreconditionsFailTheirChecks) {
  HostBoard board;
  EXPECT_DEATH(board.enable_uart(hal::UartId::kCount, 9600U), "BF_CHECK failed: .*uart.size");
  EXPECT_DEATH(board.gpio.write(static_cast<hal::DigitalOut>(99), true), "BF_CHECK failed: .*kOut");
  EXPECT_DEATH(board.adc.set_pin_volts(static_cast<hal::AnalogIn>(7), 1.0f),
               "BF_CHECK failed: .*volts_.size");
}

// The port contract on the host: every Table 2 UART at its rate, and a control-period wait that
// follows the monotonic clock and counts the periods a long step overran.
TEST(HostPort, InitGivesEveryUartAndWaitCountsMissedPeriods) {
  set_port_period_us(2000U);
  const hal::Hal& h = port::port_init();
  for (int i = 0; i < static_cast<int>(hal::UartId::kCount); ++i) {
    ASSERT_NE(h.uart[i], nullptr) << i;
  }
  EXPECT_EQ(h.uart_for(hal::UartId::kServoBus)->baud(), 1000000U);
  EXPECT_EQ(port::port_wait_period(), 0U);  // nothing ran: the first period begins on time
  const uint64_t t0 = h.clock->now_us();
  const timespec step{0, 9000000L};  // a 9 ms step in a 2 ms period
  nanosleep(&step, nullptr);
  EXPECT_GE(port::port_wait_period(), 3U);
  EXPECT_GE(h.clock->now_us(), t0 + 9000U);
  EXPECT_FALSE(port_board().safe_state.active());
}

TEST(HostAdc, NeverReturnsNan) {
  HostAdc adc;
  adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet, std::nanf(""));
  EXPECT_EQ(adc.read_pin_volts(hal::AnalogIn::kBatteryMotorNet), 0.0f);
  adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet, 2.5f);
  EXPECT_EQ(adc.read_pin_volts(hal::AnalogIn::kBatteryMotorNet), 2.5f);
}

TEST(HostImu, ReadReturnsEachSampleOnce) {
  HostImu imu;
  hal::ImuSample s{};
  EXPECT_FALSE(imu.read_sample(s));
  hal::ImuSample in{};
  in.stamp_us = 5;
  in.valid = true;
  imu.set_sample(in);
  ASSERT_TRUE(imu.read_sample(s));
  EXPECT_EQ(s.stamp_us, 5u);
  EXPECT_FALSE(imu.read_sample(s));
}

TEST(HostSafeState, KeepsTheFirstReason) {
  HostSafeState ss;
  EXPECT_FALSE(ss.active());
  ss.enter(hal::PanicReason::kLowBattery);
  ss.enter(hal::PanicReason::kWatchdog);
  EXPECT_TRUE(ss.active());
  EXPECT_EQ(ss.reason(), hal::PanicReason::kLowBattery);
}

}  // namespace
}  // namespace bluefoot::ports::host
