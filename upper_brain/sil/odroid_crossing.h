// The upper brain as its own lockstep process (docs/upper_brain.md, "As its own process"): what
// the simulated ODROID is wired to besides Table 2's USB-serial line to the RM48 (which is a
// harness line and crosses as every line does, sim/run/lockstep_sim.h) crosses here, on the
// run's udpm:// LCM (ttl=0), between the simulator's process and the odroid node:
//   URG_TO_ODROID, ODROID_TO_URG  the URG-04LX's USB line, lcmt_uart_bytes with each byte's
//                                 arrival time: the SCIP 2.0 bytes of the emulator (simulator)
//                                 and the driver's commands (node), as SimSerialPort carries them
//                                 in one process;
//   CAMERA_EXPOSURE               the camera's shutter instants with the world's trunk pose
//                                 (lcmt_camera_exposure): the node renders the frame from it with
//                                 the same ray caster. A 640 x 480 BGR frame is 921 600 bytes,
//                                 15 UDP fragments a frame: more than a default socket buffer
//                                 holds, and one lost fragment loses the lockstep.
// Counted both ways for the lockstep (LockstepSimMaster::expect(), NodeSideChannels): a step
// waits until every message published before it has arrived, so the node reads exactly the bytes
// and renders exactly the frame of the in-process run.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <bluefoot/lcmt_camera_exposure.hpp>
#include <bluefoot/lcmt_uart_bytes.hpp>
#include <lcm/lcm-cpp.hpp>

#include "sil/sim_serial_port.h"

namespace bluefoot::upper {

inline constexpr const char* kUrgToOdroidChannel = "URG_TO_ODROID";
inline constexpr const char* kOdroidToUrgChannel = "ODROID_TO_URG";
inline constexpr const char* kCameraExposureChannel = "CAMERA_EXPOSURE";

using ChannelCounts = std::vector<std::pair<std::string, int64_t>>;

class OdroidCrossing {
 public:
  /// `simulator`: this is the simulator's process (the URG emulator and the world are here, the
  /// upper brain is not); otherwise the odroid node. `urg_port` is this process's URG line end.
  OdroidCrossing(lcm::LCM& net, bool simulator, SimSerialPort& urg_port);
  ~OdroidCrossing();
  OdroidCrossing(const OdroidCrossing&) = delete;
  OdroidCrossing& operator=(const OdroidCrossing&) = delete;

  bool simulator() const { return simulator_; }
  /// Called with (channel, count so far) after each publish (LockstepSimMaster::note_published).
  void set_note(std::function<void(const std::string&, int64_t)> note) { note_ = std::move(note); }
  // --- the simulator's side ---
  /// What the URG put on its line (instead of SimSerialPort::arrive()).
  void send_urg(const std::vector<sim::LineByte>& bytes, int64_t utime);
  /// A camera exposure at `utime` with the trunk at `T_WB`.
  void send_exposure(int64_t utime, const Eigen::Isometry3d& T_WB);
  // --- the node's side ---
  /// After an upper brain step: the driver's command bytes go to the URG.
  void send_commands(int64_t utime);
  /// The trunk pose of the newest exposure (false before the first).
  bool exposure(Eigen::Isometry3d* T_WB) const;

  /// Messages this process published so far, per channel.
  ChannelCounts published() const;
  /// Messages it received so far, per channel.
  ChannelCounts received() const;

 private:
  void on_urg(const lcm::ReceiveBuffer*, const std::string&, const bluefoot::lcmt_uart_bytes* m);
  void on_exposure(const lcm::ReceiveBuffer*, const std::string&,
                   const bluefoot::lcmt_camera_exposure* m);
  void publish_bytes(const char* channel, const std::vector<sim::LineByte>& bytes, int64_t utime);

  lcm::LCM& net_;
  bool simulator_;
  SimSerialPort& port_;
  std::function<void(const std::string&, int64_t)> note_;
  std::vector<lcm::Subscription*> subs_;
  int64_t urg_sent_ = 0, urg_received_ = 0, exposures_sent_ = 0, exposures_received_ = 0;
  bool have_exposure_ = false;
  Eigen::Isometry3d exposure_T_WB_ = Eigen::Isometry3d::Identity();
};

}  // namespace bluefoot::upper
