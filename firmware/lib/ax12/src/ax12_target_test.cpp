// On-target test of the AX-12 library (host, Cortex-M4F and Cortex-R4F under QEMU): the e-Manual
// packets, the reply checks, and a bus scheduler run against an in-test responder (fixed
// buffers), each count reported and compared with the host run.
#include "bluefoot/ax12/bus_scheduler.h"
#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"
#include "bluefoot/target_test/target_test.h"

using namespace bluefoot::ax12;  // NOLINT: test program

namespace {

bool same(const uint8_t* a, const uint8_t* b, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) {
      return false;
    }
  }
  return true;
}

void manual_packets() {
  uint8_t out[32];
  const uint8_t ping[] = {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB};
  BF_EXPECT(encode_ping(1, out, sizeof out) == sizeof ping && same(out, ping, sizeof ping));
  const uint8_t read[] = {0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC};
  BF_EXPECT(encode_read(1, 0x2B, 1, out, sizeof out) == sizeof read && same(out, read, 8));
  const uint8_t data[] = {0x64, 0xAA};
  const uint8_t write[] = {0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC};
  BF_EXPECT(encode_write(1, 0x0C, data, 2, out, sizeof out) == 9 && same(out, write, 9));
  const uint8_t ids[] = {0, 1};
  const uint8_t sd[] = {0x10, 0x00, 0x50, 0x01, 0x20, 0x02, 0x60, 0x03};
  const uint8_t sync[] = {0xFF, 0xFF, 0xFE, 0x0E, 0x83, 0x1E, 0x04, 0x00, 0x10,
                          0x00, 0x50, 0x01, 0x01, 0x20, 0x02, 0x60, 0x03, 0x67};
  BF_EXPECT(encode_sync_write(0x1E, 4, ids, sd, 2, out, sizeof out) == 18 && same(out, sync, 18));
  const uint8_t status[] = {0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB};
  Packet p{};
  BF_EXPECT(parse_packet(status, sizeof status, &p) == ParseError::kOk);
  BF_EXPECT(classify(p) == PacketKind::kStatus && p.n_params == 1 && p.params[0] == 0x20);
  const Reply r = check_reply(status, sizeof status, 1, 1);
  BF_EXPECT(r.status == ReplyStatus::kOk && r.consumed == sizeof status);
  uint8_t bad[sizeof status];
  for (size_t i = 0; i < sizeof status; ++i) {
    bad[i] = status[i];
  }
  bad[6] ^= 1;
  BF_EXPECT(check_reply(bad, sizeof bad, 1, 1).status == ReplyStatus::kBadChecksum);
}

// Answers every READ of the scheduler at once (position 300 + 10 k; servo 5 silent) and accepts
// every WRITE with an empty status: 1 s of 100 us steps.
void scheduler_run() {
  BusScheduler bus(ax12_default_bus_model(), bluefoot::bluefoot_default_model().servo);
  bus.set_torque(true);
  for (int k = 0; k < kMaxServos; ++k) {
    bus.set_goal_rad(k, 0.01f * static_cast<float>(k));
  }
  uint8_t tx[BusScheduler::kMaxTxBytes];
  uint8_t rx[32];
  size_t rx_len = 0;
  for (uint32_t t = 0; t < 1000000U; t += 100U) {
    const size_t n = bus.step(t, rx, rx_len, tx, sizeof tx);
    rx_len = 0;
    // The last packet of what was sent is the request (SYNC_WRITE and broadcasts come first).
    size_t at = 0;
    while (at + 4 <= n) {
      const size_t size = tx[at + 3] + 4u;
      Packet p{};
      if (at + size <= n && parse_packet(tx + at, size, &p) == ParseError::kOk &&
          p.id != kBroadcastId && p.id != 6) {
        if (p.code == static_cast<uint8_t>(Instruction::kRead)) {
          uint8_t params[8] = {};
          const int k = p.id - 1;
          params[0] = static_cast<uint8_t>((300 + 10 * k) & 0xFF);
          params[1] = static_cast<uint8_t>((300 + 10 * k) >> 8);
          params[6] = 120;
          rx_len = encode_status(p.id, 0, params, p.params[1], rx, sizeof rx);
        } else if (p.code == static_cast<uint8_t>(Instruction::kWrite)) {
          rx_len = encode_status(p.id, 0, nullptr, 0, rx, sizeof rx);
        }
      }
      at += size;
    }
  }
  BF_EXPECT(bus.lost_mask() == (1u << 5));
  BF_EXPECT(bus.servo(0).position == 300 && bus.servo(15).position == 450);
  BF_EXPECT(bus.counters().full_cycles > 100U);
  bluefoot::target_test::report_int("full_cycles",
                                    static_cast<int32_t>(bus.counters().full_cycles));
  bluefoot::target_test::report_int("sync_writes",
                                    static_cast<int32_t>(bus.counters().sync_writes));
  bluefoot::target_test::report_int("goal_15", bus.goal_position(15));
  bluefoot::target_test::report_value("q_15", bus.servo(15).position_rad);
  bluefoot::target_test::report_int("no_reply_5",
                                    static_cast<int32_t>(bus.servo(5).counters.no_reply));
}

}  // namespace

void bluefoot_target_test_run() {
  manual_packets();
  scheduler_run();
}
