// The bring-up application echoes every intact EXI frame back byte for byte, and only those,
// over a HAL of fake UARTs (host and both ISAs under QEMU).
#include <cstring>

#include "bluefoot/bringup/bringup.h"
#include "bluefoot/exi/golden_vectors.h"
#include "bluefoot/ring_buffer/byte_ring.h"
#include "bluefoot/target_test/target_test.h"
#include "exi_stream.h"

namespace tt = bluefoot::target_test;
using bluefoot::hal::UartId;

namespace {

/// A UART whose receive side the test fills and whose transmit side it inspects.
class FakeUart final : public bluefoot::hal::Uart {
 public:
  size_t write(const uint8_t* data, size_t len) override { return tx.write(data, len); }
  size_t read(uint8_t* out, size_t max_len) override { return rx.read(out, max_len); }
  size_t available() const override { return rx.size(); }
  bool tx_complete() const override { return tx.empty(); }
  uint32_t rx_overruns() const override { return 0; }
  uint32_t rx_errors() const override { return 0; }
  uint32_t baud() const override { return 223400; }
  bluefoot::ring_buffer::ByteRing<4096> rx;
  bluefoot::ring_buffer::ByteRing<4096> tx;
};

FakeUart g_link;
FakeUart g_status;
uint8_t g_stream[4096];
uint8_t g_echo[4096];

}  // namespace

void bluefoot_target_test_run() {
  bluefoot::hal::Hal hal{
      {nullptr, nullptr, nullptr, &g_link, &g_status}, nullptr, nullptr, nullptr, nullptr, nullptr};
  bluefoot::bringup::Bringup app(hal, {2U, UartId::kUpperBrain});
  int frames = 0;
  int damaged = 0;
  const size_t len = tt::build_exi_stream(2, g_stream, sizeof(g_stream), &frames, &damaged);
  // Arrives in pieces over several periods, as from a UART.
  size_t fed = 0;
  size_t echoed = 0;
  for (int period = 0; period < 40 && fed < len; ++period) {
    fed += g_link.rx.write(g_stream + fed, len - fed < 300 ? len - fed : 300);
    app.step(0);
    echoed += g_link.tx.read(g_echo + echoed, sizeof(g_echo) - echoed);
  }
  app.step(0);
  echoed += g_link.tx.read(g_echo + echoed, sizeof(g_echo) - echoed);
  const auto& c = app.counters();
  const int link = static_cast<int>(UartId::kLowerBrain);
  BF_EXPECT(fed == len);
  BF_EXPECT(c.echoed_frames[link] == static_cast<uint32_t>(frames));
  BF_EXPECT(c.rejected_frames[link] >= static_cast<uint32_t>(damaged));
  BF_EXPECT(c.echo_dropped[link] == 0U);
  // The echo is exactly the intact golden frames in order: round 0 damages vector 0, round 1
  // vector 1.
  size_t pos = 0;
  bool same = true;
  for (int r = 0; r < 2; ++r) {
    for (size_t v = 0; v < bluefoot::exi::kGoldenVectorCount; ++v) {
      if (v == static_cast<size_t>(r)) {
        continue;
      }
      const auto& g = bluefoot::exi::kGoldenVectors[v];
      same = same && pos + g.size <= echoed && std::memcmp(g_echo + pos, g.bytes, g.size) == 0;
      pos += g.size;
    }
  }
  BF_EXPECT(same);
  BF_EXPECT(pos == echoed);
  BF_EXPECT(g_status.tx.size() > 0U);  // status lines went out on the status UART
  tt::report_int("echoed_frames", static_cast<int32_t>(c.echoed_frames[link]));
  tt::report_int("rejected_frames", static_cast<int32_t>(c.rejected_frames[link]));
  tt::report_int("echoed_bytes", static_cast<int32_t>(echoed));
}
