// The SCIP 2.0 parser against hand-written replies and against the URG emulator's bytes.
#include "drivers/scip_parser.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "lidar_wire/urg_emulator.h"

namespace bluefoot::upper {
namespace {

struct Fed {
  std::vector<ScipReply> replies;
  std::vector<ScipScan> scans;
};

Fed feed(ScipParser& p, const std::string& s) {
  Fed f;
  for (char c : s) {
    const auto e = p.push(static_cast<uint8_t>(c));
    if (e == ScipParser::Event::kReply)
      f.replies.push_back(p.reply());
    if (e == ScipParser::Event::kScan)
      f.scans.push_back(p.scan());
  }
  return f;
}

std::string emulator_scan(int start, int end, uint32_t stamp, float range_m, bool md = true) {
  lidar_wire::UrgEmulator e(lidar_wire::UrgGeometry{}, false);
  char cmd[32];
  if (md) {
    std::snprintf(cmd, sizeof cmd, "MD%04d%04d01000\n", start, end);
  } else {
    e.receive(reinterpret_cast<const uint8_t*>("BM\n"), 3);
    std::snprintf(cmd, sizeof cmd, "GD%04d%04d01\n", start, end);
  }
  e.receive(reinterpret_cast<const uint8_t*>(cmd), std::strlen(cmd));
  uint8_t junk[64];
  while (e.transmit(junk, sizeof junk) > 0) {
  }
  std::vector<float> r(682, range_m);
  e.sweep(r.data(), r.size(), stamp);
  std::string s(e.pending(), '\0');
  e.transmit(reinterpret_cast<uint8_t*>(s.data()), s.size());
  return s;
}

TEST(ScipParser, HandWrittenGdReply) {
  // GD steps 44..45: 1000 mm = "0Fh"? 1000 = 0*4096 + 15*64 + 40 -> '0' '?' 'X'.
  // Checksums by hand: "00" -> 'P'; stamp "0000" -> sum 0xC0 & 0x3F = 0 -> '0';
  // data "0?X0?X": 2*(0x30+0x3F+0x58) = 0x18E -> 0x0E + 0x30 = '>'.
  ScipParser p;
  const Fed f = feed(p, "GD0044004501\n00P\n00000\n0?X0?X>\n\n");
  ASSERT_EQ(f.scans.size(), 1u);
  EXPECT_EQ(f.scans[0].values, (std::vector<uint32_t>{1000, 1000}));
  EXPECT_EQ(f.scans[0].start_step, 44);
  EXPECT_EQ(p.counters().errors(), 0u);
}

TEST(ScipParser, ParameterLinesAreSummedWithoutTheirSemicolon) {
  // Lines of the URG-04LX's PP reply as the SCIP 2.0 specification prints them: the sum character
  // covers "NAME:value", not the ';' before it (DMIN:20 sums to 452, 452 & 63 = 4 -> '4').
  ScipParser p;
  const std::string pp = "PP\n00P\nDMIN:20;4\nAMIN:44;7\nAMAX:725;o\nAFRT:384;6\nSCAN:600;e\n\n";
  const Fed f = feed(p, pp);
  ASSERT_EQ(f.replies.size(), 1u);
  EXPECT_EQ(f.replies[0].echo, "PP");
  EXPECT_EQ(f.replies[0].body_lines, 5);
  EXPECT_EQ(p.counters().errors(), 0u);
  // One wrong sum drops the reply and is counted.
  const Fed bad = feed(p, "PP\n00P\nDMIN:20;5\n\n");
  EXPECT_TRUE(bad.replies.empty());
  EXPECT_EQ(p.counters().bad_checksum, 1u);
  // TM's time line has no ';': its sum covers the whole line.
  const std::string t = "TM1\n00P\n0000" + std::string(1, ScipParser::checksum("0000", 4)) + "\n\n";
  EXPECT_EQ(feed(p, t).replies.size(), 1u);
}

TEST(ScipParser, Scip11AndScip20SwitchReplies) {
  ScipParser p;
  Fed f = feed(p, "SCIP2.0\n0\n\nSCIP2.0\n0Ee\n\nMD0044072501000\n00P\n\n");
  ASSERT_EQ(f.replies.size(), 3u);
  EXPECT_TRUE(f.replies[0].scip11);
  EXPECT_EQ(f.replies[0].status, "0");
  EXPECT_EQ(f.replies[1].status, "0E");
  EXPECT_EQ(f.replies[2].echo, "MD0044072501000");
  EXPECT_EQ(f.replies[2].status, "00");
}

TEST(ScipParser, FullScanFromEmulatorRoundTrips) {
  ScipParser p;
  const Fed f = feed(p, emulator_scan(44, 725, 0xABCDEF, 1.234f));
  ASSERT_EQ(f.scans.size(), 1u);
  EXPECT_EQ(f.scans[0].values.size(), 682u);
  EXPECT_EQ(f.scans[0].timestamp_ms, 0xABCDEFu);
  for (uint32_t v : f.scans[0].values) {
    ASSERT_EQ(v, 1234u);
  }
}

TEST(ScipParser, EveryBadChecksumDropsTheScanAndIsCounted) {
  const std::string good = emulator_scan(44, 725, 5, 2.0f);
  // Flip one data character of each line in turn (keeps it a legal character).
  for (size_t at = 0; at < good.size(); ++at) {
    if (good[at] == '\n' || at < 16)
      continue;
    std::string bad = good;
    bad[at] = bad[at] == '1' ? '2' : '1';
    ScipParser p;
    const Fed f = feed(p, bad + good);
    ASSERT_EQ(f.scans.size(), 1u) << "flip at " << at;
    EXPECT_GE(p.counters().errors(), 1u) << at;
  }
}

TEST(ScipParser, TruncationAtEveryLengthLosesOnlyTheCutReply) {
  const std::string a = emulator_scan(44, 140, 1, 1.0f);
  const std::string b = emulator_scan(100, 300, 2, 2.0f, false);
  for (size_t k = 0; k < a.size(); ++k) {
    ScipParser p;
    const Fed f = feed(p, a.substr(0, k) + b + b);
    ASSERT_EQ(f.scans.size(), 2u) << "cut at " << k;
    EXPECT_EQ(f.scans[0].timestamp_ms, 2u);
  }
}

TEST(ScipParser, GarbageAndOverlongLinesThenResync) {
  ScipParser p;
  std::string junk(300, 'x');
  junk += "\n\n\n12\nZZ\n";
  const Fed f = feed(p, junk + emulator_scan(44, 725, 9, 3.0f));
  ASSERT_EQ(f.scans.size(), 1u);
  EXPECT_GE(p.counters().line_too_long, 1u);
}

TEST(ScipParser, DataLengthMustMatchTheEcho) {
  // The echo asks for 44..46 (3 values, 9 chars) but the line carries 6 chars.
  ScipParser p;
  const Fed f = feed(p, "GD0044004601\n00P\n00000\n0?X0?X>\n\n");
  EXPECT_TRUE(f.scans.empty());
  EXPECT_EQ(p.counters().bad_length, 1u);
}

}  // namespace
}  // namespace bluefoot::upper
