// The host port's ADC, clock, IMU and safe state: values the simulator sets, read by the
// application through the HAL interfaces.
#pragma once

#include <array>
#include <cstdint>

#include "bluefoot/hal/adc.h"
#include "bluefoot/hal/clock.h"
#include "bluefoot/hal/imu.h"
#include "bluefoot/hal/safe_state.h"

namespace bluefoot::ports::host {

class HostAdc final : public hal::Adc {
 public:
  float read_pin_volts(hal::AnalogIn ch) override;
  /// Sets the pin voltage the next conversion returns, V. NaN and negative values read as 0.
  void set_pin_volts(hal::AnalogIn ch, float volts);

 private:
  std::array<float, static_cast<int>(hal::AnalogIn::kCount)> volts_{};
};

/// The simulation clock: the harness advances it; never the wall clock.
class HostClock final : public hal::Clock {
 public:
  uint64_t now_us() const override { return now_us_; }
  void set_now_us(uint64_t t_us) { now_us_ = t_us; }

 private:
  uint64_t now_us_ = 0;
};

class HostImu final : public hal::Imu {
 public:
  void request_sample() override { ++requests_; }
  bool read_sample(hal::ImuSample& out) override;
  /// The simulator's newest sample (sim/sensors/imu).
  void set_sample(const hal::ImuSample& s);
  uint32_t requests() const { return requests_; }

 private:
  hal::ImuSample sample_{};
  bool fresh_ = false;
  uint32_t requests_ = 0;
};

class HostSafeState final : public hal::SafeState {
 public:
  void enter(hal::PanicReason reason) override;
  bool active() const override { return active_; }
  /// The first reason given, valid when active().
  hal::PanicReason reason() const { return reason_; }

 private:
  bool active_ = false;
  hal::PanicReason reason_ = hal::PanicReason::kCheckFailed;
};

}  // namespace bluefoot::ports::host
