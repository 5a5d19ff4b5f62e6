// bluefoot_upper: the ODROID's upper brain as a Linux program (docs/upper_brain.md).
//   --port DEV [--baud B] --urg DEV [--camera N]   on the robot: EXI to the RM48 on DEV, the URG
//                                                  on its USB port, an OpenCV camera
//   --lidar urg|xv11 --lidar-port DEV              the LIDAR mounted (--urg DEV: the URG's port)
//   --sil [--terrain stairs|boxes]                 simulated devices behind pseudo-terminals: the
//                                                  URG emulator fed by the simulator's ray-cast
//                                                  LIDAR, an RM48 peer sending state packets, the
//                                                  ray-cast camera; the same drivers and termios
//                                                  code
//   --duration S   --out DIR (map PNG + summary.json)   --goal X Y   --lcm URL
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "app/lidar_source.h"
#include "app/upper_node.h"
#include "drivers/termios_port.h"
#include "drivers/testing/pty_device.h"
#include "drivers/urg_driver.h"
#include "lidar_wire/urg_emulator.h"
#include "sil/sil_world.h"
#include "sil/xv11_sil_device.h"

namespace {

using namespace bluefoot::upper;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

struct Options {
  std::string port, urg, out, lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  int baud = 223400, camera = -1;  // Table 2, errata 63 and 121
  bool sil = false, stairs = true;
  LidarKind lidar = LidarKind::kUrg;
  double duration_s = 0.0;  // 0 = until SIGINT (robot), 12 s (SIL)
  std::optional<Eigen::Vector2d> goal;
};

void usage(FILE* f) {
  std::fprintf(f,
               "usage: bluefoot_upper (--port DEV (--urg DEV | --lidar-port DEV) [--baud B] "
               "[--camera N] | --sil [--terrain stairs|boxes])\n"
               "                      [--lidar urg|xv11] [--duration S] [--out DIR] [--goal X Y] "
               "[--lcm URL]\n"
               "  --lidar urg|xv11   the LIDAR: Hokuyo URG-04LX (default) or Piccolo/XV-11\n");
}

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&](const char* what) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bluefoot_upper: %s needs a value\n", what);
        return nullptr;
      }
      return argv[++i];
    };
    const auto number = [&](const char* s, double* v) {
      char* end = nullptr;
      *v = std::strtod(s, &end);
      return s && *s && end && *end == '\0' && std::isfinite(*v);
    };
    const char* v = nullptr;
    double x = 0.0, y = 0.0;
    if (a == "--sil") {
      o->sil = true;
    } else if (a == "--port" && (v = next("--port"))) {
      o->port = v;
    } else if ((a == "--urg" || a == "--lidar-port") && (v = next(a.c_str()))) {
      o->urg = v;
    } else if (a == "--lidar" && (v = next("--lidar"))) {
      if (!parse_lidar_kind(v, &o->lidar)) {
        std::fprintf(stderr, "bluefoot_upper: --lidar is urg or xv11, not '%s'\n", v);
        return false;
      }
    } else if (a == "--out" && (v = next("--out"))) {
      o->out = v;
    } else if (a == "--lcm" && (v = next("--lcm"))) {
      o->lcm_url = v;
    } else if (a == "--terrain" && (v = next("--terrain"))) {
      if (std::strcmp(v, "stairs") && std::strcmp(v, "boxes")) {
        std::fprintf(stderr, "bluefoot_upper: --terrain is stairs or boxes\n");
        return false;
      }
      o->stairs = !std::strcmp(v, "stairs");
    } else if ((a == "--baud" || a == "--camera" || a == "--duration") && (v = next(a.c_str()))) {
      if (!number(v, &x) || x < 0.0) {
        std::fprintf(stderr, "bluefoot_upper: %s wants a non-negative number, not '%s'\n",
                     a.c_str(), v);
        return false;
      }
      if (a == "--duration") {
        o->duration_s = x;
      } else {
        (a == "--baud" ? o->baud : o->camera) = static_cast<int>(x);
      }
    } else if (a == "--goal" && i + 2 < argc) {
      if (!number(argv[i + 1], &x) || !number(argv[i + 2], &y)) {
        std::fprintf(stderr, "bluefoot_upper: --goal X Y wants two numbers\n");
        return false;
      }
      o->goal = Eigen::Vector2d(x, y);
      i += 2;
    } else if (a == "--help" || a == "-h") {
      usage(stdout);
      std::exit(0);
    } else {
      if (!v)
        std::fprintf(stderr, "bluefoot_upper: unknown or incomplete option '%s'\n", a.c_str());
      return false;
    }
  }
  if (o->sil == !o->port.empty() || (!o->sil && o->urg.empty())) {
    std::fprintf(stderr,
                 "bluefoot_upper: give either --sil or both --port and --urg (or --lidar-port)\n");
    return false;
  }
  return true;
}

