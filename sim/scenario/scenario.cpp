#include "scenario/scenario.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

#include "scenario/map_reader.h"

namespace bluefoot::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

// --- the keys the command line can override: one reader each, used by both ---

double read_duration(MapReader& m, double def) {
  return m.number("duration_s", def, kMinDuration_s, kMaxDuration_s, "s");
}
uint64_t read_seed(MapReader& m, uint64_t def) {
  return static_cast<uint64_t>(m.integer("seed", static_cast<int64_t>(def), 0, INT64_MAX));
}
double read_friction(MapReader& m, double def) {
  return m.number("friction", def, 0.0, 10.0, "Coulomb coefficient");
}
int read_iterations(MapReader& m, int def) {
  return static_cast<int>(m.integer("iterations", def, 1, 1000));
}
bool read_quickstep(MapReader& m, bool def) {
  return m.choice("stepper", def ? "quickstep" : "exact", {"quickstep", "exact"}) == "quickstep";
}
std::string read_gait(MapReader& m, const std::string& def) {
  return m.choice("gait", def, {"walk", "trot"});
}
double read_speed(MapReader& m, double def) {
  return m.number("speed_mps", def, -1.0, 1.0, "m/s");
}
double read_turn(MapReader& m, double def) {
  return m.number("turn_radps", def, -3.0, 3.0, "rad/s");
}

void read_terrain(MapReader m, Scenario& s) {
  TerrainConfig& t = s.world.terrain;
  const std::string type =
      m.choice("type", "flat", {"flat", "slope", "step", "stairs", "heightfield"});
  using T = TerrainConfig::Type;
  t.type = type == "slope"         ? T::kSlope
           : type == "step"        ? T::kStep
           : type == "stairs"      ? T::kStairs
           : type == "heightfield" ? T::kHeightfield
                                   : T::kFlat;
  t.slope_rad = m.number("slope_deg", 0.0, -30.0, 30.0, "degrees") * kDeg;
  t.step_height_m = m.number("step_height_m", t.step_height_m, 0.0, 0.2, "m");
  t.step_distance_m = m.number("distance_m", t.step_distance_m, 0.0, 20.0, "m");
  t.stairs_count = static_cast<int>(m.integer("stairs_count", t.stairs_count, 1, 50));
  t.stairs_rise_m = m.number("stairs_rise_m", t.stairs_rise_m, 0.0, 0.2, "m");
  t.stairs_run_m = m.number("stairs_run_m", t.stairs_run_m, 0.02, 2.0, "m");
  t.field_size_m = m.number("field_size_m", t.field_size_m, 0.5, 50.0, "m");
  t.field_resolution_m = m.number("field_resolution_m", t.field_resolution_m, 0.005, 1.0, "m");
  t.field_amplitude_m = m.number("field_amplitude_m", t.field_amplitude_m, 0.0, 0.1, "m");
  t.field_flat_radius_m = m.number("field_flat_radius_m", t.field_flat_radius_m, 0.0, 5.0, "m");
  // The heightfield is field_size / resolution + 1 samples a side: at most 1001 x 1001 (8 MB).
  m.require(t.type != T::kHeightfield || t.field_size_m / t.field_resolution_m <= 1000.0,
            "field_resolution_m", "at least field_size_m / 1000 (at most 1001 x 1001 samples)");
  m.finish();
}

void read_noise(MapReader m, ImuChannelNoise& n, double bias_max, const char* unit) {
  n.bias = m.vector3("bias", n.bias, -bias_max, bias_max, unit);
  n.noise_std = m.number("noise_std", n.noise_std, 0.0, 1e3, unit);
  n.lsb = m.number("lsb", n.lsb, 0.0, 1e3, unit);
  m.finish();
}

