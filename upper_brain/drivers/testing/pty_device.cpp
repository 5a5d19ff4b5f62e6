#include "drivers/testing/pty_device.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace bluefoot::upper::testing {

namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

PtyDevice::PtyDevice(Model model) : model_(std::move(model)) {
  char tmpl[] = "/tmp/bluefoot_pty_XXXXXX";
  if (mkdtemp(tmpl) == nullptr) {
    throw std::runtime_error("mkdtemp failed");
  }
  dir_ = tmpl;
  link_ = dir_ + "/tty";
  plug();
  thread_ = std::thread([this] { run(); });
}

PtyDevice::~PtyDevice() {
  stop_ = true;
  thread_.join();
  unplug();
  ::unlink(link_.c_str());
  ::rmdir(dir_.c_str());
}

void PtyDevice::plug() {
  std::lock_guard<std::mutex> lock(mu_);
  if (master_ >= 0) {
    return;
  }
  int m = -1, s = -1;
  char name[128];
  if (openpty(&m, &s, name, nullptr, nullptr) != 0) {
    throw std::runtime_error("openpty failed");
  }
  // Raw on the slave from the start: no echo of the device's bytes back to it.
  termios t{};
  tcgetattr(s, &t);
  cfmakeraw(&t);
  tcsetattr(s, TCSANOW, &t);
  fcntl(m, F_SETFL, fcntl(m, F_GETFL) | O_NONBLOCK);
  const std::string tmp = link_ + ".new";
  ::unlink(tmp.c_str());
  if (::symlink(name, tmp.c_str()) != 0 || ::rename(tmp.c_str(), link_.c_str()) != 0) {
    throw std::runtime_error("symlink failed");
  }
  master_ = m;
  slave_ = s;
}

void PtyDevice::unplug() {
  std::lock_guard<std::mutex> lock(mu_);
  if (master_ >= 0) {
    ::close(master_);
    ::close(slave_);
    master_ = slave_ = -1;
  }
}

std::string PtyDevice::host_bytes() const {
  std::lock_guard<std::mutex> lock(const_cast<std::mutex&>(mu_));
  return host_bytes_;
}

void PtyDevice::run() {
  std::vector<uint8_t> in, out;
  size_t out_at = 0;
  while (!stop_) {
    int m;
    {
      std::lock_guard<std::mutex> lock(mu_);
      m = master_;
    }
    if (m < 0) {
      out.clear();
      out_at = 0;
      ::usleep(2000);
      continue;
    }
    pollfd p{m, POLLIN, 0};
    ::poll(&p, 1, 2);
    in.clear();
    uint8_t b[512];
    std::lock_guard<std::mutex> lock(mu_);
    if (master_ != m) {
      continue;
    }
    ssize_t n;
    while ((n = ::read(m, b, sizeof b)) > 0) {
      in.insert(in.end(), b, b + n);
      host_bytes_.append(reinterpret_cast<char*>(b), static_cast<size_t>(n));
    }
    model_(in, steady_s(), &out);
    while (out_at < out.size()) {
      const ssize_t w = ::write(m, out.data() + out_at, out.size() - out_at);
      if (w <= 0) {
        break;  // the pty buffer is full: the rest goes next round
      }
      out_at += static_cast<size_t>(w);
    }
    if (out_at == out.size()) {
      out.clear();
      out_at = 0;
    }
  }
}

}  // namespace bluefoot::upper::testing
