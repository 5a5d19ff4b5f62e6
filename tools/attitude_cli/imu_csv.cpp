#include "imu_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

namespace bluefoot::tools {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0;
  size_t b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r' || s[a] == '"')) {
    ++a;
  }
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r' || s[b - 1] == '"')) {
    --b;
  }
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      f.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return f;
}

/// A whole field as a double (nan and inf accepted: the filter counts and rejects them).
bool parse_number(const std::string& s, double* v) {
  if (s.empty()) {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

std::string where(const std::string& name, size_t line, size_t col, const std::string& col_name) {
  return name + ":" + std::to_string(line) + ":" + std::to_string(col + 1) + " (column '" +
         col_name + "'): ";
}

}  // namespace

bool parse_imu_csv(const std::string& text, const std::string& name, bool need_t, ImuRecording* out,
                   std::string* error) {
  out->rows.clear();
  size_t pos = 0;
  size_t line_no = 0;
  std::vector<std::string> header;
  // Column name -> index in the header; the wanted quantities in a fixed order.
  const char* kNames[16] = {"t",   "gx",  "gy", "gz", "ax", "ay", "az", "a2x",
                            "a2y", "a2z", "mx", "my", "mz", "",   "",   ""};
  int col[13];
  for (int& c : col) {
    c = -1;
  }
  double t_prev = -INFINITY;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      nl = text.size();
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (trim(line).empty()) {
      if (pos > text.size()) {
        break;
      }
      continue;  // blank lines (a trailing newline) carry nothing
    }
    const std::vector<std::string> f = split(line);
    if (header.empty()) {
      header = f;
      std::map<std::string, int> seen;
      for (size_t i = 0; i < f.size(); ++i) {
        if (seen.count(f[i]) != 0U && !f[i].empty()) {
          *error = where(name, line_no, i, f[i]) + "duplicate column name";
          return false;
        }
        seen[f[i]] = static_cast<int>(i);
      }
      for (int k = 0; k < 13; ++k) {
        auto it = seen.find(kNames[k]);
        col[k] = it == seen.end() ? -1 : it->second;
      }
      out->has_t = col[0] >= 0;
      for (int k = (need_t ? 0 : 1); k < 7; ++k) {
        if (col[k] < 0) {
          *error = name + ":" + std::to_string(line_no) + ": missing column '" + kNames[k] +
                   "' (the header needs t, gx, gy, gz, ax, ay, az)";
          return false;
        }
      }
      for (int g : {7, 10}) {
        const int n = (col[g] >= 0) + (col[g + 1] >= 0) + (col[g + 2] >= 0);
        if (n != 0 && n != 3) {
          const int miss = col[g] < 0 ? g : (col[g + 1] < 0 ? g + 1 : g + 2);
          *error = name + ":" + std::to_string(line_no) + ": missing column '" + kNames[miss] +
                   "' (" + (g == 7 ? "a2x a2y a2z" : "mx my mz") + " come together)";
          return false;
        }
      }
      out->has_accel2 = col[7] >= 0;
      out->has_mag = col[10] >= 0;
      continue;
    }
    if (f.size() != header.size()) {
      const size_t c = f.size() < header.size() ? f.size() : header.size();
      *error = where(name, line_no, c, c < header.size() ? header[c] : std::string("?")) +
               "expected " + std::to_string(header.size()) + " fields, found " +
               std::to_string(f.size());
      return false;
    }
    ImuRow r;
    double v[13] = {};
    for (int k = 0; k < 13; ++k) {
      if (col[k] < 0) {
        continue;
      }
      const size_t c = static_cast<size_t>(col[k]);
      if (!parse_number(f[c], &v[k])) {
        *error = where(name, line_no, c, header[c]) + "not a number: '" + f[c] + "'";
        return false;
      }
    }
    if (col[0] >= 0) {
      const size_t c = static_cast<size_t>(col[0]);
      if (!std::isfinite(v[0])) {
        *error = where(name, line_no, c, "t") + "time must be finite";
        return false;
      }
      if (v[0] < t_prev) {
        *error = where(name, line_no, c, "t") + "time goes backwards (" + f[c] + " after " +
                 std::to_string(t_prev) + ")";
        return false;
      }
      t_prev = v[0];
    }
    r.t_s = v[0];
    for (int i = 0; i < 3; ++i) {
      r.gyro[static_cast<size_t>(i)] = v[1 + i];
      r.accel[static_cast<size_t>(i)] = v[4 + i];
      r.accel2[static_cast<size_t>(i)] = v[7 + i];
      r.mag[static_cast<size_t>(i)] = v[10 + i];
    }
    out->rows.push_back(r);
    if (pos > text.size()) {
      break;
    }
  }
  if (header.empty()) {
    *error = name + ":1: empty file (a header row is needed)";
    return false;
  }
  if (out->rows.empty()) {
    *error = name + ":" + std::to_string(line_no) + ": no data rows after the header";
    return false;
  }
  return true;
}

}  // namespace bluefoot::tools