void read_sensors(MapReader m, Scenario& s) {
  {
    MapReader imu = m.map("imu");
    s.imu_enabled = imu.boolean("enabled", true);
    s.imu.rate_hz = imu.number("rate_hz", 0.0, 0.0, 1000.0, "Hz");
    s.imu.accel1_B_m = imu.vector3("accel1_B_m", s.imu.accel1_B_m, -kMaxMount_m, kMaxMount_m, "m");
    s.imu.accel2_B_m = imu.vector3("accel2_B_m", s.imu.accel2_B_m, -kMaxMount_m, kMaxMount_m, "m");
    s.imu.field_W_T = imu.vector3("field_W_T", s.imu.field_W_T, -1e-3, 1e-3, "T");
    read_noise(imu.map("gyro"), s.imu.gyro, 10.0, "rad/s");
    read_noise(imu.map("accel"), s.imu.accel, 100.0, "m/s^2");
    read_noise(imu.map("mag"), s.imu.mag, 1e-3, "T");
    imu.finish();
  }
  for (MapReader l : m.list_of_maps("lidars")) {
    const std::string model = l.choice("model", "urg04lx", {"urg04lx", "plds"});
    LidarConfig c = model == "plds" ? plds_config() : urg04lx_config();
    c.rate_hz = l.number("rate_hz", c.rate_hz, 0.1, 100.0, "Hz");
    c.range_max_m = l.number("range_max_m", c.range_max_m, 0.1, 30.0, "m");
    c.noise_std_m = l.number("noise_std_m", c.noise_std_m, 0.0, 1.0, "m");
    c.dropout = l.number("dropout", c.dropout, 0.0, 1.0, "probability");
    c.mount_B_m = l.vector3("mount_B_m", c.mount_B_m, -kMaxMount_m, kMaxMount_m, "m");
    c.mount_yaw_rad = l.number("mount_yaw_deg", 0.0, -180.0, 180.0, "degrees") * kDeg;
    l.finish();
    s.lidars.push_back(c);
  }
  {
    MapReader b = m.map("battery");
    BatteryConfig& c = s.battery;
    c.net1_initial_fraction =
        b.number("net1_charge", c.net1_initial_fraction, 0.0, 1.0, "fraction");
    c.net2_initial_fraction =
        b.number("net2_charge", c.net2_initial_fraction, 0.0, 1.0, "fraction");
    c.pack_resistance_ohm =
        b.number("pack_resistance_ohm", c.pack_resistance_ohm, 0.0, 10.0, "ohm");
    c.net1_load_A = b.number("net1_load_A", c.net1_load_A, 0.0, 50.0, "A");
    b.finish();
  }
  s.feedback_rate_hz = m.number("joint_feedback_rate_hz", 0.0, 0.0, 1000.0, "Hz");
  m.finish();
}

void read_world(MapReader& top, Scenario& s) {
  read_terrain(top.map("terrain"), s);
  for (MapReader b : top.list_of_maps("obstacles")) {
    BoxObstacle o;
    const Eigen::Vector3d size =
        b.vector3("size_m", Eigen::Vector3d(0.1, 0.1, 0.1), kMinObstacle_m, kMaxObstacle_m, "m");
    const Eigen::Vector3d pos = b.vector3("position_m", Eigen::Vector3d(0.5, 0, 0.05),
                                          -kMaxPosition_m, kMaxPosition_m, "m");
    for (int i = 0; i < 3; ++i) {
      o.size_m[i] = size[i];
      o.position_m[i] = pos[i];
    }
    o.yaw_rad = b.number("yaw_deg", 0.0, -180.0, 180.0, "degrees") * kDeg;
    b.finish();
    s.world.obstacles.push_back(o);
  }
  {
    MapReader p = top.map("physics");
    PhysicsConfig& c = s.world.physics;
    c.quickstep = read_quickstep(p, c.quickstep);
    c.iterations = read_iterations(p, c.iterations);
    c.friction = read_friction(p, c.friction);
    c.contact_erp = p.number("contact_erp", c.contact_erp, 0.0, 1.0, "ERP");
    c.contact_cfm = p.number("contact_cfm", c.contact_cfm, 0.0, 1.0, "CFM");
    c.armature_kgm2 = p.number("armature_kgm2", c.armature_kgm2, 0.0, 1.0, "kg m^2");
    c.sticking_feet = p.boolean("sticking_feet", c.sticking_feet);
    p.finish();
  }
  for (MapReader d : top.list_of_maps("disturbances")) {
    Disturbance x;
    x.time_s = d.number("time_s", 0.0, 0.0, kMaxDuration_s, "s");
    x.duration_s = d.number("duration_s", 0.0, 0.0, kMaxDuration_s, "s");
    x.force_W_N =
        d.vector3("force_N", Eigen::Vector3d::Zero(), -kMaxForce_N, kMaxForce_N, "N, world frame");
    x.impulse_W_Ns = d.vector3("impulse_Ns", Eigen::Vector3d::Zero(), -kMaxImpulse_Ns,
                               kMaxImpulse_Ns, "N s, world frame");
    x.point_B_m = d.vector3("point_B_m", Eigen::Vector3d::Zero(), -kMaxMount_m, kMaxMount_m,
                            "m, trunk frame");
    d.finish();
    s.world.disturbances.push_back(x);
  }
}

