// The bring-up status line and the AX-12 PING it sends, on host and both ISAs.
#include <cstring>

#include "bluefoot/bringup/bringup.h"
#include "bluefoot/target_test/target_test.h"

using bluefoot::bringup::Counters;

void bluefoot_target_test_run() {
  uint8_t ping[6];
  bluefoot::bringup::ax12_ping(1, ping);
  // docs/hardware_facts.md 1: PING id 1 = FF FF 01 02 01 FB.
  const uint8_t expected[6] = {0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB};
  BF_EXPECT(std::memcmp(ping, expected, 6) == 0);

  Counters c{};
  c.periods = 50;
  c.missed_periods = 1;
  c.echoed_frames[0] = 12;
  c.rejected_frames[0] = 3;
  c.servo_pings = 7;
  c.servo_reply_bytes = 42;
  const uint32_t mv[2] = {2750, 3012};
  char line[120];
  const size_t n = bluefoot::bringup::format_status(c, 0x13, mv, line, sizeof(line));
  const char* want =
      "BF p=50 miss=1 exi=12/3/0,0/0/0,0/0/0,0/0/0,0/0/0 ping=7/42 in=13 mv=2750,3012\r\n";
  BF_EXPECT(n == std::strlen(want));
  BF_EXPECT(std::memcmp(line, want, n) == 0);
  // Truncates to the buffer, never past it.
  char small[10];
  BF_EXPECT(bluefoot::bringup::format_status(c, 0, mv, small, sizeof(small)) == sizeof(small));
  bluefoot::target_test::report_int("status_len", static_cast<int32_t>(n));
}
