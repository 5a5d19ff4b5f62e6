// The `faults:` key of a scenario (docs/simulator.md "Fault injection"): per-link bit errors,
// byte drops and cut windows, per-servo silent windows and corrupted replies.
//
//   faults:
//     links: [{link: gs_tm4c, bit_error_rate: 1e-4, drop_rate: 0.01, cut_s: [[5, 7]]}]
//     servos: [{id: 7, silent_s: [[3, 4]], corrupt_rate: 0.001}]
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bluefoot::sim {

/// Link names of the `link:` key, each one direction of a Table 2 line.
inline constexpr std::array<const char*, 7> kFaultLinkNames{
    {"gs_tm4c", "tm4c_gs", "tm4c_rm48", "rm48_tm4c", "rm48_odroid", "odroid_rm48", "servo_bus"}};

using TimeWindow = std::pair<double, double>;  ///< [from, to) in simulated seconds

struct LinkFaults {
  std::string link;               ///< one of kFaultLinkNames
  double bit_error_rate = 0.0;    ///< per data bit
  double drop_rate = 0.0;         ///< per byte
  std::vector<TimeWindow> cut_s;  ///< every byte inside a window is lost
};

struct ServoFaults {
  int id = 1;                        ///< servo id 1..16 (joint id - 1)
  std::vector<TimeWindow> silent_s;  ///< the servo does not answer inside a window
  double corrupt_rate = 0.0;         ///< probability that one byte of a reply is damaged
};

struct FaultsConfig {
  std::vector<LinkFaults> links;
  std::vector<ServoFaults> servos;

  /// The entry for `link` (the last one if listed twice is refused by the parser), or nullptr.
  const LinkFaults* link(const std::string& name) const;
  const ServoFaults* servo(int id) const;
  bool empty() const { return links.empty() && servos.empty(); }
};

class MapReader;

/// Parses the value of `faults:` (an absent key: no faults) with the scenario's own reader, so
/// every value is range-checked and every key known. Throws ScenarioError
/// "<source>: key 'faults.links[0].link': expected ..., got '...' (line N)".
FaultsConfig parse_faults(MapReader faults);

/// True if `t_s` lies inside one of `windows`.
bool in_window(const std::vector<TimeWindow>& windows, double t_s);

}  // namespace bluefoot::sim
