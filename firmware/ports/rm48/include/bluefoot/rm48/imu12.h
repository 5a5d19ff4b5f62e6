// The AutoPilot's 12-axis IMU behind hal::Imu (thesis 2.3.1), for an assumed part set
// (docs/firmware.md "IMU"): an MPU-9250 (3-axis gyro, accelerometer 1, AK8963 magnetometer
// read through the MPU's I2C master) on MibSPI1 and an ADXL355 (accelerometer 2) on MibSPI3.
// Start-up: reset, WHO_AM_I/DEVID checks, factory self-tests, ranges (+-2000 deg/s, +-8 g) and
// data rates. request_sample() reads both parts when their data-ready flags say so;
// read_sample() hands over the newest sample in SI units in the body frame (REP-103; the board
// is mounted with the MPU's axes on the body's, the AK8963's axes are remapped).
#pragma once

#include <cstdint>

#include "bluefoot/hal/imu.h"
#include "bluefoot/rm48/rti_clock.h"
#include "bluefoot/rm48/spi_bus.h"

namespace bluefoot::rm48 {

struct Imu12Status {
  bool mpu_present = false;     ///< WHO_AM_I matched
  bool adxl_present = false;    ///< DEVID_AD and PARTID matched
  bool mpu_self_test = false;   ///< gyro and accel self-test responses within limits
  bool adxl_self_test = false;  ///< ADXL355 self-test response within limits
  uint32_t samples = 0;         ///< samples completed
  uint32_t not_ready = 0;       ///< requests with no new data yet
  uint32_t bus_errors = 0;      ///< failed transfers (the sample is then marked invalid)
  uint32_t mag_overflows = 0;   ///< AK8963 HOFL: magnetometer channels set NaN
};

class Imu12 final : public hal::Imu {
 public:
  /// `delay_us` waits at least that long (start-up only; the port passes a tick wait);
  /// `clock` stamps the samples.
  Imu12(Rm48SpiBus& mpu_bus, Rm48SpiBus& adxl_bus, void (*delay_us)(uint32_t),
        const RtiClock& clock)
      : mpu_(mpu_bus), adxl_(adxl_bus), delay_us_(delay_us), clock_(clock) {}

  /// Start-up of both parts (buses already initialised). True when both are present and pass
  /// their self-tests; a part that fails leaves its channels NaN in every sample.
  bool init();
  void request_sample() override;
  bool read_sample(hal::ImuSample& out) override;
  const Imu12Status& status() const { return status_; }

 private:
  bool mpu_write(uint8_t reg, uint8_t value);
  bool mpu_read(uint8_t reg, uint8_t* out, int n);
  bool adxl_write(uint8_t reg, uint8_t value);
  bool adxl_read(uint8_t reg, uint8_t* out, int n);
  bool mpu_init();
  bool mpu_self_test();
  bool mpu_average(int32_t acc[3], int32_t gyr[3]);
  bool adxl_init();

  Rm48SpiBus& mpu_;
  Rm48SpiBus& adxl_;
  void (*delay_us_)(uint32_t);
  Imu12Status status_;
  hal::ImuSample sample_{};
  bool fresh_ = false;
  // The port's own clock by its concrete (final) type: the time stamp is a direct call, so the
  // image's stack check can bound request_sample() (a call through hal::Clock would be an
  // indirect call that, seen from a virtual function, it must count as possible recursion).
  const RtiClock& clock_;
};

/// Raw-to-SI scales of the configured ranges (datasheets).
inline constexpr float kGyroRadpsPerLsb = 3.14159265F / 180.0F / 16.4F;  ///< +-2000 deg/s
inline constexpr float kAccelMps2PerLsb = 9.80665F / 4096.0F;            ///< MPU +-8 g
inline constexpr float kMagTPerLsb = 0.15e-6F;                           ///< AK8963 16 bit
inline constexpr float kAdxlMps2PerLsb = 9.80665F / 64000.0F;            ///< ADXL355 +-8 g

}  // namespace bluefoot::rm48
