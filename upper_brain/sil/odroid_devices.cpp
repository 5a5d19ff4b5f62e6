#include "sil/odroid_devices.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "harness/sil_harness.h"
#include "lidar_wire/urg_emulator.h"
#include "link/table2_links.h"
#include "link/uart_line.h"
#include "run/line_faults.h"
#include "run/simulation.h"
#include "sensors/lidar_sensor.h"
#include "sil/odroid_crossing.h"
#include "sil/sim_serial_port.h"
#include "support/rng.h"

namespace bluefoot::upper {

namespace {
constexpr double kSweepPeriod_s = 0.1;  // 600 rpm (URG-04LX)
}  // namespace

struct OdroidDevices::Impl {
  sim::Simulation& sim;
  OdroidDevicesConfig config;
  sim::SimProcessor* odroid = nullptr;
  int64_t now_ns = 0;
  int64_t now_us = 0;
  SimClock clock{&now_us};
  // The URG and its two line directions.
  lidar_wire::UrgEmulator urg;
  sim::UartLine to_urg, from_urg;
  SimSerialPort port;
  std::vector<std::unique_ptr<sim::LidarSensor>> beams;
  std::vector<float> ranges;
  int64_t sweep = 1;  ///< the sweep being measured starts at sweep * 100 ms
  size_t next_beam = 0;
  OdroidDevicesStats stats;
  std::unique_ptr<OdroidCrossing> crossing;  ///< multi-process only

  static sim::LineConfig line(uint32_t bps, int64_t latency_ns, uint64_t seed) {
    sim::LineConfig c;
    c.baud_bps = bps;
    c.latency_ns = latency_ns;
    c.seed = seed;
    return c;
  }

  Impl(sim::Simulation& s, const OdroidDevicesConfig& c)
      : sim(s),
        config(c),
        to_urg(
            line(c.urg_line_bps, c.urg_latency_ns, sim::derive_seed(s.scenario().seed, "to_urg"))),
        from_urg(line(c.urg_line_bps, c.urg_latency_ns,
                      sim::derive_seed(s.scenario().seed, "from_urg"))),
        port(to_urg, &now_ns) {
    const lidar_wire::UrgGeometry& g = urg.geometry();
    const double step_rad = 2.0 * M_PI / g.steps_per_turn;
    for (int i = 0; i < g.beams(); ++i) {
      // One ray per step, each cast when the mirror passes it (the robot moves during a sweep).
      sim::LidarConfig lc = sim::urg04lx_config();
      lc.beams = 1;
      lc.angle_min_rad = (g.first_step + i - g.front_step) * step_rad;
      lc.noise_std_m = c.lidar_noise_m;
      lc.dropout = c.lidar_dropout;
      const std::string stream = "urg_beam" + std::to_string(i);
      beams.push_back(std::make_unique<sim::LidarSensor>(
          lc, sim::derive_seed(s.scenario().seed, stream.c_str())));
    }
    ranges.assign(static_cast<size_t>(g.beams()), 0.0f);
  }

  double beam_time_s(size_t i) const {
    const lidar_wire::UrgGeometry& g = urg.geometry();
    return kSweepPeriod_s * (static_cast<double>(sweep) +
                             static_cast<double>(i) / static_cast<double>(g.steps_per_turn));
  }

  // After the physics step that ends at t_end_us: the URG's part of the tick.
  void urg_tick(int64_t t_end_us) {
    now_us = t_end_us;
    now_ns = t_end_us * 1000;
    // Commands from the ODROID that have reached the sensor.
    std::vector<sim::LineByte>& out = port.outbound();
    size_t k = 0;
    for (; k < out.size() && out[k].arrival_ns <= now_ns; ++k) {
      urg.receive(&out[k].value, 1);
      ++stats.urg_bytes_in;
    }
    out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(k));
    // The beams whose instant has passed, from the trunk pose at the end of this step.
    const double t_s = 1e-6 * static_cast<double>(t_end_us);
    const sim::Pose T_WS = sim.world().trunk_pose() * config.T_BS;
    while (next_beam < beams.size() && beam_time_s(next_beam) <= t_s + 1e-9) {
      ranges[next_beam] = beams[next_beam]->scan(sim.world().environment_space(), T_WS)[0];
      ++next_beam;
    }
    if (next_beam == beams.size()) {
      const double stamp_ms = 1000.0 * beam_time_s(0) + config.urg_clock_offset_ms;
      urg.sweep(ranges.data(), ranges.size(),
                static_cast<uint32_t>(static_cast<int64_t>(std::llround(stamp_ms)) & 0xFFFFFF));
      ++stats.sweeps;
      ++sweep;
      next_beam = 0;
    }
    // What the sensor has to say goes on its line now.
    uint8_t b[4096];
    size_t n = 0;
    std::vector<sim::LineByte> arrived;
    while ((n = urg.transmit(b, sizeof b)) > 0) {
      from_urg.send_at(b, n, now_ns, arrived);
      stats.urg_bytes_out += n;
    }
    if (crossing) {
      crossing->send_urg(arrived, t_end_us);  // to the odroid node
    } else {
      port.arrive(arrived);
    }
  }
};

