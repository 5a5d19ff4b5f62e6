// Scenario controller `type: firmware`: the motion brain application (firmware/apps/motion_brain)
// on a simulated RM48 board in the SIL harness, its IMU fed by the simulated IMU, its UART to the
// TM4C carried over the 223.4 kbaud line to the TM4C stand-in (tm4c_standin.h) which moves the
// servos and routes the scenario's commands as scripts, its UART to the ODROID on Table 2's line.
// The rig also publishes lcmt_motion_brain and measures the gait (gait_metrics.h).
#pragma once

#include <memory>

#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/params/param_table.h"
#include "firmware/gait_metrics.h"
#include "firmware/tm4c_standin.h"
#include "harness/sil_harness.h"

namespace bluefoot::sim {

class Simulation;

class FirmwareRig {
 public:
  explicit FirmwareRig(Simulation& sim);
  ~FirmwareRig();
  /// True while the application stands or walks (the run's metrics count attitude then).
  bool standing() const;
  const apps::MotionBrainApp& app() const { return *app_; }
  const Tm4cStandIn& tm4c() const { return *tm4c_; }
  GaitFigures gait_figures() const { return metrics_.figures(); }
  /// Wall time spent in the application's step() [s] (benchmark figure, not simulation data).
  double app_wall_s() const { return app_wall_s_; }

 private:
  void publish(int64_t t_us);

  Simulation& sim_;
  params::ParamSet params_;  ///< the table's defaults with the scenario's values
  SimProcessor* rm48_ = nullptr;
  SimProcessor* tm4c_p_ = nullptr;
  std::unique_ptr<apps::MotionBrainApp> app_;
  std::unique_ptr<Tm4cStandIn> tm4c_;
  GaitMetrics metrics_;
  double app_wall_s_ = 0.0;
};

}  // namespace bluefoot::sim
