// SerialPort on a POSIX tty (termios): raw 8N1, no flow control, the given baud rate (standard
// rates through termios, any other, such as the RM48 link's 223 400, through Linux's BOTHER). Works
// on a USB-serial adapter (/dev/ttyUSB0, /dev/ttyACM0) and on the slave side of a pseudo-terminal.
// A vanished device (USB unplugged, pty master closed) shows as POLLHUP/EIO: read() returns -1,
// the port closes, and open() may be retried on the same path (a udev by-id symlink, or the
// symlink the tests re-point at a fresh pty).
#pragma once

#include <string>

#include "drivers/serial_port.h"

namespace bluefoot::upper {

class TermiosPort : public SerialPort {
 public:
  TermiosPort(std::string path, int baud);
  ~TermiosPort() override;
  TermiosPort(const TermiosPort&) = delete;
  TermiosPort& operator=(const TermiosPort&) = delete;

  bool open() override;
  void close() override;
  bool is_open() const override { return fd_ >= 0; }
  long read(uint8_t* buf, size_t cap, int timeout_ms) override;
  bool write(const uint8_t* data, size_t n, int timeout_ms) override;
  void flush_input() override;
  const std::string& path() const { return path_; }
  /// Why the last open() failed (strerror), empty after a success.
  const std::string& last_error() const { return error_; }

 private:
  std::string path_;
  int baud_;
  int fd_ = -1;
  std::string error_;
};

}  // namespace bluefoot::upper