// Text that is not UTF-8 would pass the parser and fail only when the summary is written.
// Returns the offset of the first byte that breaks UTF-8 (overlong forms and surrogates too), or
// npos.
size_t first_invalid_utf8(const std::string& t) {
  size_t i = 0;
  while (i < t.size()) {
    const auto c = static_cast<unsigned char>(t[i]);
    size_t n = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07;
    } else {
      return i;
    }
    for (size_t k = 1; k <= n; ++k) {
      if (i + k >= t.size()) {
        return i;
      }
      const auto b = static_cast<unsigned char>(t[i + k]);
      if ((b & 0xC0) != 0x80) {
        return i;
      }
      cp = (cp << 6) | (b & 0x3F);
    }
    const uint32_t min_cp = n == 1 ? 0x80 : n == 2 ? 0x800 : 0x10000;
    if (cp < min_cp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      return i;
    }
    i += n + 1;
  }
  return std::string::npos;
}

// `goal:` and `random_boxes:` (the nav_* scenarios, docs/simulator.md).
void read_goal(MapReader& top, Scenario& s) {
  {
    MapReader g = top.map("goal");
    const Eigen::Vector2d nan(NAN, NAN);
    const Eigen::Vector2d p = g.vector2("position_m", nan, -kMaxPosition_m, kMaxPosition_m, "m");
    g.finish();
    if (p.allFinite()) {
      s.goal_xy_m = p;
    }
  }
  MapReader r = top.map("random_boxes");
  RandomBoxesConfig& c = s.random_boxes;
  c.count = static_cast<int>(r.integer("count", 0, 0, 50));
  c.side_min_m = r.number("side_min_m", c.side_min_m, 0.02, 2.0, "m");
  c.side_max_m = r.number("side_max_m", c.side_max_m, 0.02, 2.0, "m");
  r.require(c.side_max_m >= c.side_min_m, "side_max_m", "a side_max_m >= side_min_m");
  c.height_m = r.number("height_m", c.height_m, kMinObstacle_m, 2.0, "m");
  c.area_min_m = r.vector2("area_min_m", c.area_min_m, -kMaxPosition_m, kMaxPosition_m, "m");
  c.area_max_m = r.vector2("area_max_m", c.area_max_m, -kMaxPosition_m, kMaxPosition_m, "m");
  r.require((c.area_max_m - c.area_min_m).minCoeff() > 0.0, "area_max_m",
            "an area_max_m above area_min_m in x and y");
  r.require((c.area_max_m - c.area_min_m).maxCoeff() <= 20.0, "area_max_m",
            "an area of at most 20 m per side");
  c.clearance_m = r.number("clearance_m", c.clearance_m, 0.0, 5.0, "m");
  r.finish();
  top.require(c.count == 0 || s.goal_xy_m.has_value(), "random_boxes",
              "a goal (key 'goal') to keep a free path to");
}

Scenario read_scenario(const YAML::Node& root, const std::string& source) {
  Scenario s;
  s.source = source;
  MapReader top(root, "", source);
  s.name = top.text("name", "unnamed");
  s.duration_s = read_duration(top, s.duration_s);
  s.seed = read_seed(top, s.seed);
  s.start_xyz_m = top.vector3("start_xyz_m", s.start_xyz_m, -kMaxPosition_m, kMaxPosition_m, "m");
  s.start_yaw_rad = top.number("start_yaw_deg", 0.0, -180.0, 180.0, "degrees") * kDeg;
  read_world(top, s);
  {
    MapReader c = top.map("controller");
    StandControllerConfig& k = s.controller;
    s.controller_type = c.choice("type", s.controller_type, {"firmware", "stand", "lower_brain"});
    // Ranges and units from the parameter table's `stand` group (stand.toml).
    k.sit_s = c.param("sit_s", "stand.sit_s", k.sit_s);
    k.rise_s = c.param("rise_s", "stand.rise_s", k.rise_s);
    k.sit_height_m = c.param("sit_height_m", "stand.sit_height_m", k.sit_height_m);
    k.stand_height_m = c.param("stand_height_m", "stand.stand_height_m", k.stand_height_m);
    k.foot_radius_m = c.param("foot_radius_m", "stand.foot_radius_m", k.foot_radius_m);
    s.firmware_params = c.params("params", "motion_brain");
    c.finish();
  }
  for (MapReader c : top.list_of_maps("commands")) {
    CommandSegment seg;
    seg.time_s = c.number("time_s", 0.0, 0.0, kMaxDuration_s, "s");
    seg.gait = read_gait(c, seg.gait);
    seg.speed_mps = read_speed(c, seg.speed_mps);
    seg.turn_radps = read_turn(c, seg.turn_radps);
    seg.lateral_mps = c.number("lateral_mps", 0.0, -1.0, 1.0, "m/s");
    seg.script = c.text("script", "");
    c.finish();
    s.commands.push_back(seg);
  }
  read_sensors(top.map("sensors"), s);
  read_goal(top, s);
  s.faults = parse_faults(top.map("faults"));
  {
    MapReader g = top.map("log");
    s.truth_rate_hz = g.number("truth_rate_hz", s.truth_rate_hz, 1.0, 1000.0, "Hz");
    g.finish();
  }
  top.finish();
  return s;
}

