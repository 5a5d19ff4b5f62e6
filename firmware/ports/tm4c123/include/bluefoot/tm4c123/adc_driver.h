// TM4C123 ADC0 behind hal::Adc: sequencer 3 converts one channel per processor trigger; service()
// (called once per tick by the port) collects the finished conversion and starts the next
// channel, so nothing ever waits for the converter.
#pragma once

#include <cstdint>

#include "bluefoot/hal/adc.h"
#include "bluefoot/tm4c123/pin.h"

namespace bluefoot::tm4c123 {

constexpr int kNumAnalog = static_cast<int>(hal::AnalogIn::kCount);

struct AdcMap {
  Pin pins[kNumAnalog];     ///< the analog pin of each input (AFSEL, AMSEL; DEN off)
  uint8_t ain[kNumAnalog];  ///< its AINn channel number
};

class Tm4cAdc final : public hal::Adc {
 public:
  explicit Tm4cAdc(const AdcMap& map) : map_(map) {}

  bool init();
  /// Collect a finished conversion (if any) and start the next one. Non-blocking.
  void service();
  float read_pin_volts(hal::AnalogIn ch) override;
  /// Completed conversions per channel (tests and status).
  uint32_t conversions(hal::AnalogIn ch) const;

 private:
  void start(int ch);

  const AdcMap& map_;
  uint16_t raw_[kNumAnalog] = {};
  uint32_t count_[kNumAnalog] = {};
  int current_ = 0;
  bool pending_ = false;
};

}  // namespace bluefoot::tm4c123
