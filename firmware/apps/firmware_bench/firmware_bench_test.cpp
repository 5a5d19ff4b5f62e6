// Instruction counts of the heaviest calls the images run, for `tools/bluefoot bench firmware`
// (which runs this program under `qemu -icount shift=0`; see docs/firmware.md "Cost"). Under
// ctest it runs without -icount: the counts are then meaningless and only the checks and the
// reported checksums (compared with the host) matter.
//
// Workloads: EXI decode of a full packet stream (every golden frame with garbage between them),
// the motion brain's EXI traffic of one 10 ms period, the all-leg IK and FK (float32,
// bluefoot_kinematics), the UART byte ring and the bring-up status line.
#include <cmath>
#include <cstdint>

#include "bluefoot/bringup/bringup.h"
#include "bluefoot/exi/packets.h"
#include "bluefoot/exi/stream_decoder.h"
#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/ring_buffer/byte_ring.h"
#include "bluefoot/target_test/target_test.h"
#include "exi_stream.h"

namespace tt = bluefoot::target_test;

namespace {

constexpr int kRuns = 20;

/// Instructions per call of `work`, averaged over kRuns calls.
template <typename F>
uint64_t measure(F&& work) {
  const uint64_t start = tt::cycle_counter();
  for (int i = 0; i < kRuns; ++i) {
    work(i);
  }
  const uint64_t counts = tt::cycle_counter() - start;
  return counts * tt::instructions_per_count() / kRuns;
}

bluefoot::ring_buffer::ByteRing<512> g_ring;
volatile uint32_t g_sink = 0;

void ring_stream(int seed) {
  // One 100-byte packet in through the ISR side and out through the main loop side, 10 times.
  uint32_t sum = 0;
  for (int p = 0; p < 10; ++p) {
    for (int i = 0; i < 100; ++i) {
      g_ring.push(static_cast<uint8_t>(i + p + seed));
    }
    uint8_t b = 0;
    while (g_ring.pop(b)) {
      sum += b;
    }
  }
  g_sink = sum;
}

// All four legs: IK of foot targets around the standing pose (eq. 4.10, as the kinematics library
// derives it), then FK of the result.
bluefoot::TrunkPose g_trunk;
bluefoot::Vec3f g_feet[bluefoot::kLegCount];
float g_q[bluefoot::kJointCount];
uint8_t g_ik_status = 0;

void prepare_feet() {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  g_trunk.position_m = bluefoot::Vec3f(0.0F, 0.0F, 0.15F);
  g_trunk.rpy_rad = bluefoot::Vec3f(0.02F, -0.03F, 0.1F);
  const float q_stand[bluefoot::kJointsPerLeg] = {0.0F, 0.4F, -1.2F, 0.3F};
  for (int i = 0; i < bluefoot::kLegCount; ++i) {
    bluefoot::LegPoints p;
    bluefoot::leg_fk_world<float>(m, i, g_trunk, q_stand, p);
    g_feet[i] = p.foot_m;
  }
}

void robot_ik(int seed) {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  bluefoot::Vec3f targets[bluefoot::kLegCount];
  float gamma_rad[bluefoot::kLegCount];
  for (int i = 0; i < bluefoot::kLegCount; ++i) {
    targets[i] = g_feet[i] + bluefoot::Vec3f(0.0005F * static_cast<float>(seed % 5), 0.0F, 0.0F);
    gamma_rad[i] = 0.4F - 1.2F + 0.3F;
  }
  bluefoot::IkResult results[bluefoot::kLegCount];
  g_ik_status = bluefoot::robot_ik_world<float>(m, g_trunk, targets, gamma_rad, g_q, results);
}

bluefoot::RobotPoints g_points;

void robot_fk(int seed) {
  const bluefoot::RobotModel& m = bluefoot::bluefoot_default_model();
  g_q[0] = 0.001F * static_cast<float>(seed);
  bluefoot::robot_fk_world<float>(m, g_trunk, g_q, g_points);
}

void status_line(int seed) {
  bluefoot::bringup::Counters c{};
  c.periods = static_cast<uint32_t>(1000 + seed);
  const uint32_t mv[2] = {11100, 12050};
  char line[120];
  g_sink = static_cast<uint32_t>(bluefoot::bringup::format_status(c, 0x1F, mv, line, 120));
}

namespace exi = bluefoot::exi;

uint8_t g_stream[1536];
size_t g_stream_len = 0;
uint32_t g_frames = 0;

void count_frame(void* ctx, const exi::Frame&) {
  ++*static_cast<uint32_t*>(ctx);
}

void exi_decode_stream(int) {
  exi::StreamDecoder dec(count_frame, &g_frames);
  dec.push(g_stream, g_stream_len);
}

// One period of the motion brain's links: decode a Tm4cToRm48 and an OdroidToRm48, encode a
// Rm48ToTm4c and a Rm48ToOdroid.
uint8_t g_in[2][exi::kMaxFrame];
size_t g_in_len[2] = {0, 0};
exi::Tm4cToRm48 g_feedback{};
exi::OdroidToRm48 g_command{};
uint32_t g_period_ok = 0;

void on_period_frame(void*, const exi::Frame& f) {
  if (f.type_id == static_cast<uint8_t>(exi::PacketType::kTm4cToRm48)) {
    g_period_ok += exi::decode(f, &g_feedback) ? 1U : 0U;
  } else if (f.type_id == static_cast<uint8_t>(exi::PacketType::kOdroidToRm48)) {
    g_period_ok += exi::decode(f, &g_command) ? 1U : 0U;
  }
}

void rm48_period_io(int seed) {
  exi::StreamDecoder from_tm4c(on_period_frame, nullptr);
  exi::StreamDecoder from_odroid(on_period_frame, nullptr);
  from_tm4c.push(g_in[0], g_in_len[0]);
  from_odroid.push(g_in[1], g_in_len[1]);
  exi::Rm48ToTm4c cmd{};
  for (int j = 0; j < 16; ++j) {
    cmd.joint_command_100urad[j] =
        static_cast<int16_t>(g_feedback.joint_position_100urad[j] + seed);
  }
  exi::Rm48ToOdroid state{};
  state.trunk_position_m[0] = g_command.trunk_position_m[0];
  uint8_t out[exi::kMaxFrame];
  g_sink = static_cast<uint32_t>(exi::encode(cmd, static_cast<uint8_t>(seed), out, sizeof(out)) +
                                 exi::encode(state, static_cast<uint8_t>(seed), out, sizeof(out)));
}

}  // namespace

