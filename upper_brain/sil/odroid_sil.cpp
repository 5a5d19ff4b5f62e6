#include "sil/odroid_sil.h"

#include <ctime>

#include <cmath>

#include "app/upper_node.h"
#include "drivers/urg_driver.h"
#include "link/rm48_link.h"
#include "terrain/terrain_mapper.h"
#include "vision/scene_renderer.h"

namespace bluefoot::upper {

namespace {
double cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

UrgDriverConfig urg_config(const OdroidDevicesConfig& d) {
  UrgDriverConfig c;
  c.read_timeout_ms = 0;  // simulated time does not pass inside a read
  // The stamp is the first beam's; the last beam (step 725) is measured 682/1024 of a turn
  // later and the scan then crosses the line and the USB frame: the delay's known fixed part.
  const double sweep_s = c.scan_period_s * (c.last_step - c.first_step + 1) / c.steps_per_turn;
  c.min_latency_s = sweep_s + 1e-9 * static_cast<double>(d.urg_latency_ns);
  return c;
}
}  // namespace

struct OdroidSil::Impl {
  OdroidSilConfig config;
  UpperNodeConfig node_config;
  std::unique_ptr<UpperNode> node;
  std::unique_ptr<OdroidDevices> dev;
  std::unique_ptr<UrgDriver> urg;
  Rm48Link link;
  Scene scene;
  cv::Mat image;
  std::vector<StateSample> states;
  std::vector<uint8_t> buf = std::vector<uint8_t>(2048), frame;
  UrgScan scan;
  int64_t steps = 0;
  double next_map_s = 0.0;
  OdroidSilStats stats;
  bool was_escaping = false;

  Impl(sim::Simulation& s, const OdroidSilConfig& c) : config(c) {
    config.devices.T_BS = node_config.projection.T_BS();  // the mount the upper brain assumes
    dev = std::make_unique<OdroidDevices>(s, config.devices, [this](double t) { step(t); });
    if (dev->has_goal()) {
      // The mission: the goal relative to where the robot was put down (the odometry's origin
      // and heading).
      const Eigen::Vector2d d = dev->goal_xy_m() - dev->start_xyz_m().head<2>();
      node_config.goal_W = Eigen::Rotation2Dd(-dev->start_yaw_rad()) * d;
      const double z0 = dev->ground_height_m(dev->goal_xy_m().x(), dev->goal_xy_m().y());
      scene.goal_centre_m =
          Eigen::Vector3d(dev->goal_xy_m().x(), dev->goal_xy_m().y(), z0 + scene.goal_radius_m);
    } else {
      scene.has_goal = false;
    }
    for (const SceneObstacle& o : dev->obstacles()) {
      // Grey-blue boxes: nothing near the goal's red.
      scene.boxes.push_back({o.centre_m, 0.5 * o.size_m, cv::Vec3b(150, 120, 100)});
    }
    node = std::make_unique<UpperNode>(node_config);
    urg = std::make_unique<UrgDriver>(dev->urg_port(), dev->clock(), urg_config(config.devices));
  }

