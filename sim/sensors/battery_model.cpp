#include "sensors/battery_model.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::sim {

double lipo3s_open_circuit_volts(double fraction) {
  // Resting cell voltage by state of charge (typical LiPo discharge curve), 10 % steps.
  static constexpr double kCell[11] = {3.27, 3.69, 3.74, 3.77, 3.79, 3.82,
                                       3.87, 3.92, 3.98, 4.06, 4.20};
  const double f = std::clamp(fraction, 0.0, 1.0) * 10.0;
  const int i = std::min(9, static_cast<int>(f));
  const double t = f - i;
  return 3.0 * ((1.0 - t) * kCell[i] + t * kCell[i + 1]);
}

BatteryModel::BatteryModel(const BatteryConfig& config, const ServoModel& servo)
    : config_(config), servo_(servo) {
  state_.net1_charge_Ah =
      config_.net1_capacity_Ah * std::clamp(config_.net1_initial_fraction, 0.0, 1.0);
  state_.net2_charge_Ah =
      config_.net2_capacity_Ah * std::clamp(config_.net2_initial_fraction, 0.0, 1.0);
  std::array<double, kJointCount> zero{};
  std::array<bool, kLegCount> off{};
  step(0.0, zero, off);
}

void BatteryModel::step(double dt_s, const std::array<double, kJointCount>& tau_Nm,
                        const std::array<bool, kLegCount>& leg_power) {
  double i2 = 0.0;
  const double stall = static_cast<double>(servo_.stall_torque_Nm);
  for (int k = 0; k < kJointCount; ++k) {
    if (!leg_power[static_cast<size_t>(k / kJointsPerLeg)]) {
      continue;
    }
    const double load = std::min(std::fabs(tau_Nm[static_cast<size_t>(k)]) / stall, 1.0);
    i2 += config_.servo_idle_A + config_.servo_stall_A * load;
  }
  const double i1 = config_.net1_load_A;
  state_.net1_charge_Ah = std::max(0.0, state_.net1_charge_Ah - i1 * dt_s / 3600.0);
  state_.net2_charge_Ah = std::max(0.0, state_.net2_charge_Ah - i2 * dt_s / 3600.0);
  state_.net1_current_A = i1;
  state_.net2_current_A = i2;
  const double r1 = config_.pack_resistance_ohm;
  const double r2 = config_.pack_resistance_ohm / 3.0;
  state_.net1_volts = std::max(
      0.0, lipo3s_open_circuit_volts(state_.net1_charge_Ah / config_.net1_capacity_Ah) - i1 * r1);
  state_.net2_volts = std::max(
      0.0, lipo3s_open_circuit_volts(state_.net2_charge_Ah / config_.net2_capacity_Ah) - i2 * r2);
}

}  // namespace bluefoot::sim