void bluefoot_target_test_run() {
  int frames = 0;
  int damaged = 0;
  g_stream_len = tt::build_exi_stream(1, g_stream, sizeof(g_stream), &frames, &damaged);
  tt::report_bench("exi_decode_stream_1round", measure(exi_decode_stream));
  BF_EXPECT(g_frames == static_cast<uint32_t>(frames * kRuns));
  tt::report_int("exi_stream_bytes", static_cast<int32_t>(g_stream_len));

  exi::Tm4cToRm48 fb{};
  exi::OdroidToRm48 od{};
  od.forward_velocity_mps = 0.06F;
  g_in_len[0] = exi::encode(fb, 1, g_in[0], sizeof(g_in[0]));
  g_in_len[1] = exi::encode(od, 1, g_in[1], sizeof(g_in[1]));
  tt::report_bench("exi_rm48_period_io", measure(rm48_period_io));
  BF_EXPECT(g_period_ok == 2U * kRuns);

  tt::report_bench("byte_ring_10x100B_packets", measure(ring_stream));
  tt::report_int("ring_checksum", static_cast<int32_t>(g_sink));
  BF_EXPECT(g_ring.empty());

  prepare_feet();
  tt::report_bench("kinematics_ik_all_4_legs", measure(robot_ik));
  BF_EXPECT(g_ik_status == bluefoot::kIkOk);
  for (int j = 0; j < bluefoot::kJointCount; ++j) {
    BF_EXPECT(std::isfinite(g_q[j]));
  }
  tt::report_value("ik_q_leg1_knee", g_q[2]);
  tt::report_value("ik_q_leg4_ankle", g_q[15]);
  tt::report_bench("kinematics_fk_all_4_legs", measure(robot_fk));
  tt::report_value("fk_leg3_foot_z", g_points.leg[2].foot_m(2));

  tt::report_bench("bringup_status_line", measure(status_line));
  BF_EXPECT(g_sink > 40U);
  tt::report_int("status_len", static_cast<int32_t>(g_sink));
}
