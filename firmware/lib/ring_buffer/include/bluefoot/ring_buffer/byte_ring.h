// A single-producer single-consumer byte ring: the receive and transmit buffers between a UART
// interrupt and the main loop. One side only ever moves `head_`, the other only `tail_`, so no
// lock is needed; acquire/release ordering makes the byte visible before the index that
// publishes it (on a single core a compiler barrier would do; the atomics say it portably).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace bluefoot::ring_buffer {

/// Fixed-capacity byte FIFO. `N` is a power of two; it holds up to N bytes.
template <size_t N>
class ByteRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");
  static_assert(N <= 0x80000000U, "indices are 32-bit");

 public:
  static constexpr size_t kCapacity = N;

  /// Producer: append one byte; false (and nothing stored) when full.
  bool push(uint8_t byte) {
    const uint32_t head = head_.load(std::memory_order_relaxed);
    const uint32_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail >= N) {
      return false;
    }
    buf_[head & kMask] = byte;
    head_.store(head + 1U, std::memory_order_release);
    return true;
  }

  /// Consumer: take the oldest byte; false when empty.
  bool pop(uint8_t& byte) {
    const uint32_t tail = tail_.load(std::memory_order_relaxed);
    const uint32_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      return false;
    }
    byte = buf_[tail & kMask];
    tail_.store(tail + 1U, std::memory_order_release);
    return true;
  }

  /// Producer: append up to `len` bytes; returns how many fitted.
  size_t write(const uint8_t* data, size_t len) {
    size_t n = 0;
    while (n < len && push(data[n])) {
      ++n;
    }
    return n;
  }

  /// Consumer: take up to `max_len` bytes; returns how many.
  size_t read(uint8_t* out, size_t max_len) {
    size_t n = 0;
    while (n < max_len && pop(out[n])) {
      ++n;
    }
    return n;
  }

  /// Bytes stored (either side may call it; the answer can be stale by the other side's moves).
  size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  size_t free_space() const { return N - size(); }
  bool empty() const { return size() == 0U; }

 private:
  static constexpr uint32_t kMask = static_cast<uint32_t>(N - 1U);
  uint8_t buf_[N] = {};
  std::atomic<uint32_t> head_{0U};  ///< next slot the producer fills (free-running)
  std::atomic<uint32_t> tail_{0U};  ///< next slot the consumer empties (free-running)
};

}  // namespace bluefoot::ring_buffer
