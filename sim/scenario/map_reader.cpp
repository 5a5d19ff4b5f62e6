#include "scenario/map_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "bluefoot/params/param_table.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {

namespace {

// A value echoed in an error message: at most this many bytes of it.
constexpr size_t kEchoBytes = 80;

double decimal_of(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", static_cast<double>(v));
  return std::strtod(buf, nullptr);
}

bool is_decimal_integer(const std::string& t) {
  size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (i >= t.size()) {
    return false;
  }
  if (t[i] == '0') {
    return i + 1 == t.size();  // "0" alone; "010" is not decimal
  }
  for (; i < t.size(); ++i) {
    if (t[i] < '0' || t[i] > '9') {
      return false;
    }
  }
  return true;
}

}  // namespace

MapReader::MapReader(const YAML::Node& node, std::string path, const std::string& source)
    : node_(node), path_(std::move(path)), source_(source) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    fail(path_.empty() ? std::string("(top level)") : path_, "a mapping of keys to values", node_);
  }
  if (!node_ || !node_.IsMap()) {
    return;
  }
  // yaml-cpp keeps both entries of a key written twice and a lookup finds only the first: the
  // second (and anything wrong in it) would be ignored without a word.
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      fail(path_.empty() ? std::string("(top level)") : path_, "keys that are plain text",
           kv.first);
    }
    if (!seen.insert(kv.first.Scalar()).second) {
      fail(key_path(kv.first.Scalar()), "each key once (it is given twice)", kv.first);
    }
  }
}

void MapReader::fail(const std::string& key, const std::string& what, const YAML::Node& got) const {
  std::ostringstream os;
  os << source_ << ": key '" << key << "': expected " << what << ", got ";
  if (!got || got.IsNull()) {
    os << "nothing";
  } else if (got.IsScalar()) {
    const std::string& v = got.Scalar();
    os << "'" << v.substr(0, kEchoBytes) << (v.size() > kEchoBytes ? "..." : "") << "'";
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

std::string MapReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

// Lookups go through a const node: yaml-cpp's non-const operator[] would add the key.
YAML::Node MapReader::child(const std::string& key) {
  used_.insert(key);
  const YAML::Node& n = node_;
  if (!n || !n.IsMap()) {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return n[key];
}

double MapReader::number(const std::string& key, double def, double lo, double hi,
                         const char* unit) {
  YAML::Node n = child(key);
  if (!n) {
    return def;
  }
  std::ostringstream what;
  what << "a number (" << unit << ") in [" << lo << ", " << hi << "]";
  double v = 0.0;
  if (!n.IsScalar()) {
    fail(key_path(key), what.str(), n);
  }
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

double MapReader::param(const std::string& key, const char* param, double def) {
  const params::ParamInfo* row = params::param_find(param);
  if (row == nullptr) {
    throw ScenarioError(std::string("internal: no parameter ") + param);
  }
  // The float32 row's bounds as the decimal the schema wrote (0.3f is 0.30000001..., and a
  // scenario's 0.3 must still be accepted): float32 holds 7 significant digits.
  return number(key, def, decimal_of(row->min), decimal_of(row->max), row->unit);
}

int64_t MapReader::integer(const std::string& key, int64_t def, int64_t lo, int64_t hi) {
  YAML::Node n = child(key);
  if (!n) {
    return def;
  }
  std::ostringstream what;
  what << "a decimal integer in [" << lo << ", " << hi << "]";
  if (!n.IsScalar() || !is_decimal_integer(n.Scalar())) {
    fail(key_path(key), what.str(), n);
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(n.Scalar().c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi) {
    fail(key_path(key), what.str(), n);
  }
  return static_cast<int64_t>(v);
}

bool MapReader::boolean(const std::string& key, bool def) {
  YAML::Node n = child(key);
  if (!n) {
    return def;
  }
  if (!n.IsScalar()) {
    fail(key_path(key), "true or false", n);
  }
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key_path(key), "true or false", n);
  }
}

std::string MapReader::choice(const std::string& key, const std::string& def,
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

std::string MapReader::text(const std::string& key, const std::string& def) {
  YAML::Node n = child(key);
  if (!n) {
    return def;
  }
  if (!n.IsScalar()) {
    fail(key_path(key), "a text", n);
  }
  return n.Scalar();
}

std::vector<std::pair<std::string, double>> MapReader::params(const std::string& key,
                                                              const char* group) {
  std::vector<std::pair<std::string, double>> out;
  YAML::Node n = child(key);
  if (!n) {
    return out;
  }
  if (!n.IsMap()) {
    fail(key_path(key), "a mapping of parameter names to values", n);
  }
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    const std::string full =
        name.find('.') == std::string::npos ? std::string(group) + "." + name : name;
    const params::ParamInfo* info = params::param_find(full.c_str());
    if (info == nullptr) {
      fail(key_path(key) + "." + name, "a parameter of the table (docs/parameters.md)", kv.first);
    }
    double v = 0.0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, v) ||
        !params::param_in_range(*info, static_cast<float>(v))) {
      fail(key_path(key) + "." + name,
           "a value in [" + std::to_string(info->min) + ", " + std::to_string(info->max) + "] " +
               info->unit,
           kv.second);
    }
    out.emplace_back(full, v);
  }
  return out;
}

template <int N>
Eigen::Matrix<double, N, 1> MapReader::vector_n(const std::string& key,
                                                const Eigen::Matrix<double, N, 1>& def, double lo,
                                                double hi, const char* unit) {
  YAML::Node n = child(key);
  if (!n) {
    return def;
  }
  std::ostringstream what;
  what << "a list of " << N << " numbers (" << unit << ") in [" << lo << ", " << hi << "]";
  if (!n.IsSequence() || n.size() != static_cast<size_t>(N)) {
    fail(key_path(key), what.str(), n);
  }
  Eigen::Matrix<double, N, 1> v;
  for (size_t i = 0; i < static_cast<size_t>(N); ++i) {
    const YAML::Node e = n[i];
    double x = 0.0;
    if (!e.IsScalar()) {
      fail(key_path(key), what.str(), e);
    }
    try {
      x = e.as<double>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), what.str(), e);
    }
    if (!std::isfinite(x) || x < lo || x > hi) {
      fail(key_path(key), what.str(), e);
    }
    v[static_cast<Eigen::Index>(i)] = x;
  }
  return v;
}

