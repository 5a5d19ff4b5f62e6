// Writes every LCM message of a run into an LCM event log (lcm-logplayer replays it, lcm-spy
// shows it), stamped with SIMULATION time so the same run gives the same bytes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace bluefoot::sim {

class EventLogWriter {
 public:
  /// Opens `path` for writing and subscribes to every channel of `lcm`. `utime` is read at each
  /// message (the harness's clock). ok() is false if the file could not be opened.
  EventLogWriter(lcm::LCM& lcm, const std::string& path, const int64_t* utime);
  ~EventLogWriter();
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  bool ok() const { return log_ != nullptr && log_->good(); }
  int64_t events() const { return events_; }
  /// A write (or the last flush) failed: the log is incomplete. No further event is written.
  bool failed() const { return failed_; }
  /// Why the log could not be opened or written (strerror), "" if it could.
  const std::string& error() const { return error_; }
  /// Pushes what is buffered to the file (a failure sets failed()).
  void flush();

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM& lcm_;
  std::unique_ptr<lcm::LogFile> log_;
  const int64_t* utime_;
  lcm::Subscription* sub_ = nullptr;
  int64_t events_ = 0;
  bool failed_ = false;
  std::string error_;
};

}  // namespace bluefoot::sim
