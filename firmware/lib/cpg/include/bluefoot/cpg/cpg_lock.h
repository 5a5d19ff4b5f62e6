// Measuring phase locking from a recorded run of the CPG (tests, tools/bluefoot cpg). Works on
// arrays the caller owns; no heap.
//
// Offsets: for each sample, phi_i - phi_FL from the oscillator phases atan2(y2, y1)/2pi,
// unwrapped over time, then averaged over a trailing window of one stride period. With duty
// factor beta != 0.5 the oscillators turn faster in swing than in stance, so the instantaneous
// atan2 difference of two legs swings within each cycle; its mean over one cycle is exactly the
// time lag between them (the periodic part averages out), i.e. the touch-down phase relative to
// FL. For beta = 0.5 the window changes nothing once locked.
// Lock time: the first time after which every windowed offset stays within `tolerance` of its
// value at the end of the run (a conservative figure: the window trails by one period).
#pragma once

#include <cmath>

#include "bluefoot/cpg/cpg.h"

namespace bluefoot {
namespace cpg {

template <typename T>
struct LockResultT {
  T offsets[kLegs];  ///< settled phase offsets relative to FL, in [0, 1) (offsets[0] = 0)
  T lock_time_s;     ///< from the first analysed sample [s]
  bool locked;       ///< within tolerance from lock_time_s to the end, at least two windows
};

/// Unwraps phi_i - phi_FL of sample k given the unwrapped value of sample k-1.
template <typename T>
T cpg_unwrap_offset(T previous, T raw01) {
  return previous + detail::wrap_half(raw01 - previous);
}

/// Analyses n samples (sample k: phases[k][leg] in [0, 1), taken every dt seconds) with a
/// trailing window of `window` samples (one stride period). work: caller storage of n * kLegs
/// values (the windowed offsets). Needs n > window >= 1.
template <typename T>
LockResultT<T> cpg_lock_analysis(const T (*phases)[kLegs], int n, T dt, int window, T tolerance,
                                 T (*work)[kLegs]) {
  LockResultT<T> res{};
  res.locked = false;
  res.lock_time_s = T(-1);
  if (n <= window || window < 1) {
    return res;
  }
  // Unwrapped offsets, then their trailing mean (running sum, one pass).
  T unwrapped[kLegs];
  T sum[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    unwrapped[i] = detail::wrap01(phases[0][i] - phases[0][0]);
    sum[i] = T(0);
  }
  // The running sum needs the unwrapped value of the sample leaving the window: keep them in
  // work[] first, then overwrite work[k] with the mean (work[k - window] is read before).
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < kLegs; ++i) {
      if (k > 0) {
        unwrapped[i] = cpg_unwrap_offset(unwrapped[i], detail::wrap01(phases[k][i] - phases[k][0]));
      }
      work[k][i] = unwrapped[i];
    }
  }
  // Means from the back so that work[k - window + 1 .. k] still hold unwrapped values.
  for (int i = 0; i < kLegs; ++i) {
    for (int k = n - window; k < n; ++k) {
      sum[i] += work[k][i];
    }
  }
  for (int k = n - 1; k >= window - 1; --k) {
    for (int i = 0; i < kLegs; ++i) {
      const T mean = sum[i] / static_cast<T>(window);
      if (k - window >= 0) {
        sum[i] += work[k - window][i] - work[k][i];
      }
      work[k][i] = mean;
    }
  }
  T fin[kLegs];
  for (int i = 0; i < kLegs; ++i) {
    fin[i] = work[n - 1][i];
    res.offsets[i] = detail::wrap01(fin[i]);
  }
  // Walk back from the end while every offset stays within tolerance.
  int first = n;
  for (int k = n - 1; k >= window - 1; --k) {
    bool inside = true;
    for (int i = 0; i < kLegs; ++i) {
      inside = inside && std::fabs(detail::wrap_half(work[k][i] - fin[i])) <= tolerance;
    }
    if (!inside) {
      break;
    }
    first = k;
  }
  // Locked: inside the tolerance for at least the last two windows (two stride periods).
  res.lock_time_s = static_cast<T>(first) * dt;
  res.locked = first <= n - 1 - 2 * window;
  return res;
}

}  // namespace cpg
}  // namespace bluefoot