  void step(double t) {
    const double c0 = cpu_s();
    double render = 0.0;
    // The RM48's state packets (Table 7).
    size_t n = 0;
    while ((n = dev->read_rm48(buf.data(), buf.size())) > 0) {
      states.clear();
      link.receive(buf.data(), n, t, &states);
      for (const StateSample& st : states)
        node->on_state(st);
    }
    // The URG: handshake, then a scan about every 100 ms.
    for (int k = 0; k < 4; ++k) {
      if (urg->poll(&scan)) {
        node->on_scan(ScanView{scan.ranges_m.data(), scan.ranges_m.size(), scan.angle_min_rad,
                               scan.angle_increment_rad, scan.t_first_beam_s,
                               scan.time_increment_s});
      }
    }
    if (steps % config.frame_every_steps == 0) {
      const double dt = 1e-6 * static_cast<double>(config.devices.period_us) *
                        static_cast<double>(config.frame_every_steps);
      if (config.camera && node->have_pose() && steps % config.camera_every_steps == 0) {
        const double r0 = cpu_s();
        RenderOptions ro;
        ro.seed = static_cast<uint64_t>(steps) + 1;
        render_scene(scene, node_config.camera, dev->true_trunk(), ro, &image);
        render = cpu_s() - r0;
        node->on_frame(image);
      }
      const UpperCommand cmd = node->command(dt);
      if (link.encode(cmd, &frame)) {
        dev->write_rm48(frame.data(), frame.size());
      }
      const bool esc = node->navigation().escaping;
      stats.escapes += esc && !was_escaping;
      was_escaping = esc;
    }
    if (config.publish_map && t >= next_map_s) {
      next_map_s += 0.1;  // 10 Hz
      const bluefoot::lcmt_elevation_map m =
          to_message(node->mapper().map(), static_cast<int64_t>(std::llround(t * 1e6)));
      dev->lcm().publish("UPPER_ELEVATION_MAP", &m);
      ++stats.maps;
    }
    ++steps;
    stats.render_s += render;
    stats.cpu_s += cpu_s() - c0 - render;
  }
};

OdroidSil::OdroidSil(sim::Simulation& sim, const OdroidSilConfig& config)
    : impl_(std::make_unique<Impl>(sim, config)) {}

OdroidSil::~OdroidSil() = default;

OdroidSilStats OdroidSil::stats() const {
  OdroidSilStats s = impl_->stats;
  const NodeStats& n = impl_->node->stats();
  s.states = n.states;
  s.scans = n.scans;
  s.frames = n.frames;
  s.detections = n.detections;
  s.commands = n.commands;
  s.footholds = n.footholds;
  s.fuse_s = n.fuse_s;
  s.vision_s = n.vision_s;
  s.urg_opens = impl_->urg->counters().opens;
  s.urg_scans = impl_->urg->counters().scans;
  s.urg_parser_errors = impl_->urg->parser_counters().errors();
  s.urg_timeouts = impl_->urg->counters().reply_timeouts + impl_->urg->counters().scan_timeouts;
  s.link_states = impl_->link.counters().states;
  s.link_rejected = impl_->link.counters().rejected_frames;
  s.commands_sent = impl_->link.counters().commands_sent;
  s.at_goal = impl_->node->navigation().at_goal;
  s.escaping = impl_->node->navigation().escaping;
  s.forward_mps = impl_->node->navigation().forward_mps;
  s.turn_radps = impl_->node->navigation().turn_radps;
  s.carrot_x_m = impl_->node->plan().carrot.x();
  s.carrot_y_m = impl_->node->plan().carrot.y();
  s.plan_found = impl_->node->plan().found;
  s.occupied_cells = impl_->node->planner().occupied_cells();
  const std::optional<Eigen::Vector2d> g = impl_->node->goal_estimate();
  if (g) {
    s.goal_est_x_m = g->x();
    s.goal_est_y_m = g->y();
  }
  if (impl_->node->have_pose()) {
    const Eigen::Vector3d p = impl_->node->pose_xy_yaw();
    s.pose_x_m = p.x();
    s.pose_y_m = p.y();
    s.pose_yaw_rad = p.z();
  }
  s.foot_height_offset_m = impl_->node->foot_height().offset_m();
  s.foot_height_feet_used = impl_->node->foot_height().stats().feet_used;
  s.foot_height_feet_refused = impl_->node->foot_height().stats().feet_refused;
  s.devices = impl_->dev->stats();
  return s;
}

OdroidDevices& OdroidSil::devices() {
  return *impl_->dev;
}

const ElevationMap& OdroidSil::map() const {
  return impl_->node->mapper().map();
}

bool OdroidSil::write_map(const std::string& path) const {
  return write_map_png(impl_->node->mapper().map(), path);
}

}  // namespace bluefoot::upper