// One override as the scenario key it stands for, read by that key's own reader.
template <typename Read>
void override_key(const std::string& option, const std::string& key, const std::string& value,
                  Read&& read) {
  YAML::Node n(YAML::NodeType::Map);
  n[key] = value;
  MapReader m(n, "", option);  // "--duration: key 'duration_s': expected ..."
  read(m);
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  const size_t bad = first_invalid_utf8(yaml_text);
  if (bad != std::string::npos) {
    size_t line = 1;
    for (size_t i = 0; i < bad; ++i) {
      line += yaml_text[i] == '\n' ? 1 : 0;
    }
    throw ScenarioError(source + ": not valid UTF-8 text (byte " + std::to_string(bad) + ", line " +
                        std::to_string(line) + ")");
  }
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  }
  if (docs.size() > 1) {
    throw ScenarioError(source + ": key '(top level)': expected one YAML document, got " +
                        std::to_string(docs.size()) + " (a second '---' starts another)");
  }
  if (docs.empty() || !docs[0] || docs[0].IsNull()) {
    // An empty file is a mistake (a wrong path, a truncated copy), not "all defaults".
    throw ScenarioError(source + ": key '(top level)': expected a mapping of keys to values, " +
                        "got an empty document");
  }
  try {
    return read_scenario(docs[0], source);
  } catch (const YAML::Exception& e) {
    // Whatever yaml-cpp throws that the readers did not foresee is still an error of this file.
    throw ScenarioError(source + ": not a valid scenario: " + e.what());
  }
}

Scenario load_scenario(const std::string& path) {
  // Regular files only, opened without blocking (a FIFO or a device would hang or never end),
  // and at most kMaxScenarioBytes read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw ScenarioError(path + ": cannot open the scenario file: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ScenarioError(path + ": not a regular file (a scenario is a YAML file)");
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw ScenarioError(path + ": cannot read the scenario file: " + std::strerror(e));
    }
    if (n == 0) {
      break;
    }
    text.append(buf, static_cast<size_t>(n));
    if (text.size() > kMaxScenarioBytes) {
      ::close(fd);
      throw ScenarioError(path + ": larger than " + std::to_string(kMaxScenarioBytes) +
                          " bytes: not a scenario");
    }
  }
  ::close(fd);
  return parse_scenario(text, path);
}

void apply_overrides(Scenario& s, const ScenarioOverrides& o) {
  try {
    if (o.duration_s) {
      override_key("--duration", "duration_s", *o.duration_s,
                   [&](MapReader& m) { s.duration_s = read_duration(m, s.duration_s); });
    }
    if (o.seed) {
      override_key("--seed", "seed", *o.seed, [&](MapReader& m) { s.seed = read_seed(m, s.seed); });
    }
    PhysicsConfig& p = s.world.physics;
    if (o.friction) {
      override_key("--friction", "friction", *o.friction,
                   [&](MapReader& m) { p.friction = read_friction(m, p.friction); });
    }
    if (o.stepper) {
      override_key("--stepper", "stepper", *o.stepper,
                   [&](MapReader& m) { p.quickstep = read_quickstep(m, p.quickstep); });
    }
    if (o.iterations) {
      override_key("--iterations", "iterations", *o.iterations,
                   [&](MapReader& m) { p.iterations = read_iterations(m, p.iterations); });
    }
    if (o.gait || o.speed_mps || o.turn_radps) {
      // The command overrides replace the scenario's command sequence by one segment.
      CommandSegment seg = s.commands.empty() ? CommandSegment{} : s.commands.front();
      seg.time_s = 0.0;
      if (o.gait) {
        override_key("--gait", "gait", *o.gait,
                     [&](MapReader& m) { seg.gait = read_gait(m, seg.gait); });
      }
      if (o.speed_mps) {
        override_key("--speed", "speed_mps", *o.speed_mps,
                     [&](MapReader& m) { seg.speed_mps = read_speed(m, seg.speed_mps); });
      }
      if (o.turn_radps) {
        override_key("--turn", "turn_radps", *o.turn_radps,
                     [&](MapReader& m) { seg.turn_radps = read_turn(m, seg.turn_radps); });
      }
      s.commands = {seg};
    }
  } catch (const YAML::Exception& e) {
    throw ScenarioError(std::string("command line: ") + e.what());
  }
}

}  // namespace bluefoot::sim
