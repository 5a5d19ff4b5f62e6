// The float32 attitude EKF on the chips (QEMU Cortex-M4F and Cortex-R5F) and natively: a
// deterministic tilted turn with noise, a NaN sample, a repeated and a backward stamp; the final
// angles are compared between the chip and the host run (bluefoot_add_target_test), and the
// instructions per update are reported (BENCH, meaningful under `qemu -icount shift=0`:
// tools/bluefoot bench firmware, docs/attitude.md "Cost").
#include <cmath>
#include <cstdint>

#include "bluefoot/attitude/attitude_filter.h"
#include "bluefoot/attitude/attitude_model.h"
#include "bluefoot/target_test/target_test.h"

namespace tt = bluefoot::target_test;
namespace att = bluefoot::attitude;

namespace {

// Deterministic noise in [-a, a) (a 32-bit LCG: the same sequence everywhere).
struct Lcg {
  std::uint32_t state;
  float next(float a) {
    state = state * 1664525u + 1013904223u;
    return a * (2.0F * static_cast<float>(state >> 8) * (1.0F / 16777216.0F) - 1.0F);
  }
};

// A body turning at 0.5 rad/s about earth z, tilted 0.2 rad in roll: the IMU of sample k at 100 Hz.
att::AttitudeInput sample(int k, Lcg& rng, att::QuatT<float>* truth) {
  const float t = 0.01F * static_cast<float>(k);
  const att::QuatT<float> q =
      att::quat_from_euler_zyx<float>(0.2F, -0.1F, 0.5F * t);  // R = Rz(0.5 t) Ry Rx
  *truth = q;
  att::AttitudeInput in;
  in.stamp_us = static_cast<std::uint64_t>(k) * 10000U;
  // w_B = R^T (0, 0, 0.5) for a rotation about earth z; specific force R^T g e_z; field R^T m.
  const att::Vec3T<float> w = q.conjugate() * att::Vec3T<float>(0.0F, 0.0F, 0.5F);
  const att::Vec3T<float> f = q.conjugate() * att::Vec3T<float>(0.0F, 0.0F, 9.81F);
  const att::Vec3T<float> m = q.conjugate() * att::Vec3T<float>(0.42F, 0.0F, -0.91F);
  for (int i = 0; i < 3; ++i) {
    in.gyro_radps[i] = w[i] + 0.01F + rng.next(0.004F);  // 0.01 rad/s bias
    in.accel1_mps2[i] = f[i] + rng.next(0.05F);
    in.accel2_mps2[i] = f[i] + rng.next(0.05F);
    in.mag[i] = m[i] + rng.next(0.01F);
  }
  in.has_accel2 = true;
  in.has_mag = true;
  return in;
}

att::AttitudeState g_state;
att::AttitudeModel g_model;
att::AttitudeInput g_inputs[20];

}  // namespace

void bluefoot_target_test_run() {
  g_model = att::attitude_default_model(bluefoot::bluefoot_default_model());
  Lcg rng{4242u};
  att::QuatT<float> truth;
  float worst = 0.0F;
  for (int k = 0; k < 1500; ++k) {
    att::AttitudeInput in = sample(k, rng, &truth);
    if (k == 700) {
      in.gyro_radps[1] = std::nanf("");
    }
    att::attitude_update(g_model, g_state, in);
    if (k == 800) {
      att::attitude_update(g_model, g_state, in);  // the same stamp again
      in.stamp_us -= 5000U;
      BF_EXPECT(!att::attitude_update(g_model, g_state, in));  // backwards: dropped
    }
    if (k > 300) {
      const float e = att::inclination_error<float>(g_state.q_WB, truth);
      worst = e > worst ? e : worst;
    }
  }
  BF_EXPECT(worst < 0.0175F);  // 1 deg
  BF_EXPECT(g_state.counters.rejected_nonfinite == 1U);
  BF_EXPECT(g_state.counters.rejected_time == 1U);
  BF_EXPECT(g_state.counters.repeated_time == 1U);
  BF_EXPECT(std::fabs(g_state.gyro_bias.norm() - 0.01732F) < 0.004F);
  const att::Vec3T<float> rpy = att::attitude_rpy(g_state);
  tt::report_value("roll", rpy[0]);
  tt::report_value("pitch", rpy[1]);
  tt::report_value("yaw", rpy[2]);
  tt::report_int("accel_used", static_cast<int32_t>(g_state.counters.accel_used));
  tt::report_int("mag_used", static_cast<int32_t>(g_state.counters.mag_used));

  // Cost: the worst single update of 20 (prediction, rest detector, window sum, and where a
  // window ends the gravity update; the heading update every sample), and the mean.
  for (int k = 0; k < 20; ++k) {
    g_inputs[k] = sample(1500 + k, rng, &truth);
  }
  uint64_t worst_counts = 0;
  uint64_t total = 0;
  bool accel_seen = false;
  bool mag_seen = true;
  for (int k = 0; k < 20; ++k) {
    const uint64_t start = tt::cycle_counter();
    att::attitude_update(g_model, g_state, g_inputs[k]);
    const uint64_t c = tt::cycle_counter() - start;
    total += c;
    worst_counts = c > worst_counts ? c : worst_counts;
    accel_seen = accel_seen || g_state.last.accel_used;
    mag_seen = mag_seen && g_state.last.mag_used;
  }
  tt::report_bench("attitude_update", worst_counts * tt::instructions_per_count());
  tt::report_bench("attitude_update_mean", total * tt::instructions_per_count() / 20U);
  BF_EXPECT(accel_seen && mag_seen);
}
