#include "scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include "bluefoot/params/param_table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace bluefoot::sim {

namespace {

double decimal_of(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", static_cast<double>(v));
  return std::strtod(buf, nullptr);
}

// A YAML map being read, with its dotted path; reports unknown keys when done.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      fail(path_.empty() ? std::string("(top level)") : path_, "a mapping of keys to values",
           node_);
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what,
                         const YAML::Node& got) const {
    std::ostringstream os;
    os << source_ << ": key '" << key << "': expected " << what << ", got ";
    if (!got || got.IsNull()) {
      os << "nothing";
    } else if (got.IsScalar()) {
      os << "'" << got.Scalar() << "'";
    } else if (got.IsSequence()) {
      os << "a list";
    } else {
      os << "a mapping";
    }
    if (got && got.Mark().line >= 0) {
      os << " (line " << got.Mark().line + 1 << ")";
    }
    throw ScenarioError(os.str());
  }

  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  // Lookups go through a const node: yaml-cpp's non-const operator[] would add the key.
  YAML::Node child(const std::string& key) {
    used_.insert(key);
    const YAML::Node& n = node_;
    if (!n || !n.IsMap()) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return n[key];
  }

  double number(const std::string& key, double def, double lo, double hi, const char* unit) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    std::ostringstream what;
    what << "a number (" << unit << ") in [" << lo << ", " << hi << "]";
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), what.str(), n);
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(key_path(key), what.str(), n);
    }
    return v;
  }

  /// A key that is a row of the parameter table (`param` = "group.field"): its range and unit.
  double param(const std::string& key, const char* param, double def) {
    const params::ParamInfo* row = params::param_find(param);
    if (row == nullptr) {
      throw ScenarioError(std::string("internal: no parameter ") + param);
    }
    // The float32 row's bounds as the decimal the schema wrote (0.3f is 0.30000001..., and a
    // scenario's 0.3 must still be accepted): float32 holds 7 significant digits.
    return number(key, def, decimal_of(row->min), decimal_of(row->max), row->unit);
  }

  int64_t integer(const std::string& key, int64_t def, int64_t lo, int64_t hi) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    std::ostringstream what;
    what << "an integer in [" << lo << ", " << hi << "]";
    int64_t v = 0;
    try {
      v = n.as<int64_t>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), what.str(), n);
    }
    if (v < lo || v > hi) {
      fail(key_path(key), what.str(), n);
    }
    return v;
  }

  bool boolean(const std::string& key, bool def) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), "true or false", n);
    }
  }

  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& options) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    std::string what = "one of";
    for (const auto& o : options) {
      what += " '" + o + "'";
    }
    if (!n.IsScalar()) {
      fail(key_path(key), what, n);
    }
    const std::string v = n.Scalar();
    for (const auto& o : options) {
      if (o == v) {
        return v;
      }
    }
    fail(key_path(key), what, n);
  }

  std::string text(const std::string& key, const std::string& def) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    if (!n.IsScalar()) {
      fail(key_path(key), "a text", n);
    }
    return n.Scalar();
  }

  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& def, const char* unit) {
    YAML::Node n = child(key);
    if (!n) {
      return def;
    }
    const std::string what = std::string("a list of 3 numbers (") + unit + ")";
    if (!n.IsSequence() || n.size() != 3) {
      fail(key_path(key), what, n);
    }
    Eigen::Vector3d v;
    for (size_t i = 0; i < 3; ++i) {
      try {
        v[static_cast<Eigen::Index>(i)] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(key_path(key), what, n[i]);
      }
      if (!std::isfinite(v[static_cast<Eigen::Index>(i)])) {
        fail(key_path(key), what, n[i]);
      }
    }
    return v;
  }

  MapReader map(const std::string& key) { return MapReader(child(key), key_path(key), source_); }

  std::vector<MapReader> list_of_maps(const std::string& key) {
    YAML::Node n = child(key);
    std::vector<MapReader> out;
    if (!n) {
      return out;
    }
    if (!n.IsSequence()) {
      fail(key_path(key), "a list of mappings", n);
    }
    for (size_t i = 0; i < n.size(); ++i) {
      out.emplace_back(n[i], key_path(key) + "[" + std::to_string(i) + "]", source_);
    }
    return out;
  }

  /// Every key of the map must have been read: a typo is an error, not a silent default.
  void finish() const {
    if (!node_ || !node_.IsMap()) {
      return;
    }
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (used_.count(k) == 0) {
        std::string known;
        for (const auto& u : used_) {
          known += (known.empty() ? "" : ", ") + u;
        }
        fail(key_path(k), "no such key (known here: " + known + ")", kv.first);
      }
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

constexpr double kDeg = M_PI / 180.0;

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
  m.finish();
}

void read_noise(MapReader m, ImuChannelNoise& n, const char* unit) {
  n.bias = m.vector3("bias", n.bias, unit);
  n.noise_std = m.number("noise_std", n.noise_std, 0.0, 1e3, unit);
  n.lsb = m.number("lsb", n.lsb, 0.0, 1e3, unit);
  m.finish();
}

