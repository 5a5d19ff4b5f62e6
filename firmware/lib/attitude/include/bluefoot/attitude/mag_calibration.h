// Hard- and soft-iron calibration of a magnetometer from its own readings: a least-squares fit of
// an axis-aligned ellipsoid A x^2 + B y^2 + C z^2 + D x + E y + F z + G = 0 (x = m - origin,
// for conditioning; |(A..G)| = 1: the eigenvector of the smallest eigenvalue of the 7x7 scatter
// matrix) accumulated sample by sample in fixed storage, solved once. Gives offset c and per-axis
// gains k with k .* (m - c) on the unit sphere; refused when the readings do not cover enough
// directions or the fit is implausible. Units are arbitrary.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cstdint>

#include "bluefoot/attitude/rotation_math.h"

namespace bluefoot::attitude {

template <typename T>
struct MagCalibrationT {
  Vec3T<T> offset = Vec3T<T>::Zero();  ///< hard-iron offset, input units
  Vec3T<T> gain = Vec3T<T>::Ones();    ///< per-axis gain to a unit field [1/input unit]
  T norm_spread_before = T(0);         ///< std/mean of |m| raw
  T norm_spread_after = T(0);          ///< std of |calibrated m| (mean 1)
  T coverage = T(0);  ///< smallest eigenvalue of the directions' second moment (1/3: all round)
};

template <typename T>
struct MagFitT {
  Eigen::Matrix<T, 7, 7> scatter = Eigen::Matrix<T, 7, 7>::Zero();
  Vec3T<T> origin = Vec3T<T>::Zero();  ///< centring point: the first sample unless preset
  bool origin_set = false;             ///< origin given (e.g. the readings' mean, offline)
  uint32_t n = 0;
};

/// Centres the fit on `origin` (best: the readings' mean; the algebraic fit is ill-posed when
/// the origin lies on the ellipsoid). Call before the first mag_fit_add.
template <typename T>
void mag_fit_set_origin(MagFitT<T>& fit, const Vec3T<T>& origin) {
  fit.origin = origin;
  fit.origin_set = true;
}

template <typename T>
void mag_fit_add(MagFitT<T>& fit, const Vec3T<T>& m) {
  if (!all_finite(m)) {
    return;
  }
  if (fit.n == 0 && !fit.origin_set) {
    fit.origin = m;
  }
  const Vec3T<T> x = m - fit.origin;
  Eigen::Matrix<T, 7, 1> a;
  a << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), x.x(), x.y(), x.z(), T(1);
  fit.scatter += a * a.transpose();
  ++fit.n;
}

/// Solves the fit. False (and `out` untouched) when it is degenerate: too few samples, not an
/// ellipsoid, gains more than 3:1 apart.
template <typename T>
bool mag_fit_solve(const MagFitT<T>& fit, MagCalibrationT<T>* out) {
  if (fit.n < 50) {
    return false;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<T, 7, 7>> es(fit.scatter);
  Eigen::Matrix<T, 7, 1> p = es.eigenvectors().col(0);  // eigenvalues ascend
  if (p[0] < T(0)) {
    p = -p;
  }
  if (!p.allFinite() || !(p[0] > T(0) && p[1] > T(0) && p[2] > T(0))) {
    return false;
  }
  // A (x - c)^2 + B (y - c)^2 + C (z - c)^2 = g.
  Vec3T<T> c;
  T g = -p[6];
  for (int i = 0; i < 3; ++i) {
    c[i] = -p[3 + i] / (T(2) * p[i]);
    g += p[i] * c[i] * c[i];
  }
  if (!(g > T(0))) {
    return false;
  }
  Vec3T<T> k;
  for (int i = 0; i < 3; ++i) {
    k[i] = std::sqrt(p[i] / g);  // 1 / semi-axis
  }
  if (k.maxCoeff() > T(3) * k.minCoeff()) {
    return false;
  }
  out->offset = c + fit.origin;
  out->gain = k;
  return true;
}

/// The same readings fitted with a sphere (hard iron only, one gain): 4 unknowns, well posed
/// when the readings turn about fewer axes than the ellipsoid needs. From the ellipsoid's
/// scatter: a_s = (x^2 + y^2 + z^2, x, y, z, 1) = M a.
template <typename T>
bool mag_fit_solve_sphere(const MagFitT<T>& fit, MagCalibrationT<T>* out) {
  if (fit.n < 50) {
    return false;
  }
  Eigen::Matrix<T, 5, 7> M = Eigen::Matrix<T, 5, 7>::Zero();
  M(0, 0) = M(0, 1) = M(0, 2) = T(1);
  for (int i = 0; i < 4; ++i) {
    M(1 + i, 3 + i) = T(1);
  }
  const Eigen::Matrix<T, 5, 5> S = M * fit.scatter * M.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<T, 5, 5>> es(S);
  Eigen::Matrix<T, 5, 1> p = es.eigenvectors().col(0);
  if (p[0] < T(0)) {
    p = -p;
  }
  if (!p.allFinite() || !(p[0] > T(0))) {
    return false;
  }
  Vec3T<T> c;
  T g = -p[4];
  for (int i = 0; i < 3; ++i) {
    c[i] = -p[1 + i] / (T(2) * p[0]);
    g += p[0] * c[i] * c[i];
  }
  if (!(g > T(0))) {
    return false;
  }
  out->offset = c + fit.origin;
  out->gain = Vec3T<T>::Constant(std::sqrt(p[0] / g));
  return true;
}

/// Spread of the norm and coverage of directions of `n` readings under calibration `cal`, to
/// judge whether a fit helps (the caller passes the readings again).
template <typename T>
struct MagSpreadT {
  T sum = T(0), sum2 = T(0), raw_sum = T(0), raw_sum2 = T(0);
  Mat3T<T> dirs = Mat3T<T>::Zero();
  uint32_t n = 0;
};

template <typename T>
void mag_spread_add(MagSpreadT<T>& s, const MagCalibrationT<T>& cal, const Vec3T<T>& m) {
  if (!all_finite(m)) {
    return;
  }
  const Vec3T<T> u = cal.gain.cwiseProduct(m - cal.offset);
  const T r = u.norm();
  const T raw = m.norm();
  s.sum += r;
  s.sum2 += r * r;
  s.raw_sum += raw;
  s.raw_sum2 += raw * raw;
  if (r > T(0)) {
    s.dirs += (u / r) * (u / r).transpose();
  }
  ++s.n;
}

/// Fills the spread and coverage fields of `cal` from `s`.
template <typename T>
void mag_spread_finish(const MagSpreadT<T>& s, MagCalibrationT<T>* cal) {
  if (s.n == 0) {
    return;
  }
  const T n = static_cast<T>(s.n);
  const T mean = s.sum / n;
  const T raw_mean = s.raw_sum / n;
  const T var = s.sum2 / n - mean * mean;
  const T raw_var = s.raw_sum2 / n - raw_mean * raw_mean;
  cal->norm_spread_after = std::sqrt(var > T(0) ? var : T(0)) / mean;
  cal->norm_spread_before = std::sqrt(raw_var > T(0) ? raw_var : T(0)) / raw_mean;
  const Eigen::SelfAdjointEigenSolver<Mat3T<T>> es(s.dirs / n);
  cal->coverage = es.eigenvalues().minCoeff();
}

}  // namespace bluefoot::attitude
