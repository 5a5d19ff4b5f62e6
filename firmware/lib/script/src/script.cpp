#include "bluefoot/script/script.h"

namespace bluefoot::script {

namespace {

constexpr int kMaxWords = 8;      // "walk vx= vy= wz= gait=" is 5; more is always too many
constexpr int kMaxDigits = 9;     // digits in the mantissa: float32 carries about 7
constexpr int kMaxExponent = 30;  // |exponent| larger than this is refused, never overflows

struct Word {
  const char* s;
  size_t len;
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool equals(const Word& w, const char* lit) {
  size_t i = 0;
  for (; i < w.len; ++i) {
    if (lit[i] == '\0' || lit[i] != w.s[i]) {
      return false;
    }
  }
  return lit[i] == '\0';
}

bool parse_gait(const Word& w, ScriptGait* g) {
  if (equals(w, "trot")) {
    *g = ScriptGait::kTrot;
    return true;
  }
  if (equals(w, "walk")) {
    *g = ScriptGait::kWalk;
    return true;
  }
  return false;
}

// A number with its range check: kNone, kBadNumber or kOutOfRange.
ScriptError number_in(const Word& w, float lo, float hi, float* out) {
  float v = 0.0f;
  if (!parse_number(w.s, w.len, &v)) {
    return ScriptError::kBadNumber;
  }
  if (!(v >= lo && v <= hi)) {
    return ScriptError::kOutOfRange;
  }
  *out = v;
  return ScriptError::kNone;
}

ScriptError parse_walk(const Word* words, int n, const ScriptLimits& lim, ScriptCommand* c) {
  for (int i = 1; i < n; ++i) {
    const Word& w = words[i];
    size_t eq = 0;
    while (eq < w.len && w.s[eq] != '=') {
      ++eq;
    }
    const Word key{w.s, eq};
    if (eq == w.len || eq + 1 == w.len) {
      if (equals(key, "vx") || equals(key, "vy") || equals(key, "wz") || equals(key, "gait")) {
        return ScriptError::kMissingValue;
      }
      return ScriptError::kUnknownKey;
    }
    const Word value{w.s + eq + 1, w.len - eq - 1};
    ScriptError e = ScriptError::kNone;
    if (equals(key, "vx")) {
      if (c->has_vx)
        return ScriptError::kDuplicateKey;
      e = number_in(value, -lim.max_speed_mps, lim.max_speed_mps, &c->vx_mps);
      c->has_vx = true;
    } else if (equals(key, "vy")) {
      if (c->has_vy)
        return ScriptError::kDuplicateKey;
      e = number_in(value, -lim.max_speed_mps, lim.max_speed_mps, &c->vy_mps);
      c->has_vy = true;
    } else if (equals(key, "wz")) {
      if (c->has_wz)
        return ScriptError::kDuplicateKey;
      e = number_in(value, -lim.max_turn_radps, lim.max_turn_radps, &c->wz_radps);
      c->has_wz = true;
    } else if (equals(key, "gait")) {
      if (c->has_gait)
        return ScriptError::kDuplicateKey;
      if (!parse_gait(value, &c->gait))
        return ScriptError::kUnknownGait;
      c->has_gait = true;
    } else {
      return ScriptError::kUnknownKey;
    }
    if (e != ScriptError::kNone) {
      return e;
    }
  }
  return ScriptError::kNone;
}

}  // namespace

const char* script_error_name(ScriptError e) {
  switch (e) {
    case ScriptError::kNone:
      return "none";
    case ScriptError::kLineTooLong:
      return "line_too_long";
    case ScriptError::kBadCharacter:
      return "bad_character";
    case ScriptError::kUnknownCommand:
      return "unknown_command";
    case ScriptError::kUnknownKey:
      return "unknown_key";
    case ScriptError::kMissingValue:
      return "missing_value";
    case ScriptError::kBadNumber:
      return "bad_number";
    case ScriptError::kOutOfRange:
      return "out_of_range";
    case ScriptError::kUnknownGait:
      return "unknown_gait";
    case ScriptError::kTooManyArgs:
      return "too_many_args";
    case ScriptError::kDuplicateKey:
      return "duplicate_key";
    case ScriptError::kCount:
      break;
  }
  return "unknown";
}

bool parse_number(const char* s, size_t len, float* out) {
  size_t i = 0;
  bool negative = false;
  if (i < len && (s[i] == '+' || s[i] == '-')) {
    negative = s[i] == '-';
    ++i;
  }
  // Mantissa as an integer of at most kMaxDigits digits and a decimal exponent: exact in int32.
  int32_t mantissa = 0;
  int digits = 0, frac_digits = 0;
  while (i < len && is_digit(s[i])) {
    if (++digits > kMaxDigits)
      return false;
    mantissa = mantissa * 10 + (s[i] - '0');
    ++i;
  }
  if (i < len && s[i] == '.') {
    ++i;
    while (i < len && is_digit(s[i])) {
      if (++digits > kMaxDigits)
        return false;
      mantissa = mantissa * 10 + (s[i] - '0');
      ++frac_digits;
      ++i;
    }
  }
  if (digits == 0) {
    return false;
  }
  int32_t exponent = 0;
  if (i < len && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < len && (s[i] == '+' || s[i] == '-')) {
      exp_negative = s[i] == '-';
      ++i;
    }
    int exp_digits = 0;
    while (i < len && is_digit(s[i])) {
      if (++exp_digits > 2)
        return false;
      exponent = exponent * 10 + (s[i] - '0');
      ++i;
    }
    if (exp_digits == 0)
      return false;
    if (exp_negative)
      exponent = -exponent;
  }
  if (i != len) {
    return false;
  }
  exponent -= frac_digits;
  if (exponent > kMaxExponent || exponent < -kMaxExponent - kMaxDigits) {
    return false;
  }
  // Scale in double-free float steps; every step is bounded, the result always finite.
  float v = static_cast<float>(mantissa);
  for (int32_t k = 0; k < exponent; ++k)
    v *= 10.0f;
  for (int32_t k = 0; k > exponent; --k)
    v /= 10.0f;
  *out = negative ? -v : v;
  return true;
}

ScriptError parse_line(const char* line, size_t len, const ScriptLimits& limits,
                       ScriptCommand* out) {
  *out = ScriptCommand{};
  if (len > kMaxLineLength) {
    return ScriptError::kLineTooLong;
  }
  // Split into words up to a comment; refuse control and non-ASCII bytes.
  Word words[kMaxWords];
  int n = 0;
  size_t i = 0;
  while (i < len) {
    const char c = line[i];
    if (c == '#')
      break;
    if (is_space(c)) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < len && !is_space(line[i]) && line[i] != '#') {
      const auto b = static_cast<unsigned char>(line[i]);
      if (b < 0x20 || b > 0x7E)
        return ScriptError::kBadCharacter;
      ++i;
    }
    if (n == kMaxWords)
      return ScriptError::kTooManyArgs;
    words[n++] = Word{line + start, i - start};
  }
  // Characters after a '#' are a comment, but still only printable ASCII.
  for (; i < len; ++i) {
    const auto b = static_cast<unsigned char>(line[i]);
    if ((b < 0x20 && b != '\t' && b != '\r') || b > 0x7E)
      return ScriptError::kBadCharacter;
  }
  if (n == 0) {
    return ScriptError::kNone;
  }
  const Word& verb = words[0];
  ScriptCommand c;
  ScriptError e = ScriptError::kNone;
  if (equals(verb, "sit") || equals(verb, "stand") || equals(verb, "stop") || equals(verb, "off")) {
    if (n > 1)
      return ScriptError::kTooManyArgs;
    c.verb = equals(verb, "sit")   ? ScriptVerb::kSit
             : equals(verb, "off") ? ScriptVerb::kOff
                                   : ScriptVerb::kStand;
  } else if (equals(verb, "walk")) {
    c.verb = ScriptVerb::kWalk;
    e = parse_walk(words, n, limits, &c);
  } else if (equals(verb, "gait")) {
    c.verb = ScriptVerb::kGait;
    if (n < 2)
      return ScriptError::kMissingValue;
    if (n > 2)
      return ScriptError::kTooManyArgs;
    if (!parse_gait(words[1], &c.gait))
      return ScriptError::kUnknownGait;
    c.has_gait = true;
  } else if (equals(verb, "height")) {
    c.verb = ScriptVerb::kHeight;
    if (n < 2)
      return ScriptError::kMissingValue;
    if (n > 2)
      return ScriptError::kTooManyArgs;
    e = number_in(words[1], limits.min_height_m, limits.max_height_m, &c.height_m);
  } else if (equals(verb, "pose")) {
    c.verb = ScriptVerb::kPose;
    if (n < 4)
      return ScriptError::kMissingValue;
    if (n > 4)
      return ScriptError::kTooManyArgs;
    for (int k = 0; k < 3 && e == ScriptError::kNone; ++k) {
      const float lim = k < 2 ? limits.max_tilt_rad : limits.max_yaw_rad;
      e = number_in(words[1 + k], -lim, lim, &c.pose_rad[k]);
    }
  } else {
    return ScriptError::kUnknownCommand;
  }
  if (e != ScriptError::kNone) {
    return e;
  }
  *out = c;
  return ScriptError::kNone;
}

void ScriptInterpreter::run_line(const char* line, size_t len) {
  ScriptCommand c;
  const ScriptError e = parse_line(line, len, limits_, &c);
  if (e == ScriptError::kNone && c.verb == ScriptVerb::kNone) {
    return;  // empty or comment
  }
  ++counters_.lines;
  if (e != ScriptError::kNone) {
    ++counters_.rejected;
    ++counters_.by_error[static_cast<int>(e)];
    counters_.last_error = e;
    counters_.last_error_line = counters_.lines;
    return;
  }
  ++counters_.accepted;
  if (sink_ != nullptr) {
    sink_(context_, c);
  }
}

void ScriptInterpreter::run(const char* text, size_t len) {
  size_t start = 0;
  for (size_t i = 0; i <= len; ++i) {
    if (i == len || text[i] == '\n' || text[i] == ';') {
      if (i > start || i < len) {
        run_line(text + start, i - start);
      }
      start = i + 1;
    }
  }
}

}  // namespace bluefoot::script
