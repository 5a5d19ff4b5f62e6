// Scenario controller `type: firmware` (the default): both real applications in the SIL harness.
// The motion brain (firmware/apps/motion_brain) on a simulated RM48 board, its IMU fed by the
// simulated IMU, its UART to the ODROID on Table 2's line; the lower brain
// (firmware/apps/lower_brain) on a simulated TM4C board with the simulated ground station
// (run/lower_brain_sil.h). Joint targets travel RM48 -> Rm48ToTm4c -> TM4C -> AX-12 SYNC_WRITE ->
// the 16 emulated servos, feedback and contacts come back the same way, and the scenario's
// commands are the ground station's scripts routed by the TM4C. The rig also publishes
// lcmt_motion_brain and measures the gait (gait_metrics.h).
#pragma once

#include <memory>

#include "bluefoot/apps/motion_brain/motion_brain_app.h"
#include "bluefoot/params/param_table.h"
#include "firmware/gait_metrics.h"
#include "harness/sil_harness.h"
#include "run/lower_brain_sil.h"

namespace bluefoot::sim {

class Simulation;

class FirmwareRig {
 public:
  explicit FirmwareRig(Simulation& sim);
  ~FirmwareRig();
  /// True while the application stands or walks (the run's metrics count attitude then).
  bool standing() const;
  const apps::MotionBrainApp& app() const { return *app_; }
  const LowerBrainSil& lower_brain() const { return *lower_; }
  LowerBrainSil& lower_brain() { return *lower_; }
  GaitFigures gait_figures() const { return metrics_.figures(); }
  /// Wall time spent in the application's step() [s] (benchmark figure, not simulation data).
  double app_wall_s() const { return app_wall_s_; }

 private:
  void publish(int64_t t_us);

  Simulation& sim_;
  params::ParamSet params_;  ///< the table's defaults with the scenario's values
  SimProcessor* rm48_ = nullptr;
  std::unique_ptr<apps::MotionBrainApp> app_;
  std::unique_ptr<LowerBrainSil> lower_;
  GaitMetrics metrics_;
  double app_wall_s_ = 0.0;
};

}  // namespace bluefoot::sim
