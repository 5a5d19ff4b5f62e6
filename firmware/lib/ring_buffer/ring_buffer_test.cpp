// On-target test of the UART byte ring (host, Cortex-M4F and Cortex-R4F under QEMU).
#include "bluefoot/ring_buffer/byte_ring.h"
#include "bluefoot/target_test/target_test.h"

using bluefoot::ring_buffer::ByteRing;

namespace {

void fills_to_capacity_and_rejects_the_next_byte() {
  ByteRing<8> ring;
  for (uint8_t i = 0; i < 8; ++i) {
    BF_EXPECT(ring.push(i));
  }
  BF_EXPECT(!ring.push(99));
  BF_EXPECT(ring.size() == 8U);
  uint8_t b = 0;
  BF_EXPECT(ring.pop(b) && b == 0);
  BF_EXPECT(ring.push(8));
  BF_EXPECT(!ring.push(9));
}

void keeps_order_across_index_wrap() {
  // Many more bytes than the capacity pass through, so the indices wrap the storage many times.
  ByteRing<16> ring;
  uint32_t sum_in = 0;
  uint32_t sum_out = 0;
  uint8_t expected = 0;
  bool in_order = true;
  uint8_t next = 0;
  for (int round = 0; round < 1000; ++round) {
    const size_t burst = static_cast<size_t>(1 + round % 13);
    for (size_t k = 0; k < burst; ++k) {
      if (ring.push(next)) {
        sum_in += next;
        ++next;
      }
    }
    uint8_t out[7];
    const size_t n = ring.read(out, static_cast<size_t>(1 + round % 7));
    for (size_t k = 0; k < n; ++k) {
      in_order = in_order && out[k] == expected;
      ++expected;
      sum_out += out[k];
    }
  }
  uint8_t b = 0;
  while (ring.pop(b)) {
    in_order = in_order && b == expected;
    ++expected;
    sum_out += b;
  }
  BF_EXPECT(in_order);
  BF_EXPECT(sum_in == sum_out);
  BF_EXPECT(ring.empty());
  bluefoot::target_test::report_int("ring_bytes_passed", static_cast<int32_t>(sum_in));
}

void write_and_read_report_partial_counts() {
  ByteRing<4> ring;
  const uint8_t data[6] = {1, 2, 3, 4, 5, 6};
  BF_EXPECT(ring.write(data, 6) == 4U);
  BF_EXPECT(ring.free_space() == 0U);
  uint8_t out[6] = {};
  BF_EXPECT(ring.read(out, 6) == 4U);
  BF_EXPECT(out[0] == 1 && out[3] == 4);
  BF_EXPECT(ring.read(out, 6) == 0U);
}

}  // namespace

void bluefoot_target_test_run() {
  fills_to_capacity_and_rejects_the_next_byte();
  keeps_order_across_index_wrap();
  write_and_read_report_partial_counts();
}
