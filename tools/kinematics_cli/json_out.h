// A very small JSON writer for the kinematics command line (host only): numbers with enough
// digits to round-trip a float32 or double, arrays of vectors.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bluefoot/kinematics/types.h"

namespace bluefoot::cli {

/// The shortest text that reads back as the same number: a float32 value prints as "0.065", not
/// "0.0649999976". NaN and inf print as null (JSON has neither).
inline std::string num(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  const bool is_float = static_cast<double>(static_cast<float>(v)) == v;
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    const double back = std::strtod(buf, nullptr);
    if (is_float ? static_cast<float>(back) == static_cast<float>(v) : back == v) {
      break;
    }
  }
  return buf;
}

template <typename T>
std::string vec(const Vec3T<T>& v) {
  return "[" + num(static_cast<double>(v(0))) + ", " + num(static_cast<double>(v(1))) + ", " +
         num(static_cast<double>(v(2))) + "]";
}

template <typename T>
std::string arr(const T* v, int n) {
  std::string s = "[";
  for (int k = 0; k < n; ++k) {
    s += (k ? ", " : "") + num(static_cast<double>(v[k]));
  }
  return s + "]";
}

inline std::string key(const char* k) {
  return std::string("\"") + k + "\": ";
}

}  // namespace bluefoot::cli
