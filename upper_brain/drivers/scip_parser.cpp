#include "drivers/scip_parser.h"

#include <algorithm>
#include <cctype>

namespace bluefoot::upper {

namespace {

bool all_digits(const std::string& s, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) {
      return false;
    }
  }
  return true;
}

int number(const std::string& s, size_t from, size_t n) {
  int v = 0;
  for (size_t i = from; i < from + n; ++i) {
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

// The echo of a SCIP 2.0 command this parser knows, in its exact shape: a garbage line that merely
// starts with two capitals must not open a reply (it would swallow the next one's lines).
bool looks_like_echo(const std::string& s) {
  if (s == "SCIP2.0" || s == "BM" || s == "QT" || s == "RS" || s == "VV" || s == "PP" ||
      s == "II") {
    return true;
  }
  if (s.size() < 3) {
    return false;
  }
  const std::string cmd = s.substr(0, 2);
  if (cmd == "MD" || cmd == "MS") {
    return s.size() == 15 && all_digits(s, 2, 15);
  }
  if (cmd == "GD" || cmd == "GS") {
    return s.size() == 12 && all_digits(s, 2, 12);
  }
  if (cmd == "TM") {
    return s.size() == 3 && s[2] >= '0' && s[2] <= '2';
  }
  if (cmd == "SS") {
    return s.size() == 8 && all_digits(s, 2, 8);
  }
  if (cmd == "CR") {
    return s.size() == 4 && all_digits(s, 2, 4);
  }
  return false;
}

}  // namespace

char ScipParser::checksum(const char* s, size_t n) {
  unsigned sum = 0;
  for (size_t i = 0; i < n; ++i) {
    sum += static_cast<unsigned char>(s[i]);
  }
  return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

void ScipParser::reset() {
  state_ = State::kEcho;
  line_.clear();
  overflow_ = false;
  data_.clear();
}

void ScipParser::fail(uint64_t* counter) {
  ++*counter;
  state_ = State::kHunt;
}

ScipParser::Event ScipParser::push(uint8_t byte) {
  ++counters_.bytes;
  if (byte != '\n') {
    if (line_.size() < kScipMaxLine) {
      line_ += static_cast<char>(byte);
    } else if (!overflow_) {
      overflow_ = true;
      fail(&counters_.line_too_long);
    }
    return Event::kNone;
  }
  Event e = Event::kNone;
  if (overflow_) {
    overflow_ = false;  // the rest of an over-long line: still hunting
  } else {
    e = line_done();
  }
  line_.clear();
  return e;
}

bool ScipParser::parse_range_echo(const std::string& echo) {
  const std::string cmd = echo.substr(0, 2);
  range_reply_ = (cmd == "MD" && echo.size() == 15) || (cmd == "GD" && echo.size() == 12);
  if (!range_reply_) {
    return true;
  }
  scan_.echo = echo;
  scan_.start_step = number(echo, 2, 4);
  scan_.end_step = number(echo, 6, 4);
  scan_.cluster = std::max(1, number(echo, 10, 2));
  scan_.remaining = cmd == "MD" ? number(echo, 13, 2) : 0;
  if (scan_.end_step < scan_.start_step || scan_.end_step >= kScipMaxSteps) {
    return false;
  }
  const int steps = (scan_.end_step - scan_.start_step) / scan_.cluster + 1;
  data_expected_ = static_cast<size_t>(steps) * 3;
  return true;
}

ScipParser::Event ScipParser::start_echo() {
  // The whole line, or (after garbage without a line feed) its last 15 or 12 characters if they
  // are an MD or GD echo: the range replies are what must not be lost.
  std::string echo = line_;
  if (!looks_like_echo(echo)) {
    echo.clear();
    for (size_t n : {size_t{15}, size_t{12}}) {
      if (line_.size() > n && looks_like_echo(line_.substr(line_.size() - n)) &&
          (line_[line_.size() - n] == 'M' || line_[line_.size() - n] == 'G')) {
        echo = line_.substr(line_.size() - n);
        break;
      }
    }
  }
  if (echo.empty() || !parse_range_echo(echo)) {
    return Event::kNone;
  }
  reply_ = ScipReply{};
  reply_.echo = echo;
  state_ = State::kStatus;
  return Event::kNone;
}

ScipParser::Event ScipParser::finish_scan() {
  scan_.values.resize(data_.size() / 3);
  for (size_t i = 0; i < scan_.values.size(); ++i) {
    const auto c = [&](size_t k) { return static_cast<uint32_t>(data_[3 * i + k] - 0x30); };
    scan_.values[i] = c(0) << 12 | c(1) << 6 | c(2);
  }
  ++counters_.scans;
  return Event::kScan;
}

ScipParser::Event ScipParser::line_done() {
  const std::string& l = line_;
  switch (state_) {
    case State::kHunt:
      if (l.empty()) {
        state_ = State::kEcho;
      } else {
        start_echo();  // a line that is a valid echo restarts at once
      }
      return Event::kNone;
    case State::kEcho:
      if (!l.empty()) {
        start_echo();
        if (state_ != State::kStatus) {
          fail(&counters_.unexpected_line);
        }
      }
      return Event::kNone;
    case State::kStatus: {
      if (l.size() == 1 && (reply_.echo == "SCIP2.0" || l == "E")) {
        reply_.status = l;  // SCIP 1.1: a bare status character
        reply_.scip11 = true;
        state_ = State::kEnd;
        return Event::kNone;
      }
      if (l.size() != 3 || checksum(l.data(), 2) != l[2]) {
        fail(l.size() == 3 ? &counters_.bad_checksum : &counters_.unexpected_line);
        start_echo();
        return Event::kNone;
      }
      reply_.status = l.substr(0, 2);
      const bool data_follows = range_reply_ && ((reply_.echo[0] == 'M' && reply_.status == "99") ||
                                                 (reply_.echo[0] == 'G' && reply_.status == "00"));
      state_ = data_follows ? State::kTimestamp : State::kBody;
      return Event::kNone;
    }
    case State::kTimestamp:
      if (l.size() != 5 || checksum(l.data(), 4) != l[4]) {
        fail(l.size() == 5 ? &counters_.bad_checksum : &counters_.bad_length);
        start_echo();
        return Event::kNone;
      }
      scan_.timestamp_ms = 0;
      for (int i = 0; i < 4; ++i) {
        const int c = l[static_cast<size_t>(i)] - 0x30;
        if (c < 0 || c > 0x3F) {
          fail(&counters_.bad_character);
          return Event::kNone;
        }
        scan_.timestamp_ms = scan_.timestamp_ms << 6 | static_cast<uint32_t>(c);
      }
      data_.clear();
      state_ = State::kData;
      return Event::kNone;
    case State::kData: {
      const size_t want = std::min<size_t>(64, data_expected_ - data_.size());
      if (l.size() != want + 1) {
        fail(&counters_.bad_length);
        start_echo();
        return Event::kNone;
      }
      if (checksum(l.data(), want) != l[want]) {
        fail(&counters_.bad_checksum);
        start_echo();
        return Event::kNone;
      }
      for (size_t i = 0; i < want; ++i) {
        if (l[i] < 0x30 || l[i] > 0x6F) {
          fail(&counters_.bad_character);
          return Event::kNone;
        }
      }
      data_.append(l, 0, want);
      if (data_.size() == data_expected_) {
        state_ = State::kEnd;
      }
      return Event::kNone;
    }
    case State::kBody:
      if (l.empty()) {
        state_ = State::kEcho;
        ++counters_.replies;
        return Event::kReply;
      }
      // VV/PP/II lines are "NAME:value;" + sum, the sum over "NAME:value" (without the ';': the
      // SCIP 2.0 specification's PP example, e.g. "DMIN:20;4"); TM's time line has no ';'.
      if (l.size() < 2 ||
          checksum(l.data(), l.size() - (l.size() >= 3 && l[l.size() - 2] == ';' ? 2 : 1)) !=
              l.back()) {
        fail(&counters_.bad_checksum);
        start_echo();
        return Event::kNone;
      }
      ++reply_.body_lines;
      return Event::kNone;
    case State::kEnd:
      if (!l.empty()) {
        fail(&counters_.unexpected_line);
        start_echo();
        return Event::kNone;
      }
      state_ = State::kEcho;
      if (range_reply_ && !reply_.scip11 && !data_.empty()) {
        return finish_scan();
      }
      ++counters_.replies;
      return Event::kReply;
  }
  return Event::kNone;
}

}  // namespace bluefoot::upper
