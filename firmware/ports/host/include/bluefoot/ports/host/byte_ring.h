// A fixed-capacity FIFO of bytes (the host port's stand-in for the chips' interrupt-fed rings).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace bluefoot::ports::host {

/// Single-threaded byte FIFO with `N` bytes of static storage. push() fails when full.
template <size_t N>
class ByteRing {
 public:
  bool push(uint8_t b) {
    if (count_ == N) {
      return false;
    }
    data_[(head_ + count_) % N] = b;
    ++count_;
    return true;
  }
  bool pop(uint8_t& b) {
    if (count_ == 0) {
      return false;
    }
    b = data_[head_];
    head_ = (head_ + 1) % N;
    --count_;
    return true;
  }
  size_t size() const { return count_; }
  size_t free() const { return N - count_; }
  bool empty() const { return count_ == 0; }
  void clear() { head_ = count_ = 0; }

 private:
  std::array<uint8_t, N> data_{};
  size_t head_ = 0;
  size_t count_ = 0;
};

}  // namespace bluefoot::ports::host
