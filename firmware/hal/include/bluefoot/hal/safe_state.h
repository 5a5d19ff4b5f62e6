// The panic path: every port can put its board into a safe state (TM4C: servo power off;
// RM48: stop commanding; SIL: record the reason and stop the simulated processor).
#pragma once

#include <cstdint>

namespace bluefoot::hal {

enum class PanicReason : uint8_t {
  kCheckFailed = 1,  ///< a BF_CHECK in application or library code
  kFault = 2,        ///< CPU fault handler (HardFault, data/prefetch abort, undefined instruction)
  kWatchdog = 3,
  kLowBattery = 4,
  kLinkLost = 5,
};

class SafeState {
 public:
  /// Enter the safe state. May be called from an interrupt or fault handler; must not allocate.
  virtual void enter(PanicReason reason) = 0;
  virtual bool active() const = 0;

 protected:
  ~SafeState() = default;
};

}  // namespace bluefoot::hal
