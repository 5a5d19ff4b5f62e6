// The upper brain's end of the RM48 <-> ODROID serial link (thesis Tables 7 and 8; EXI framing,
// docs/protocol.md): bytes in -> trunk state samples (Rm48ToOdroid), commands -> bytes
// (OdroidToRm48). Plain structs in this header, the EXI codec behind it (its library carries the
// firmware's EIGEN_NO_MALLOC, which must not reach the PCL code, so no EXI header leaks out).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace bluefoot::upper {

/// One Rm48ToOdroid packet (Table 7), stamped with the robot time it arrived.
struct StateSample {
  double t_s = 0.0;
  std::array<float, 3> orientation_rad{};  ///< roll, pitch, yaw, world frame O_0
  std::array<float, 3> angular_rate_radps{};
  std::array<float, 3> trunk_position_m{};  ///< world frame, the RM48's leg odometry
  std::array<float, 12> foot_position_m{};  ///< body frame, legs 1..4
  uint8_t foot_contacts = 0;                ///< bit (leg - 1)
};

/// One OdroidToRm48 packet (Table 8).
struct UpperCommand {
  float forward_velocity_mps = 0.0f;
  float turning_rate_radps = 0.0f;
  std::array<float, 3> trunk_pose_rad{};
  std::array<float, 12> foothold_m{};  ///< world frame, legs 1..4; all 0 = none chosen
  std::array<float, 3> trunk_position_m{};
};

struct LinkCounters {
  uint64_t states = 0;
  uint64_t rejected_frames = 0;  ///< the decoder's rejections (CRC, length, NaN, ...)
  uint64_t other_types = 0;
  uint64_t commands_sent = 0;
  uint64_t commands_refused = 0;  ///< a NaN or infinite field: never sent
};

/// The RM48's side, for the simulated peer and the tests: decodes the commands the upper brain
/// sent.
class Rm48Peer {
 public:
  Rm48Peer();
  ~Rm48Peer();
  void receive(const uint8_t* data, size_t n, std::vector<UpperCommand>* out);
  uint64_t rejected() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class Rm48Link {
 public:
  Rm48Link();
  ~Rm48Link();
  /// Bytes from the RM48, received at robot time `t_s`; complete states are appended to `out`,
  /// stamped `state_period_s` apart back from t_s when one read held several (the RM48 sends at
  /// its 100 Hz control rate, thesis 3.1.1).
  void receive(const uint8_t* data, size_t n, double t_s, std::vector<StateSample>* out,
               double state_period_s = 0.01);
  /// The frame for `cmd` in `out` (cleared first); false (nothing written) for a non-finite field.
  bool encode(const UpperCommand& cmd, std::vector<uint8_t>* out);
  /// A state as the RM48 would send it (for the simulated peer and the tests).
  static size_t encode_state(const StateSample& s, uint8_t seq, uint8_t* out, size_t cap);
  const LinkCounters& counters() const { return counters_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LinkCounters counters_;
  double last_t_ = -1e300;
};

}  // namespace bluefoot::upper