// The simulated devices of --sil: the URG emulator (or the XV-11) and an RM48 peer, each behind
// a pty.
struct SilDevices {
  SilDevices(bool stairs, const Eigen::Isometry3d& T_BS, double t0, LidarKind lidar)
      : world([&] {
          SilWorldConfig c;
          c.stairs = stairs;
          c.T_BS = T_BS;
          return c;
        }()),
        t0_s(t0),
        xv11(lidar == LidarKind::kXv11 ? std::make_unique<Xv11SilDevice>(world) : nullptr),
        urg_dev([this](const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
          urg_step(in, now, out);
        }),
        rm48_dev([this](const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
          rm48_step(in, now, out);
        }) {}
  void urg_step(const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
    std::lock_guard<std::mutex> lock(mu);
    const double t = now - t0_s;
    if (xv11) {
      xv11->step(t, out);  // the PLDS only talks
      return;
    }
    urg.receive(in.data(), in.size());
    // A sweep is sent when the mirror has passed its last step (682 of 1024 steps of 100 ms).
    if (t >= next_sweep + 0.067) {
      world.sweep(next_sweep, &ranges);
      urg.sweep(ranges.data(), ranges.size(), static_cast<uint32_t>(1000.0 * next_sweep + 5e6));
      next_sweep += 0.1;
    }
    uint8_t b[4096];
    size_t n;
    while ((n = urg.transmit(b, sizeof b)) > 0)
      out->insert(out->end(), b, b + n);
  }
  void rm48_step(const std::vector<uint8_t>& in, double now, std::vector<uint8_t>* out) {
    std::lock_guard<std::mutex> lock(mu);
    peer.receive(in.data(), in.size(), &commands);
    const double t = now - t0_s;
    while (t >= next_state) {
      uint8_t f[256];
      const size_t n = Rm48Link::encode_state(world.state(next_state), seq++, f, sizeof f);
      out->insert(out->end(), f, f + n);
      next_state += 0.01;
    }
  }
  std::mutex mu;
  SilWorld world;
  double t0_s;
  std::unique_ptr<Xv11SilDevice> xv11;
  bluefoot::lidar_wire::UrgEmulator urg;
  Rm48Peer peer;
  std::vector<UpperCommand> commands;
  std::vector<float> ranges;
  double next_sweep = 0.1, next_state = 0.0;
  uint8_t seq = 0;
  testing::PtyDevice urg_dev, rm48_dev;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    usage(stderr);
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (o.sil && o.duration_s == 0.0)
    o.duration_s = 12.0;
  if (o.sil && !o.goal)
    o.goal = Eigen::Vector2d(1.2, 0.0);

  SteadyClock clock;
  const double t_start = clock.now_s();
  UpperNodeConfig cfg;
  cfg.goal_W = o.goal;
  if (o.lidar == LidarKind::kXv11)
    cfg.projection = xv11_projection(cfg.projection);
  if (o.sil) {
    cfg.start_delay_s = 0.0;  // the scripted trunk walks from t = 0: no stand-up to wait for
  }
  UpperNode node(cfg);
  std::unique_ptr<SilDevices> sil;
  // Robot time: the steady clock, from 0 at start (the SIL devices use the same origin).
  if (o.sil) {
    sil = std::make_unique<SilDevices>(o.stairs, cfg.projection.T_BS(), t_start, o.lidar);
    o.port = sil->rm48_dev.path();
    o.urg = sil->urg_dev.path();
  }
  TermiosPort rm48(o.port, o.baud);
  TermiosPort urg_port(o.urg, lidar_baud(o.lidar));
  struct RobotClock : Clock {
    const SteadyClock& c;
    double t0;
    RobotClock(const SteadyClock& cc, double t) : c(cc), t0(t) {}
    double now_s() const override { return c.now_s() - t0; }
  } robot_clock(clock, t_start);
  // Read timeout 1 ms: the loop also serves the RM48 link and the camera.
  LidarSource lidar(o.lidar, urg_port, robot_clock, 1);
  Rm48Link link;
  lcm::LCM lcm(o.lcm_url);
  cv::VideoCapture camera;
  if (o.camera >= 0 && !camera.open(o.camera)) {
    std::fprintf(stderr, "bluefoot_upper: camera %d did not open; running without it\n", o.camera);
  }
  Scene scene;  // SIL camera: the goal on the ground where --goal puts it
  if (o.goal)
    scene.goal_centre_m = Eigen::Vector3d(o.goal->x(), o.goal->y(), 0.06);

