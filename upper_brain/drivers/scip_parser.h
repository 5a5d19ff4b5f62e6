// SCIP 2.0 replies of a Hokuyo URG as a byte-in state machine (no I/O, no clock): push() each byte
// from the sensor, read a reply or a scan when it returns one. Every line's checksum is verified
// (status, time stamp, each data line); the data length must match what the echoed MD/GD command
// asked for. On any error the reply is dropped, the error counted, and the parser hunts for the
// next reply: a blank line, or a line that is itself a valid echo, starts one again, so after a
// corrupted stretch the first intact reply that follows a line feed is parsed
// (docs/upper_brain.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bluefoot::upper {

constexpr size_t kScipMaxLine = 80;  ///< longest line the parser holds (data: 64 + sum)
constexpr int kScipMaxSteps = 1081;  ///< the largest step count of any URG model

/// A reply to a command (the echo and its status), MD/GD acknowledgements included.
struct ScipReply {
  std::string echo;     ///< the command as echoed, e.g. "SCIP2.0", "MD0044072501000"
  std::string status;   ///< "00", "99", "0E", ...; one character for a SCIP 1.1 reply
  bool scip11 = false;  ///< the status had no checksum (SCIP 1.1 format)
  int body_lines = 0;   ///< lines between status and the blank line (checksum verified)
};

/// One range scan from an MD/GD reply.
struct ScipScan {
  std::string echo;
  int start_step = 0, end_step = 0, cluster = 1;
  int remaining = 0;             ///< MD: scans still to come (0 = endless)
  uint32_t timestamp_ms = 0;     ///< the sensor's 24-bit millisecond counter
  std::vector<uint32_t> values;  ///< mm; values below DMIN (20) are error codes
};

struct ScipCounters {
  uint64_t bytes = 0;
  uint64_t replies = 0;
  uint64_t scans = 0;
  uint64_t bad_checksum = 0;
  uint64_t bad_length = 0;       ///< a data line or block of the wrong length
  uint64_t bad_character = 0;    ///< a data character outside 0x30..0x6F
  uint64_t unexpected_line = 0;  ///< a line that fits no state (garbage, a lost blank line)
  uint64_t line_too_long = 0;
  uint64_t errors() const {
    return bad_checksum + bad_length + bad_character + unexpected_line + line_too_long;
  }
};

class ScipParser {
 public:
  enum class Event { kNone, kReply, kScan };

  /// Consumes one byte; returns kReply or kScan when it completed one (valid until the next push).
  Event push(uint8_t byte);
  const ScipReply& reply() const { return reply_; }
  const ScipScan& scan() const { return scan_; }
  const ScipCounters& counters() const { return counters_; }
  /// Forgets any partial line and reply (after a reconnect).
  void reset();

  /// The checksum character of `n` bytes.
  static char checksum(const char* s, size_t n);

 private:
  enum class State { kHunt, kEcho, kStatus, kTimestamp, kData, kBody, kEnd };

  Event line_done();
  Event start_echo();
  void fail(uint64_t* counter);
  bool parse_range_echo(const std::string& echo);
  Event finish_scan();

  State state_ = State::kEcho;
  std::string line_;
  bool overflow_ = false;
  bool range_reply_ = false;  ///< the echo is MD or GD
  std::string data_;          ///< data characters of the scan so far
  size_t data_expected_ = 0;
  ScipReply reply_;
  ScipScan scan_;
  ScipCounters counters_;
};

}  // namespace bluefoot::upper
