// The half-duplex AX-12 exchange as firmware does it through the HAL: direction pin to transmit,
// the request, wait for tx_complete(), pin to receive, the status packet. The TM4C runs on a fine
// tick here (a few us, as its interrupt-driven driver reacts) so that the pin can be released
// exactly when the last stop bit has left; the servo answers one Return Delay Time (500 us)
// after the request.
#include "run/servo_bus_endpoint.h"

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "harness/sil_harness.h"

namespace bluefoot::sim {
namespace {

// READ of servo 1's Present Temperature and its status packet (docs/hardware_facts.md 1 test
// vectors).
const std::vector<uint8_t> kRead = {0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC};
const std::vector<uint8_t> kStatus = {0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB};

struct Bench {
  /// `uart_turnaround`: the UART drives the pin (HostUart::set_half_duplex), not the application.
  explicit Bench(int64_t tick_us, bool uart_turnaround = false) : harness(lcm, tick_us) {
    tm4c = &harness.add_processor("tm4c", tick_us);
    LineConfig line;
    line.baud_bps = 1000000;
    ends = harness.connect_device("UART_TM4C_TO_SERVOS", "UART_SERVOS_TO_TM4C", *tm4c,
                                  hal::UartId::kServoBus, line);
    ep = std::make_unique<ServoBusEndpoint>(lcm, "UART_TM4C_TO_SERVOS", "UART_SERVOS_TO_TM4C", line,
                                            bluefoot_default_model().servo, tm4c->board.gpio);
    ends.to_device->set_half_duplex_counters(&ep->wire().to_devices());
    if (uart_turnaround) {
      tm4c->board.uart_at(hal::UartId::kServoBus)
          .set_half_duplex(&tm4c->board.gpio, hal::DigitalOut::kServoBusTxEnable);
    }
    ends.from_device->set_gate([this](const LineByte& b) { return ep->reaches_master(b); });
    harness.add_post_step(
        [this](int64_t t_us) { ep->pump(t_us * 1000, (t_us + harness.step_us()) * 1000); });
    h = tm4c->board.hal();
    uart = h.uart_for(hal::UartId::kServoBus);
  }

  /// The application's side of a request: direction pin to transmit, then the datasheet READ.
  /// Returns the bytes the UART accepted.
  size_t send_read() {
    h.gpio->write(hal::DigitalOut::kServoBusTxEnable, true);
    return uart->write(kRead.data(), kRead.size());
  }

  /// Runs the TM4C's application `app` (called every tick with its step count) for `ms`.
  void run(std::function<void(int64_t)> app, int64_t ms) {
    tm4c->step = [this, app] {
      app(tm4c->steps);
      uint8_t buf[32];
      for (size_t n; (n = uart->read(buf, sizeof(buf))) > 0;) {
        rx.insert(rx.end(), buf, buf + n);
      }
    };
    const int64_t ticks = ms * 1000 / harness.step_us();
    for (int64_t i = 0; i < ticks; ++i) {
      harness.step();
    }
  }
  bluefoot::lcmt_link_stats to_servos() const { return ends.to_device->stats(0, 0); }
  bluefoot::lcmt_link_stats to_tm4c() const { return ep->stats(0, 0); }