void read_sensors(MapReader m, Scenario& s) {
  {
    MapReader imu = m.map("imu");
    s.imu_enabled = imu.boolean("enabled", true);
    s.imu.rate_hz = imu.number("rate_hz", 0.0, 0.0, 1000.0, "Hz");
    s.imu.accel1_B_m = imu.vector3("accel1_B_m", s.imu.accel1_B_m, "m");
    s.imu.accel2_B_m = imu.vector3("accel2_B_m", s.imu.accel2_B_m, "m");
    s.imu.field_W_T = imu.vector3("field_W_T", s.imu.field_W_T, "T");
    read_noise(imu.map("gyro"), s.imu.gyro, "rad/s");
    read_noise(imu.map("accel"), s.imu.accel, "m/s^2");
    read_noise(imu.map("mag"), s.imu.mag, "T");
    imu.finish();
  }
  for (MapReader l : m.list_of_maps("lidars")) {
    const std::string model = l.choice("model", "urg04lx", {"urg04lx", "plds"});
    LidarConfig c = model == "plds" ? plds_config() : urg04lx_config();
    c.rate_hz = l.number("rate_hz", c.rate_hz, 0.1, 100.0, "Hz");
    c.range_max_m = l.number("range_max_m", c.range_max_m, 0.1, 30.0, "m");
    c.noise_std_m = l.number("noise_std_m", c.noise_std_m, 0.0, 1.0, "m");
    c.dropout = l.number("dropout", c.dropout, 0.0, 1.0, "probability");
    c.mount_B_m = l.vector3("mount_B_m", c.mount_B_m, "m");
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

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  }
  if (!root || root.IsNull()) {
    // An empty file is a mistake (a wrong path, a truncated copy), not "all defaults".
    throw ScenarioError(source + ": key '(top level)': expected a mapping of keys to values, " +
                        "got an empty document");
  }
  Scenario s;
  s.source = source;
  MapReader top(root, "", source);
  s.name = top.text("name", "unnamed");
  s.duration_s = top.number("duration_s", s.duration_s, 0.001, 86400.0, "s");
  s.seed = static_cast<uint64_t>(top.integer("seed", 1, 0, INT64_MAX));
  s.start_xyz_m = top.vector3("start_xyz_m", s.start_xyz_m, "m");
  s.start_yaw_rad = top.number("start_yaw_deg", 0.0, -180.0, 180.0, "degrees") * kDeg;
  read_terrain(top.map("terrain"), s);
  for (MapReader b : top.list_of_maps("obstacles")) {
    BoxObstacle o;
    const Eigen::Vector3d size = b.vector3("size_m", Eigen::Vector3d(0.1, 0.1, 0.1), "m");
    const Eigen::Vector3d pos = b.vector3("position_m", Eigen::Vector3d(0.5, 0, 0.05), "m");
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
    c.quickstep = p.choice("stepper", "exact", {"quickstep", "exact"}) == "quickstep";
    c.iterations = static_cast<int>(p.integer("iterations", c.iterations, 1, 1000));
    c.friction = p.number("friction", c.friction, 0.0, 10.0, "Coulomb coefficient");
    c.contact_erp = p.number("contact_erp", c.contact_erp, 0.0, 1.0, "ERP");
    c.contact_cfm = p.number("contact_cfm", c.contact_cfm, 0.0, 1.0, "CFM");
    c.armature_kgm2 = p.number("armature_kgm2", c.armature_kgm2, 0.0, 1.0, "kg m^2");
    c.sticking_feet = p.boolean("sticking_feet", c.sticking_feet);
    p.finish();
  }
  for (MapReader d : top.list_of_maps("disturbances")) {
    Disturbance x;
    x.time_s = d.number("time_s", 0.0, 0.0, 86400.0, "s");
    x.duration_s = d.number("duration_s", 0.0, 0.0, 86400.0, "s");
    x.force_W_N = d.vector3("force_N", Eigen::Vector3d::Zero(), "N, world frame");
    x.impulse_W_Ns = d.vector3("impulse_Ns", Eigen::Vector3d::Zero(), "N s, world frame");
    x.point_B_m = d.vector3("point_B_m", Eigen::Vector3d::Zero(), "m, trunk frame");
    d.finish();
    s.world.disturbances.push_back(x);
  }
  {
    MapReader c = top.map("controller");
    StandControllerConfig& k = s.controller;
    s.controller_type = c.choice("type", s.controller_type, {"stand", "lower_brain"});
    // Ranges and units from the parameter table's `stand` group (stand.toml).
    k.sit_s = c.param("sit_s", "stand.sit_s", k.sit_s);
    k.rise_s = c.param("rise_s", "stand.rise_s", k.rise_s);
    k.sit_height_m = c.param("sit_height_m", "stand.sit_height_m", k.sit_height_m);
    k.stand_height_m = c.param("stand_height_m", "stand.stand_height_m", k.stand_height_m);
    k.foot_radius_m = c.param("foot_radius_m", "stand.foot_radius_m", k.foot_radius_m);
    c.finish();
  }
  for (MapReader c : top.list_of_maps("commands")) {
    CommandSegment seg;
    seg.time_s = c.number("time_s", 0.0, 0.0, 86400.0, "s");
    seg.gait = c.choice("gait", "walk", {"walk", "trot"});
    seg.speed_mps = c.number("speed_mps", 0.0, -1.0, 1.0, "m/s");
    seg.turn_radps = c.number("turn_radps", 0.0, -3.0, 3.0, "rad/s");
    c.finish();
    s.commands.push_back(seg);
  }
  read_sensors(top.map("sensors"), s);
  s.faults = parse_faults(top.child("faults"), source);
  {
    MapReader g = top.map("log");
    s.truth_rate_hz = g.number("truth_rate_hz", s.truth_rate_hz, 1.0, 1000.0, "Hz");
    g.finish();
  }
  top.finish();
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ScenarioError(path + ": cannot open the scenario file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path);
}

}  // namespace bluefoot::sim
