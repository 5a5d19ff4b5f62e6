#include "drivers/termios_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace bluefoot::upper {

bool set_custom_baud(int fd, int baud);  // custom_baud.cpp

double SteadyClock::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    default:
      return B0;
  }
}

}  // namespace

TermiosPort::TermiosPort(std::string path, int baud) : path_(std::move(path)), baud_(baud) {}

TermiosPort::~TermiosPort() {
  close();
}

bool TermiosPort::open() {
  close();
  const speed_t sp = speed_of(baud_);
  if (baud_ <= 0 || baud_ > 12000000) {
    error_ = "unsupported baud rate " + std::to_string(baud_);
    return false;
  }
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error_ = std::strerror(errno);
    return false;
  }
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    error_ = std::string("not a tty: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, sp == B0 ? B38400 : sp);
  cfsetospeed(&t, sp == B0 ? B38400 : sp);
  if (tcsetattr(fd, TCSANOW, &t) != 0 || (sp == B0 && !set_custom_baud(fd, baud_))) {
    // Other rates than the standard ones (e.g. 223 400) through termios2 / BOTHER.
    error_ = std::strerror(errno);
    ::close(fd);
    return false;
  }
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  error_.clear();
  return true;
}

void TermiosPort::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

long TermiosPort::read(uint8_t* buf, size_t cap, int timeout_ms) {
  if (fd_ < 0) {
    return -1;
  }
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r < 0) {
    return errno == EINTR ? 0 : (close(), -1);
  }
  if (r == 0) {
    return 0;
  }
  if (p.revents & POLLIN) {
    const ssize_t n = ::read(fd_, buf, cap);
    if (n > 0) {
      return static_cast<long>(n);
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      return 0;
    }
  }
  // POLLHUP/POLLERR, EOF or EIO: the device went away.
  close();
  return -1;
}

bool TermiosPort::write(const uint8_t* data, size_t n, int timeout_ms) {
  size_t done = 0;
  while (done < n) {
    if (fd_ < 0) {
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r <= 0 || !(p.revents & POLLOUT)) {
      if (r < 0 && errno == EINTR) {
        continue;
      }
      close();
      return false;
    }
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        continue;
      }
      close();
      return false;
    }
    done += static_cast<size_t>(w);
  }
  return true;
}

void TermiosPort::flush_input() {
  if (fd_ >= 0) {
    tcflush(fd_, TCIFLUSH);
  }
}

}  // namespace bluefoot::upper