  lcm::LCM lcm{"memq://"};
  SilHarness harness;
  SimProcessor* tm4c = nullptr;
  SilHarness::DeviceLink ends{};
  std::unique_ptr<ServoBusEndpoint> ep;
  hal::Hal h{};
  hal::Uart* uart = nullptr;
  std::vector<uint8_t> rx;
};

constexpr auto kDir = hal::DigitalOut::kServoBusTxEnable;

TEST(HalfDuplexBus, ACorrectExchangeGetsTheStatusPacket) {
  Bench b(10);
  bool sent = false, released = false;
  int64_t released_at = -1;
  b.run(
      [&](int64_t k) {
        if (!sent) {
          ASSERT_EQ(b.send_read(), kRead.size());
          sent = true;
        } else if (!released && b.uart->tx_complete()) {
          b.h.gpio->write(kDir, false);  // only after the last stop bit
          released = true;
          released_at = k;
        }
      },
      2);
  EXPECT_EQ(released_at, 8);  // 8 bytes x 10 us, seen on the 10 us tick right after
  EXPECT_EQ(b.rx, kStatus);
  EXPECT_EQ(b.ep->bus().counters().packets, 1);
  EXPECT_EQ(b.ep->bus().counters().responses, 1);
  const auto up = b.to_servos();
  const auto down = b.to_tm4c();
  EXPECT_EQ(up.bytes_sent, 8);
  EXPECT_EQ(down.bytes_sent, 7);
  EXPECT_EQ(up.bytes_blocked + up.bytes_truncated + up.collisions, 0);
  EXPECT_EQ(down.bytes_blocked + down.bytes_truncated + down.collisions, 0);
}

TEST(HalfDuplexBus, ReleasingThePinBeforeTheLastByteLosesItAndTheServoStaysSilent) {
  Bench b(10);
  b.run(
      [&](int64_t k) {
        if (k == 0) {
          b.send_read();
        } else if (k == 7) {
          // Seven bytes have left, the checksum is next: tx_complete() is still false.
          EXPECT_FALSE(b.uart->tx_complete());
          b.h.gpio->write(kDir, false);
        }
      },
      2);
  EXPECT_TRUE(b.rx.empty());
  EXPECT_EQ(b.ep->bus().counters().packets, 0);
  EXPECT_EQ(b.ep->bus().counters().responses, 0);
  const auto up = b.to_servos();
  EXPECT_EQ(up.bytes_sent, 8);
  EXPECT_EQ(up.bytes_blocked, 1);
  EXPECT_EQ(up.bytes_truncated, 0);
}

TEST(HalfDuplexBus, ReleasingThePinMidFrameCorruptsTheChecksum) {
  Bench b(5);  // 5 us tick: the pin goes to receive in the middle of the last frame
  b.run(
      [&](int64_t k) {
        if (k == 0) {
          b.send_read();
        } else if (k == 15) {  // 75 us: the checksum frame started at 70 us
          b.h.gpio->write(kDir, false);
        }
      },
      2);
  EXPECT_TRUE(b.rx.empty());
  EXPECT_EQ(b.ep->bus().counters().bad_checksum, 1);  // 0xCC arrived as 0xFC
  EXPECT_EQ(b.ep->bus().counters().responses, 0);
  EXPECT_EQ(b.to_servos().bytes_truncated, 1);
  EXPECT_EQ(b.to_servos().bytes_blocked, 0);
}

TEST(HalfDuplexBus, LeavingThePinInTransmitLosesTheReply) {
  Bench b(10);
  b.run(
      [&](int64_t k) {
        if (k == 0) {
          b.send_read();
        }
      },
      2);
  EXPECT_EQ(b.ep->bus().counters().responses, 1);  // the servo answered ...
  EXPECT_TRUE(b.rx.empty());                       // ... into a disabled receiver
  const auto down = b.to_tm4c();
  EXPECT_EQ(down.bytes_sent, 7);
  EXPECT_EQ(down.bytes_blocked, 7);
  EXPECT_EQ(down.collisions, 0);
}

TEST(HalfDuplexBus, SendingWhileTheServoAnswersCollides) {
  Bench b(10);
  b.run(
      [&](int64_t k) {
        if (k == 0) {
          b.send_read();
        } else if (k == 60) {  // 600 us: the status packet is on the wire from 580 to 650 us
          b.uart->write(kRead.data(), kRead.size());
        }
      },
      3);
  EXPECT_TRUE(b.rx.empty());
  // TM4C bytes at 600..650 us overlap the servo's frames; the servo's last five meet them.
  EXPECT_EQ(b.to_servos().collisions, 5);
  EXPECT_EQ(b.to_tm4c().collisions, 5);
  EXPECT_EQ(b.to_tm4c().bytes_blocked, 2);
  EXPECT_EQ(b.ep->bus().counters().packets, 1);  // the second READ lost its head
}

// A 1 ms application loop that polls tx_complete() turns the bus around up to 1 ms late: a lone
// READ (80 us) is answered at 580 us, before the pin is back in receive at 1 ms.
TEST(HalfDuplexBus, PollingOnAMillisecondTickTurnsAroundTooLateForALoneRead) {
  Bench b(1000);
  b.run(
      [&](int64_t k) {
        if (k == 0) {
          b.send_read();
        } else if (b.uart->tx_complete()) {
          b.h.gpio->write(kDir, false);
        }
      },
      5);
  EXPECT_EQ(b.ep->bus().counters().responses, 1);
  EXPECT_TRUE(b.rx.empty());
  EXPECT_EQ(b.to_tm4c().bytes_blocked, 7);
}

// The UART's own turn-around (as the TM4C driver in its end-of-transmission interrupt) releases the
// pin at the last stop bit whatever the application's tick: the same READ on a 1 ms tick works,
// and the application never touches the pin.
TEST(HalfDuplexBus, TheUartTurningTheBusAroundAnswersALoneReadOnAMillisecondTick) {
  Bench b(1000, true);
  b.run(
      [&](int64_t k) {
        if (k == 0 || k == 3) {
          ASSERT_EQ(b.uart->write(kRead.data(), kRead.size()), kRead.size());
        }
      },
      6);
  EXPECT_EQ(b.ep->bus().counters().responses, 2);
  std::vector<uint8_t> two = kStatus;
  two.insert(two.end(), kStatus.begin(), kStatus.end());
  EXPECT_EQ(b.rx, two);
  EXPECT_EQ(b.tm4c->board.gpio.toggles(kDir), 4u);  // TX, RX at 80 us, TX, RX at 3.08 ms
  EXPECT_FALSE(b.tm4c->board.gpio.output_state(kDir));
  const auto up = b.to_servos();
  const auto down = b.to_tm4c();
  EXPECT_EQ(up.bytes_blocked + up.bytes_truncated + up.collisions, 0);
  EXPECT_EQ(down.bytes_blocked + down.bytes_truncated + down.collisions, 0);
}

}  // namespace
}  // namespace bluefoot::sim