Eigen::Vector3d MapReader::vector3(const std::string& key, const Eigen::Vector3d& def, double lo,
                                   double hi, const char* unit) {
  return vector_n<3>(key, def, lo, hi, unit);
}

Eigen::Vector2d MapReader::vector2(const std::string& key, const Eigen::Vector2d& def, double lo,
                                   double hi, const char* unit) {
  return vector_n<2>(key, def, lo, hi, unit);
}

std::vector<std::pair<double, double>> MapReader::intervals(const std::string& key, double lo,
                                                            double hi, const char* unit) {
  YAML::Node n = child(key);
  std::vector<std::pair<double, double>> out;
  if (!n) {
    return out;
  }
  std::ostringstream what;
  what << "a list of [FROM, TO] pairs (" << unit << ") with " << lo << " <= FROM < TO <= " << hi;
  if (!n.IsSequence()) {
    fail(key_path(key), what.str(), n);
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = key_path(key) + "[" + std::to_string(i) + "]";
    const YAML::Node e = n[i];
    if (!e.IsSequence() || e.size() != 2) {
      fail(path, what.str(), e);
    }
    double v[2] = {0.0, 0.0};
    for (size_t j = 0; j < 2; ++j) {
      if (!e[j].IsScalar()) {
        fail(path, what.str(), e[j]);
      }
      try {
        v[j] = e[j].as<double>();
      } catch (const YAML::Exception&) {
        fail(path, what.str(), e[j]);
      }
      if (!std::isfinite(v[j]) || v[j] < lo || v[j] > hi) {
        fail(path, what.str(), e[j]);
      }
    }
    if (!(v[0] < v[1])) {
      fail(path, what.str(), e);
    }
    out.emplace_back(v[0], v[1]);
  }
  return out;
}

void MapReader::require(bool ok, const std::string& key, const std::string& what) const {
  if (ok) {
    return;
  }
  const YAML::Node& n = node_;
  fail(key_path(key), what, n && n.IsMap() ? n[key] : YAML::Node());
}

MapReader MapReader::map(const std::string& key) {
  return MapReader(child(key), key_path(key), source_);
}

std::vector<MapReader> MapReader::list_of_maps(const std::string& key) {
  YAML::Node n = child(key);
  std::vector<MapReader> out;
  if (!n) {
    return out;
  }
  if (!n.IsSequence()) {
    fail(key_path(key), "a list of mappings", n);
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = key_path(key) + "[" + std::to_string(i) + "]";
    const YAML::Node e = n[i];
    if (!e || e.IsNull()) {
      fail(path, "a mapping (an empty entry is not all defaults)", e);
    }
    out.emplace_back(e, path, source_);
  }
  return out;
}

void MapReader::finish() const {
  if (!node_ || !node_.IsMap()) {
    return;
  }
  for (const auto& kv : node_) {
    const std::string& k = kv.first.Scalar();  // plain text: checked when the map was opened
    if (used_.count(k) == 0) {
      std::string known;
      for (const auto& u : used_) {
        known += (known.empty() ? "" : ", ") + u;
      }
      fail(key_path(k), "no such key (known here: " + known + ")", kv.first);
    }
  }
}

}  // namespace bluefoot::sim
