// The upper brain in the walking simulation, in process: UpperNode (app/upper_node.h) on the
// simulated ODROID (odroid_devices.h), with the same drivers as on the robot: the URG driver on
// the URG's simulated line (SCIP 2.0 bytes), Rm48Link on the RM48's USB-serial link (EXI Tables
// 7-8), camera frames of the ray-cast renderer (vision/scene_renderer.h) from the true head pose.
// The goal is given as a mission point relative to where the robot was put down; the camera's
// sightings of the goal object correct it as the robot gets near.
#pragma once

#include <cstdint>
#include <memory>

#include "sil/odroid_devices.h"

namespace bluefoot::sim {
class Simulation;
}

namespace bluefoot::upper {

class ElevationMap;

struct OdroidSilConfig {
  OdroidDevicesConfig devices;
  bool camera = true;         ///< render frames and track the goal
  int frame_every_steps = 3;  ///< command every 3rd step (33 Hz at 10 ms)
  /// A frame on a command step that is also a multiple of this: every 30th step at 10 ms, so
  /// 3.3 Hz, not the 10 Hz this was meant to give (the ray caster is the cost; changing it moves
  /// every nav figure, left for a run of the 50 seeds).
  int camera_every_steps = 10;
  bool publish_map = true;  ///< lcmt_elevation_map on the run's LCM at 10 Hz
};

struct OdroidSilStats {
  uint64_t states = 0, scans = 0, frames = 0, detections = 0, commands = 0, footholds = 0;
  uint64_t maps = 0;
  double fuse_s = 0.0, vision_s = 0.0;  ///< CPU in scan fusion and goal tracking
  double cpu_s = 0.0;     ///< CPU of the whole upper brain (drivers, map, nav, vision; no render)
  double render_s = 0.0;  ///< CPU of the simulated camera (the simulator's work)
  uint64_t urg_opens = 0, urg_scans = 0, urg_parser_errors = 0, urg_timeouts = 0;
  uint64_t link_states = 0, link_rejected = 0, commands_sent = 0;
  uint64_t escapes = 0;   ///< local-minimum escapes begun
  bool at_goal = false;   ///< the navigator says it has arrived
  bool escaping = false;  ///< following a boundary out of a local minimum
  double forward_mps = 0.0, turn_radps = 0.0;
  double carrot_x_m = 0.0, carrot_y_m = 0.0;  ///< the planner's carrot (odometry frame)
  bool plan_found = false;
  int occupied_cells = 0;  ///< in the planner's obstacle memory     ///< the last command
  double goal_est_x_m = 0.0, goal_est_y_m = 0.0;  ///< its goal estimate (odometry frame)
  double pose_x_m = 0.0, pose_y_m = 0.0, pose_yaw_rad = 0.0;  ///< its trunk estimate
  double foot_height_offset_m = 0.0;  ///< the trunk height's correction through the feet
  uint64_t foot_height_feet_used = 0, foot_height_feet_refused = 0;
  OdroidDevicesStats devices;
};

class OdroidSil {
 public:
  OdroidSil(sim::Simulation& sim, const OdroidSilConfig& config);
  ~OdroidSil();
  OdroidSilStats stats() const;
  /// The simulated devices (multi-process: OdroidDevices::cross()).
  OdroidDevices& devices();
  /// The map as a PNG (write_map_png); false if it cannot be written.
  bool write_map(const std::string& path) const;
  /// The upper brain's elevation map (odometry frame).
  const ElevationMap& map() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bluefoot::upper
