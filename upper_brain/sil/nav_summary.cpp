#include "sil/nav_summary.h"

#include "firmware/firmware_rig.h"

namespace bluefoot::upper {

namespace {

nlohmann::ordered_json or_null(bool valid, double v) {
  return valid ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json nav_summary_json(const sim::Scenario& sc, const sim::RunSummary& r,
                                        const NavFigures& nav, const OdroidSilStats& up,
                                        sim::Simulation& s, double walked_s) {
  const auto& m = r.metrics;
  const bool user_stop = r.interrupted && !nav.goal_reached;
  nlohmann::ordered_json firmware;
  if (const sim::FirmwareRig* rig = s.firmware()) {
    const auto& c = rig->app().counters();
    firmware = {{"state", static_cast<int>(rig->app().state())},
                {"odroid_packets", c.odroid_packets},
                {"odroid_rejected", c.odroid_rejected},
                {"faults", c.faults},
                // Table 8's footholds (docs/gait.md, "Given footholds").
                {"footholds",
                 {{"given", c.footholds_given},
                  {"adopted", c.footholds_adopted},
                  {"far", c.footholds_far},
                  {"stale", c.footholds_stale},
                  {"unreachable", c.footholds_unreachable},
                  {"nonfinite", c.footholds_nonfinite}}}};
  }
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["interrupted"] = user_stop;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? m.sim_time_s / r.wall_time_s : 0.0;
  j["falls"] = m.falls;
  j["distance_m"] = m.distance_m;
  j["controller"] = sc.controller_type;
  j["obstacles"] = s.scenario().world.obstacles.size();
  j["goal_position_m"] = {sc.goal_xy_m->x(), sc.goal_xy_m->y()};
  j["goal_reached"] = nav.goal_reached;
  j["time_to_goal_s"] = or_null(nav.goal_reached, nav.time_to_goal_s);
  j["path_length_m"] = nav.path_length_m;
  j["shortest_path_m"] = or_null(nav.have_shortest, nav.shortest_path_m);
  j["spl"] = nav.spl;
  j["final_distance_m"] = nav.final_distance_m;
  j["min_distance_m"] = nav.min_distance_m;
  const double walked = walked_s > 0 ? walked_s : 1.0;
  j["upper"] = {
      {"cpu_s", up.cpu_s},
      {"cpu_share_one_core", up.cpu_s / walked},  // CPU per simulated second
      {"fuse_ms_per_scan", up.scans ? 1e3 * up.fuse_s / static_cast<double>(up.scans) : 0.0},
      {"vision_ms_per_frame", up.frames ? 1e3 * up.vision_s / static_cast<double>(up.frames) : 0.0},
      {"render_cpu_s", up.render_s},
      {"states", up.states},
      {"scans", up.scans},
      {"frames", up.frames},
      {"detections", up.detections},
      {"commands", up.commands},
      {"footholds", up.footholds},
      {"maps_published", up.maps},
      {"escapes", up.escapes},
      {"at_goal", up.at_goal},
      {"goal_estimate_m", {up.goal_est_x_m, up.goal_est_y_m}},
      {"pose_estimate", {up.pose_x_m, up.pose_y_m, up.pose_yaw_rad}},
      {"urg_opens", up.urg_opens},
      {"urg_scans", up.urg_scans},
      {"urg_parser_errors", up.urg_parser_errors},
      {"urg_timeouts", up.urg_timeouts},
      {"urg_sweeps", up.devices.sweeps},
      {"urg_bytes", up.devices.urg_bytes_out},
      {"link_states", up.link_states},
      {"link_rejected", up.link_rejected},
      {"commands_sent", up.commands_sent},
      {"rm48_bytes_refused", up.devices.rm48_refused}};
  j["firmware"] = firmware;
  return j;
}

}  // namespace bluefoot::upper
