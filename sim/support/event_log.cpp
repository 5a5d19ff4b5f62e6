#include "support/event_log.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace bluefoot::sim {

namespace {
constexpr size_t kLogBufferBytes = size_t{1} << 20;
}  // namespace

EventLogWriter::EventLogWriter(lcm::LCM& lcm, const std::string& path, const int64_t* utime)
    : lcm_(lcm), log_(std::make_unique<lcm::LogFile>(path, "w")), utime_(utime) {
  if (!log_->good()) {
    error_ = std::strerror(errno);
    log_.reset();
    return;
  }
  // A default run logs ~10 000 events per simulated second; a 1 MiB stdio buffer (set before
  // the first write, as setvbuf requires) makes that a few write() calls instead of thousands.
  std::setvbuf(log_->getFilePtr(), nullptr, _IOFBF, kLogBufferBytes);
  sub_ = lcm_.subscribe(".*", &EventLogWriter::on_message, this);
}

EventLogWriter::~EventLogWriter() {
  if (sub_ != nullptr) {
    lcm_.unsubscribe(sub_);
  }
}

void EventLogWriter::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  lcm::LogEvent ev;
  ev.eventnum = events_++;
  ev.timestamp = *utime_;  // simulation time, never the wall clock
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(rbuf->data_size);
  ev.data = rbuf->data;
  if (failed_) {
    return;
  }
  errno = 0;
  if (log_->writeEvent(&ev) != 0 || std::ferror(log_->getFilePtr()) != 0) {
    failed_ = true;
    error_ = std::strerror(errno != 0 ? errno : EIO);
  }
}

void EventLogWriter::flush() {
  if (log_ == nullptr || failed_) {
    return;
  }
  errno = 0;
  if (std::fflush(log_->getFilePtr()) != 0 || std::ferror(log_->getFilePtr()) != 0) {
    failed_ = true;
    error_ = std::strerror(errno != 0 ? errno : EIO);
  }
}

}  // namespace bluefoot::sim
