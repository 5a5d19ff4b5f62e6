#include "bluefoot/ports/host/host_devices.h"

#include "bluefoot/common/check.h"

namespace bluefoot::ports::host {

float HostAdc::read_pin_volts(hal::AnalogIn ch) {
  const int i = static_cast<int>(ch);
  return (i >= 0 && i < static_cast<int>(volts_.size())) ? volts_[i] : 0.0f;
}

void HostAdc::set_pin_volts(hal::AnalogIn ch, float volts) {
  const int i = static_cast<int>(ch);
  BF_CHECK(i >= 0 && i < static_cast<int>(volts_.size()));  // a hal::AnalogIn of the board
  if (i < 0 || i >= static_cast<int>(volts_.size())) {
    return;
  }
  // The interface promises never NaN (adc.h); a pin cannot go below ground.
  volts_[i] = (volts == volts && volts > 0.0f) ? volts : 0.0f;
}

bool HostImu::read_sample(hal::ImuSample& out) {
  if (!fresh_) {
    return false;
  }
  out = sample_;
  fresh_ = false;
  return true;
}

void HostImu::set_sample(const hal::ImuSample& s) {
  sample_ = s;
  fresh_ = true;
}

void HostSafeState::enter(hal::PanicReason reason) {
  if (!active_) {
    reason_ = reason;
  }
  active_ = true;
}

}  // namespace bluefoot::ports::host
