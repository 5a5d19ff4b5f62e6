#include "scenario/faults.h"

#include "bluefoot/robot_model/robot_model.h"
#include "scenario/map_reader.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {

const LinkFaults* FaultsConfig::link(const std::string& name) const {
  for (const LinkFaults& l : links) {
    if (l.link == name) {
      return &l;
    }
  }
  return nullptr;
}

const ServoFaults* FaultsConfig::servo(int id) const {
  for (const ServoFaults& s : servos) {
    if (s.id == id) {
      return &s;
    }
  }
  return nullptr;
}

bool in_window(const std::vector<TimeWindow>& windows, double t_s) {
  for (const TimeWindow& w : windows) {
    if (t_s >= w.first && t_s < w.second) {
      return true;
    }
  }
  return false;
}

FaultsConfig parse_faults(MapReader faults) {
  FaultsConfig f;
  const std::vector<std::string> names(kFaultLinkNames.begin(), kFaultLinkNames.end());
  for (MapReader e : faults.list_of_maps("links")) {
    LinkFaults l;
    l.link = e.choice("link", "", names);
    e.require(!l.link.empty(), "link", "the link's name");
    e.require(f.link(l.link) == nullptr, "link", "each link listed once");
    l.bit_error_rate = e.number("bit_error_rate", 0.0, 0.0, 1.0, "probability");
    l.drop_rate = e.number("drop_rate", 0.0, 0.0, 1.0, "probability");
    l.cut_s = e.intervals("cut_s", 0.0, kMaxDuration_s, "s");
    e.finish();
    f.links.push_back(l);
  }
  for (MapReader e : faults.list_of_maps("servos")) {
    ServoFaults sv;
    sv.id = static_cast<int>(e.integer("id", 0, 1, kJointCount));
    e.require(sv.id != 0, "id", "a servo id, an integer in [1, 16]");
    e.require(f.servo(sv.id) == nullptr, "id", "each servo listed once");
    sv.silent_s = e.intervals("silent_s", 0.0, kMaxDuration_s, "s");
    sv.corrupt_rate = e.number("corrupt_rate", 0.0, 0.0, 1.0, "probability");
    e.finish();
    f.servos.push_back(sv);
  }
  faults.finish();
  return f;
}

}  // namespace bluefoot::sim
