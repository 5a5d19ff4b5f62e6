// The AutoPilot's 12-axis IMU (thesis 2.3.1): one rate gyro, two accelerometers, one magnetometer,
// already scaled to SI units by the port's driver. Body frame REP-103 (x forward, y left, z up).
#pragma once

#include <cstdint>

namespace bluefoot::hal {

struct ImuSample {
  uint64_t stamp_us;     ///< when the sample was taken (Clock time)
  float gyro_radps[3];   ///< angular rate, rad/s
  float accel1_mps2[3];  ///< specific force at accelerometer 1, m/s^2
  float accel2_mps2[3];  ///< specific force at accelerometer 2, m/s^2
  float mag_T[3];        ///< magnetic flux density, tesla
  bool valid;            ///< false if the bus transaction failed; the fields are then stale
};

class Imu {
 public:
  /// Start a conversion/transfer (non-blocking).
  virtual void request_sample() = 0;
  /// Copy the newest completed sample into `out`; false if none is newer than the last read.
  virtual bool read_sample(ImuSample& out) = 0;

 protected:
  ~Imu() = default;
};

}  // namespace bluefoot::hal