OdroidDevices::OdroidDevices(sim::Simulation& s, const OdroidDevicesConfig& config,
                             std::function<void(double)> step)
    : impl_(std::make_unique<Impl>(s, config)) {
  sim::SilHarness& h = s.harness();
  Impl* im = impl_.get();
  im->odroid = &h.add_processor("odroid", std::max<int64_t>(h.step_us(), config.period_us));
  // Table 2: the ODROID's end of the RM48's USB-serial link (the motion brain rig made the
  // RM48's end: its sender on a_to_b, its receiver on b_to_a).
  const sim::Table2Link& o = sim::table2_link(hal::UartId::kUpperBrain);
  sim::LineConfig c =
      Impl::line(o.baud_bps, o.latency_ns, sim::derive_seed(s.scenario().seed, o.b_to_a));
  sim::apply_link_faults(s.scenario().faults, "odroid_rm48", c);
  h.connect_device(o.b_to_a, o.a_to_b, *im->odroid, hal::UartId::kUpperBrain, c);
  im->odroid->step = [im, step] {
    im->now_us = static_cast<int64_t>(im->odroid->board.clock.now_us());
    im->now_ns = im->now_us * 1000;
    step(1e-6 * static_cast<double>(im->now_us));
    if (im->crossing) {
      im->crossing->send_commands(im->now_us);  // the odroid node: the URG driver's bytes
    }
  };
  // After the physics (hooks run in the order added: the world has stepped), the URG measures.
  h.add_post_step([im](int64_t t_us) { im->urg_tick(t_us + im->sim.harness().step_us()); });
}

OdroidDevices::~OdroidDevices() = default;

SerialPort& OdroidDevices::urg_port() {
  return impl_->port;
}

const Clock& OdroidDevices::clock() const {
  return impl_->clock;
}

size_t OdroidDevices::read_rm48(uint8_t* out, size_t cap) {
  const size_t n = impl_->odroid->board.uart_at(hal::UartId::kUpperBrain).read(out, cap);
  impl_->stats.rm48_bytes_in += n;
  return n;
}

bool OdroidDevices::write_rm48(const uint8_t* data, size_t n) {
  const size_t w = impl_->odroid->board.uart_at(hal::UartId::kUpperBrain).write(data, n);
  impl_->stats.rm48_bytes_out += w;
  impl_->stats.rm48_refused += n - w;
  return w == n;
}

Eigen::Isometry3d OdroidDevices::true_trunk() const {
  Eigen::Isometry3d T;
  if (impl_->crossing && !impl_->crossing->simulator() && impl_->crossing->exposure(&T)) {
    return T;  // the odroid node: its world never steps; the simulator sent the pose
  }
  return impl_->sim.world().trunk_pose();
}

OdroidCrossing& OdroidDevices::cross(lcm::LCM& net, bool simulator) {
  Impl* im = impl_.get();
  im->crossing = std::make_unique<OdroidCrossing>(net, simulator, im->port);
  if (simulator) {
    // The exposure of each upper brain step, before the step (as the in-process camera reads
    // the world's pose inside it: the world has not moved since the last physics step).
    im->sim.harness().add_pre_step([im](int64_t t_us) {
      if (t_us % im->odroid->period_us == 0) {
        im->crossing->send_exposure(t_us, im->sim.world().trunk_pose());
      }
    });
  }
  return *im->crossing;
}

std::vector<SceneObstacle> OdroidDevices::obstacles() const {
  std::vector<SceneObstacle> out;
  for (const sim::BoxObstacle& b : impl_->sim.scenario().world.obstacles) {
    out.push_back({Eigen::Vector3d(b.position_m[0], b.position_m[1], b.position_m[2]),
                   Eigen::Vector3d(b.size_m[0], b.size_m[1], b.size_m[2])});
  }
  return out;
}

bool OdroidDevices::has_goal() const {
  return impl_->sim.scenario().goal_xy_m.has_value();
}

Eigen::Vector2d OdroidDevices::goal_xy_m() const {
  return impl_->sim.scenario().goal_xy_m.value_or(Eigen::Vector2d::Zero());
}

Eigen::Vector3d OdroidDevices::start_xyz_m() const {
  return impl_->sim.scenario().start_xyz_m;
}

double OdroidDevices::start_yaw_rad() const {
  return impl_->sim.scenario().start_yaw_rad;
}

double OdroidDevices::ground_height_m(double x, double y) const {
  return impl_->sim.world().terrain().height_at(x, y);
}

lcm::LCM& OdroidDevices::lcm() {
  return impl_->sim.lcm();
}

const OdroidDevicesStats& OdroidDevices::stats() const {
  return impl_->stats;
}

}  // namespace bluefoot::upper
