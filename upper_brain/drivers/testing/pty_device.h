// A simulated serial device behind a pseudo-terminal pair (openpty): the driver under test opens
// `path()` (a symlink to the slave, as udev's /dev/serial/by-id links are) through TermiosPort,
// and a thread on the master side runs a device model. unplug() closes the pair (the driver sees
// a hang-up, as when a USB adapter is pulled); plug() makes a fresh pair and re-points the link.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bluefoot::upper::testing {

class PtyDevice {
 public:
  /// The device model, called on the device thread: `in` holds the bytes the host wrote since
  /// the last call, `now_s` the steady clock; append what the device sends to `out`.
  using Model =
      std::function<void(const std::vector<uint8_t>& in, double now_s, std::vector<uint8_t>* out)>;

  explicit PtyDevice(Model model);
  ~PtyDevice();
  PtyDevice(const PtyDevice&) = delete;
  PtyDevice& operator=(const PtyDevice&) = delete;

  const std::string& path() const { return link_; }
  void plug();
  void unplug();
  bool plugged() const { return master_ >= 0; }
  /// Bytes the host has written so far (for tests that check the commands).
  std::string host_bytes() const;

 private:
  void run();

  Model model_;
  std::string dir_, link_;
  int master_ = -1, slave_ = -1;
  std::mutex mu_;
  std::string host_bytes_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bluefoot::upper::testing
