// Deterministic in-process mutation fuzz of the lower brain's EXI routing path (run under ASan +
// UBSan): `lower_brain_routing_fuzz [inputs] [seed]`. Each input is one to three valid GsToTm4c
// or Rm48ToTm4c frames (random toggles, scripts, joint commands), mutated 0-4 times (bit flips,
// overwrites, insertions, deletions, truncation, a repaired CRC), pushed into a LowerBrainApp on
// the host port in random chunks. Invariants: every delivered frame is accounted for (accepted or
// rejected with a reason), a power switch comes on only in a step that accepted a ground-station
// packet, torque only with leg power, and no goal position leaves the joint limits.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "bluefoot/apps/lower_brain/lower_brain_app.h"
#include "bluefoot/exi/crc16.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/wire.h"
#include "bluefoot/ports/host/host_board.h"
#include "bluefoot/robot_model/servo_units.h"

namespace {

using Bytes = std::vector<uint8_t>;
using namespace bluefoot;  // NOLINT: test program

int g_failures = 0;
void fail(const char* what, uint64_t input) {
  if (g_failures++ < 10) {
    std::fprintf(stderr, "input %llu: %s\n", static_cast<unsigned long long>(input), what);
  }
}

void add_frame(Bytes* b, std::mt19937_64& rng, bool gs) {
  uint8_t buf[exi::kMaxFrame];
  size_t n = 0;
  if (gs) {
    exi::GsToTm4c p{};
    p.status.master_toggles = static_cast<uint8_t>(rng() % 4 == 0 ? rng() : rng() % 4);
    p.status.power_toggles = static_cast<uint8_t>(rng());
    p.script_len = static_cast<uint8_t>(rng() % 3 == 0 ? rng() % 40 : 0);
    for (int i = 0; i < p.script_len; ++i) {
      p.script[i] = static_cast<char>(rng() % 8 == 0 ? rng() : 0x20 + rng() % 95);
    }
    n = exi::encode(p, static_cast<uint8_t>(rng()), buf, sizeof buf);
  } else {
    exi::Rm48ToTm4c p{};
    // The motion brain's state: mostly online (2), sometimes standby, suspended or offline.
    p.status.master_toggles = static_cast<uint8_t>(rng() % 4 == 0 ? rng() % 4 : 2);
    for (int k = 0; k < kJointCount; ++k) {
      p.joint_command_100urad[k] =
          static_cast<int16_t>(rng() % 64 == 0 ? rng() : static_cast<int>(rng() % 6000) - 3000);
    }
    n = exi::encode(p, static_cast<uint8_t>(rng()), buf, sizeof buf);
  }
  b->insert(b->end(), buf, buf + n);
}

void mutate(Bytes* b, std::mt19937_64& rng) {
  auto pos = [&](size_t n) { return n == 0 ? size_t{0} : static_cast<size_t>(rng() % n); };
  switch (rng() % 6) {
    case 0:
      if (!b->empty()) {
        (*b)[pos(b->size())] ^= static_cast<uint8_t>(1u << (rng() % 8));
      }
      break;
    case 1:
      if (!b->empty()) {
        (*b)[pos(b->size())] = static_cast<uint8_t>(rng());
      }
      break;
    case 2:
      b->insert(b->begin() + static_cast<long>(pos(b->size() + 1)), 1 + rng() % 8,
                static_cast<uint8_t>(rng()));
      break;
    case 3:
      if (!b->empty()) {
        const size_t at = pos(b->size());
        const size_t len = std::min(b->size() - at, size_t{1} + rng() % 16);
        b->erase(b->begin() + static_cast<long>(at), b->begin() + static_cast<long>(at + len));
      }
      break;
    case 4:
      b->resize(pos(b->size() + 1));
      break;
    default:  // repair both CRCs of a frame at the start, so the application's checks are reached
      if (b->size() >= exi::kHeaderSize) {
        exi::wire::put_u16(b->data() + 8, exi::crc16_ccitt_false(b->data(), 8));
        const size_t end = exi::kHeaderSize + (*b)[5];
        if (end + exi::kCrcSize <= b->size()) {
          exi::wire::put_u16(b->data() + end, exi::crc16_ccitt_false(b->data(), end));
        }
      }
      break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const uint64_t inputs = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000ULL;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1ULL;
  std::mt19937_64 rng(seed);
  static ports::host::HostBoard board;
  board.enable_uart(hal::UartId::kGroundStation, 57600);
  board.enable_uart(hal::UartId::kMotionBrain, 223400);
  board.enable_uart(hal::UartId::kServoBus, 1000000);
  board.adc.set_pin_volts(hal::AnalogIn::kBatteryComputeNet, 3.0f);
  board.adc.set_pin_volts(hal::AnalogIn::kBatteryMotorNet, 3.0f);
  const hal::Hal hal = board.hal();
  const RobotModel& robot = bluefoot_default_model();
  static apps::LowerBrainApp app(hal, apps::lower_brain_default_model(), robot);
  uint64_t now_us = 0;
  uint8_t last_power = 0;
  uint32_t last_accepted = 0;
  for (uint64_t i = 0; i < inputs; ++i) {
    const bool gs = rng() % 2 == 0;
    Bytes b;
    const int frames = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < frames; ++k) {
      add_frame(&b, rng, gs);
    }
    const int mutations = static_cast<int>(rng() % 5);
    for (int m = 0; m < mutations; ++m) {
      mutate(&b, rng);
    }
    ports::host::HostUart& u =
        board.uart_at(gs ? hal::UartId::kGroundStation : hal::UartId::kMotionBrain);
    for (uint8_t byte : b) {
      u.push_rx(byte);
    }
    // 1-200 ms between inputs: the links come and go, so the safety routine trips and re-arms.
    now_us += 1000 * (1 + rng() % 200);
    board.clock.set_now_us(now_us);
    app.step();
    uint8_t drop = 0;
    for (hal::UartId id :
         {hal::UartId::kGroundStation, hal::UartId::kMotionBrain, hal::UartId::kServoBus}) {
      while (board.uart_at(id).pop_tx(drop)) {
      }
    }
    // A switch may come on only in a step that accepted a ground-station packet (an enable or
    // a power toggle); going off is always allowed (the safety routine).
    uint8_t power = 0;
    for (int ch = 0; ch < 6; ++ch) {
      power = static_cast<uint8_t>(
          power | (board.gpio.output_state(static_cast<hal::DigitalOut>(ch)) ? 1u << ch : 0u));
    }
    const uint32_t accepted = app.counters().gs.accepted;
    if ((power & ~last_power) != 0 && accepted == last_accepted) {
      fail("a power switch came on without an accepted ground-station packet", i);
    }
    if (app.bus().torque_on() && (power & 0x0Fu) == 0) {
      fail("torque on without leg power", i);
    }
    last_power = power;
    last_accepted = accepted;
    for (int k = 0; k < kJointCount; ++k) {
      const float q = servo_rad_from_position(robot.servo, app.bus().goal_position(k));
      const JointLimit& lim = robot.joint_limit[k % kJointsPerLeg];
      if (!(q >= lim.min_rad - robot.servo.rad_per_step &&
            q <= lim.max_rad + robot.servo.rad_per_step)) {
        fail("a goal outside the joint limits", i);
      }
    }
  }
  const apps::LowerBrainCounters& c = app.counters();
  const auto sum = [](const apps::LinkCounters& l) {
    return l.accepted + l.wrong_type + l.out_of_range + l.bad_script;
  };
  if (sum(c.gs) != app.gs_decoder().delivered || sum(c.rm48) != app.rm48_decoder().delivered) {
    fail("delivered frames not all accounted for", inputs);
  }
  std::printf(
      "lower_brain_routing_fuzz: %llu inputs, seed %llu; GS: %u delivered (%u accepted, "
      "%u wrong type, %u out of range, %u bad script), %u bad CRC; RM48: %u delivered "
      "(%u accepted, %u out of range), %u bad CRC; %u scripts routed; %u safety events; "
      "%d failures\n",
      static_cast<unsigned long long>(inputs), static_cast<unsigned long long>(seed),
      app.gs_decoder().delivered, c.gs.accepted, c.gs.wrong_type, c.gs.out_of_range,
      c.gs.bad_script, app.gs_decoder().bad_crc, app.rm48_decoder().delivered, c.rm48.accepted,
      c.rm48.out_of_range, app.rm48_decoder().bad_crc, c.scripts_routed,
      app.safety().events_total(), g_failures);
  return g_failures == 0 ? 0 : 1;
}
