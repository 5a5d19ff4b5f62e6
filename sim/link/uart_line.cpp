#include "link/uart_line.h"

#include <algorithm>
#include <cmath>

namespace bluefoot::sim {

namespace {
constexpr double kBitsPerByte = 10.0;  // 8N1: start + 8 data + stop
constexpr int kDataBits = 8;
}  // namespace

UartLine::UartLine(const LineConfig& config)
    : config_(config),
      byte_time_ns_(kBitsPerByte * 1e9 /
                    static_cast<double>(std::max<uint32_t>(config.baud_bps, 1))),
      rng_(config.seed) {
  if (config_.faults.bit_error_rate > 0.0) {
    bits_to_next_error_ = rng_.geometric(config_.faults.bit_error_rate);
  }
}

bool UartLine::in_cut(double start_ns, double end_ns) const {
  const LineFaults& f = config_.faults;
  const auto overlaps = [&](int64_t a, int64_t b) {
    return b > a && start_ns < static_cast<double>(b) && end_ns > static_cast<double>(a);
  };
  if (overlaps(f.cut_start_ns, f.cut_end_ns)) {
    return true;
  }
  for (const auto& w : f.more_cuts_ns) {
    if (overlaps(w.first, w.second)) {
      return true;
    }
  }
  return false;
}

void UartLine::transmit(uint8_t b, std::vector<LineByte>& out) {
  const LineFaults& f = config_.faults;
  const double start = line_free_ns_;
  const double end = start + byte_time_ns_;
  line_free_ns_ = end;
  ++stats_.bytes_sent;
  // The cut is checked first so that a cut window loses exactly the bytes inside it.
  if (in_cut(start, end)) {
    ++stats_.bytes_cut;
    return;
  }
  if (f.drop_probability > 0.0 && rng_.uniform() < f.drop_probability) {
    ++stats_.bytes_dropped;
    return;
  }
  if (f.bit_error_rate > 0.0) {
    // Bit errors as a Bernoulli stream over the data bits, sampled by geometric gaps.
    int flipped = 0;
    for (int bit = 0; bit < kDataBits; ++bit) {
      if (bits_to_next_error_ == 0) {
        b = static_cast<uint8_t>(b ^ (1u << bit));
        ++flipped;
        bits_to_next_error_ = rng_.geometric(f.bit_error_rate);
      } else {
        --bits_to_next_error_;
      }
    }
    if (flipped > 0) {
      ++stats_.bytes_corrupted;
      stats_.bits_flipped += flipped;
    }
  }
  out.push_back(LineByte{b, static_cast<int64_t>(std::llround(end)) + config_.latency_ns});
}

void UartLine::pump(ports::host::HostUart& tx, int64_t now_ns, int64_t until_ns,
                    std::vector<LineByte>& out) {
  line_free_ns_ = std::max(line_free_ns_, static_cast<double>(now_ns));
  uint8_t b = 0;
  while (line_free_ns_ < static_cast<double>(until_ns) && tx.pop_tx(b)) {
    transmit(b, out);
  }
  const bool busy = line_free_ns_ > static_cast<double>(until_ns);
  tx.set_line_busy(busy);
  if (!busy && tx.tx_pending() == 0) {
    // The last stop bit has left at line_free: the chip's end-of-transmission interrupt.
    tx.line_idle_at(static_cast<uint64_t>(std::llround(line_free_ns_)));
  }
}

void UartLine::send_at(const uint8_t* data, size_t n, int64_t start_ns,
                       std::vector<LineByte>& out) {
  line_free_ns_ = std::max(line_free_ns_, static_cast<double>(start_ns));
  for (size_t i = 0; i < n; ++i) {
    transmit(data[i], out);
  }
}

}  // namespace bluefoot::sim
