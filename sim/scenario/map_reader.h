// Reading one YAML mapping of a scenario with every check in one place: each value against its
// range, every key known (a typo is an error), no key twice, no empty list entry, integers in
// decimal only. A bad value throws ScenarioError("<source>: key '<a.b>': expected <what>, got
// <value> (line N)"); the command-line overrides go through the same reader, so a value refused
// in a file is refused on the command line with the same words (scenario.h, apply_overrides).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <utility>

#include <Eigen/Core>

namespace bluefoot::sim {

class MapReader {
 public:
  /// `node` must be a mapping (or absent/null: every key then takes its default).
  MapReader(const YAML::Node& node, std::string path, const std::string& source);

  [[noreturn]] void fail(const std::string& key, const std::string& what,
                         const YAML::Node& got) const;
  std::string key_path(const std::string& key) const;

  /// A number in [lo, hi] (finite), `def` when the key is absent.
  double number(const std::string& key, double def, double lo, double hi, const char* unit);
  /// A key that is a row of the parameter table (`param` = "group.field"): its range and unit.
  double param(const std::string& key, const char* param, double def);
  /// An integer in [lo, hi], written in decimal without leading zeros ("010" and "0x10" are
  /// refused: YAML would read them as octal and hexadecimal, which nobody writing a seed means).
  int64_t integer(const std::string& key, int64_t def, int64_t lo, int64_t hi);
  bool boolean(const std::string& key, bool def);
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& options);
  std::string text(const std::string& key, const std::string& def);
  /// Every key of the mapping `key` as a parameter of the table (docs/parameters.md): the full
  /// name "group.field", or "field" of `group`; each value within its range.
  std::vector<std::pair<std::string, double>> params(const std::string& key, const char* group);
  /// Three numbers, each in [lo, hi].
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& def, double lo, double hi,
                          const char* unit);
  /// Two numbers, each in [lo, hi].
  Eigen::Vector2d vector2(const std::string& key, const Eigen::Vector2d& def, double lo, double hi,
                          const char* unit);

  /// A list of [FROM, TO] pairs with lo <= FROM < TO <= hi (time windows); empty when absent.
  std::vector<std::pair<double, double>> intervals(const std::string& key, double lo, double hi,
                                                   const char* unit);

  /// A condition between keys (checked after they were read): fails on `key` unless `ok`.
  void require(bool ok, const std::string& key, const std::string& what) const;

  MapReader map(const std::string& key);
  /// A list whose every entry is a mapping (an empty entry `~` is an error, not all defaults).
  std::vector<MapReader> list_of_maps(const std::string& key);
  /// Every key of the map must have been read: a typo is an error, not a silent default.
  void finish() const;

 private:
  YAML::Node child(const std::string& key);
  template <int N>
  Eigen::Matrix<double, N, 1> vector_n(const std::string& key,
                                       const Eigen::Matrix<double, N, 1>& def, double lo, double hi,
                                       const char* unit);

  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> used_;
};

}  // namespace bluefoot::sim