  std::vector<StateSample> states;
  std::vector<uint8_t> buf(4096), frame_bytes;
  ScanView scan;
  cv::Mat image;
  double next_cmd = 0.0, next_map = 0.0, next_frame = 0.0;
  uint64_t maps = 0, write_failures = 0, rm48_open_failures = 0;
  double now_open_retry = 0.0;
  const double dt_cmd = 1.0 / 30.0;
  while (!g_stop && (o.duration_s == 0.0 || robot_clock.now_s() < o.duration_s)) {
    if (!rm48.is_open() && now_open_retry <= robot_clock.now_s()) {
      if (!rm48.open()) {
        now_open_retry = robot_clock.now_s() + 0.2;  // retried like the URG, every 0.2 s
        ++rm48_open_failures;
      }
    }
    const long n = rm48.is_open() ? rm48.read(buf.data(), buf.size(), 1) : 0;
    const double now = robot_clock.now_s();
    if (n > 0) {
      states.clear();
      link.receive(buf.data(), static_cast<size_t>(n), now, &states);
      for (const StateSample& s : states)
        node.on_state(s);
    }
    if (lidar.poll(&scan)) {
      node.on_scan(scan);
    }
    if (now >= next_frame) {
      next_frame += dt_cmd;
      if (sil && node.have_pose()) {
        RenderOptions ro;
        ro.seed = static_cast<uint64_t>(now * 1000);
        render_scene(scene, cfg.camera, sil->world.trunk(now), ro, &image);
        node.on_frame(image);
      } else if (camera.isOpened() && camera.read(image)) {
        node.on_frame(image);
      }
    }
    if (now >= next_cmd) {
      next_cmd += dt_cmd;
      if (link.encode(node.command(dt_cmd), &frame_bytes) && rm48.is_open() &&
          !rm48.write(frame_bytes.data(), frame_bytes.size(), 5)) {
        ++write_failures;
      }
    }
    if (now >= next_map) {
      next_map += 0.1;  // 10 Hz
      const auto m = to_message(node.mapper().map(), static_cast<int64_t>(now * 1e6));
      if (lcm.good())
        lcm.publish("UPPER_ELEVATION_MAP", &m);
      ++maps;
    }
  }
  lidar.stop();
  const double wall = robot_clock.now_s();
  const NodeStats& st = node.stats();
  size_t peer_cmds = 0;
  if (sil) {
    std::lock_guard<std::mutex> lock(sil->mu);
    peer_cmds = sil->commands.size();
  }
  int observed = 0;
  const ElevationMap& map = node.mapper().map();
  for (int i = 0; i < map.cells(); ++i)
    for (int j = 0; j < map.cells(); ++j)
      observed += map.state(i, j) == CellState::kObserved;
  char json[2048];
  std::snprintf(
      json, sizeof json,
      "{\"mode\": \"%s\", \"lidar\": \"%s\", \"duration_s\": %.2f, \"states\": %llu, \"scans\": "
      "%llu, "
      "\"fuse_ms_per_scan\": %.3f, \"frames\": %llu, \"detections\": %llu, "
      "\"vision_ms_per_frame\": %.3f, \"commands\": %llu, \"footholds_sent\": %llu, "
      "\"commands_received_by_peer\": %zu, \"maps_published\": %llu, \"map_hz\": %.2f, "
      "\"observed_cells\": %d, \"lidar_opens\": %llu, \"lidar_parser_errors\": %llu, "
      "\"link_rejected\": %llu, \"write_failures\": %llu, \"rm48_open_failures\": %llu, "
      "\"points\": %zu, \"beams_without_pose\": %zu}\n",
      o.sil ? "sil" : "robot", to_string(o.lidar), wall, (unsigned long long)st.states,
      (unsigned long long)st.scans,
      st.scans ? 1e3 * st.fuse_s / static_cast<double>(st.scans) : 0.0,
      (unsigned long long)st.frames, (unsigned long long)st.detections,
      st.frames ? 1e3 * st.vision_s / static_cast<double>(st.frames) : 0.0,
      (unsigned long long)st.commands, (unsigned long long)st.footholds, peer_cmds,
      (unsigned long long)maps, wall > 0 ? static_cast<double>(maps) / wall : 0.0, observed,
      (unsigned long long)lidar.opens(), (unsigned long long)lidar.parser_errors(),
      (unsigned long long)link.counters().rejected_frames, (unsigned long long)write_failures,
      (unsigned long long)rm48_open_failures, node.mapper().stats().projection.projected,
      node.mapper().stats().projection.no_pose);
  std::fputs(json, stdout);
  if (!o.out.empty()) {
    if (!write_map_png(map, o.out + "/elevation_map.png")) {
      std::fprintf(stderr, "bluefoot_upper: cannot write %s/elevation_map.png\n", o.out.c_str());
      return 1;
    }
    std::ofstream(o.out + "/summary.json") << json;
  }
  return 0;
}
