// The two battery nets (thesis 2.4.1, Tables 3 and 4). Net 1 (computers): one 3S 2 Ah pack, a
// constant load from Table 3. Net 2 (servos): three 3S 2 Ah packs in parallel, drawing an idle
// current per servo plus a current proportional to its torque (AX-12A: about 1.5 A at the stall
// torque). Terminal voltage = open-circuit voltage of the charge left (3S LiPo curve) minus the
// current through the packs' internal resistance, so it sags under load and over the run.
#pragma once

#include <array>

#include "bluefoot/robot_model/robot_model.h"

namespace bluefoot::sim {

struct BatteryConfig {
  double net1_capacity_Ah = 2.0;       ///< Table 4
  double net2_capacity_Ah = 6.0;       ///< Table 4 (3 x 2 Ah)
  double net1_initial_fraction = 1.0;  ///< charge at the start, 0..1
  double net2_initial_fraction = 1.0;
  double pack_resistance_ohm = 0.045;  ///< one 3S 2 Ah pack; net 2 has three in parallel
  /// Table 3 net 1 at 12 V through ideal regulators: (12 x 0.4 + 3.3 x 0.25 + 5 x (2 + 0.1 +
  /// 0.5)) W / 12 V = 1.55 A.
  double net1_load_A = 1.55;
  double servo_idle_A = 0.05;  ///< AX-12A standby current
  double servo_stall_A = 1.5;  ///< at the stall torque
  double adc_divider = 0.25;   ///< pin volts per battery volt (board divider, 12.6 V -> 3.15 V)
};

struct BatteryState {
  double net1_volts = 0.0, net2_volts = 0.0;
  double net1_current_A = 0.0, net2_current_A = 0.0;
  double net1_charge_Ah = 0.0, net2_charge_Ah = 0.0;
};

/// Open-circuit voltage of a 3S LiPo at `fraction` (0..1) of its charge, V.
double lipo3s_open_circuit_volts(double fraction);

class BatteryModel {
 public:
  BatteryModel(const BatteryConfig& config, const ServoModel& servo);
  /// Advances by `dt_s` with the servo torques `tau_Nm` (only powered legs draw current).
  void step(double dt_s, const std::array<double, kJointCount>& tau_Nm,
            const std::array<bool, kLegCount>& leg_power);
  const BatteryState& state() const { return state_; }
  const BatteryConfig& config() const { return config_; }

 private:
  BatteryConfig config_;
  const ServoModel& servo_;
  BatteryState state_;
};

}  // namespace bluefoot::sim
