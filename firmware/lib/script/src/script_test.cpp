// The script grammar (script.h): every command, every error kind, numbers, and the counters.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bluefoot/script/script.h"

namespace bluefoot::script {
namespace {

constexpr ScriptLimits kLimits{0.3f, 1.0f, 0.08f, 0.16f, 0.3f, 0.5f};

ScriptError parse(const std::string& s, ScriptCommand* c) {
  return parse_line(s.data(), s.size(), kLimits, c);
}

TEST(Script, WalkWithEveryKey) {
  ScriptCommand c;
  ASSERT_EQ(parse("walk vx=0.10 vy=-0.02 wz=0.3 gait=trot", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kWalk);
  EXPECT_TRUE(c.has_vx && c.has_vy && c.has_wz && c.has_gait);
  EXPECT_FLOAT_EQ(c.vx_mps, 0.10f);
  EXPECT_FLOAT_EQ(c.vy_mps, -0.02f);
  EXPECT_FLOAT_EQ(c.wz_radps, 0.3f);
  EXPECT_EQ(c.gait, ScriptGait::kTrot);
}

TEST(Script, WalkKeepsUnsetKeysUnset) {
  ScriptCommand c;
  ASSERT_EQ(parse("  walk\twz=-0.3   # turn on the spot", &c), ScriptError::kNone);
  EXPECT_FALSE(c.has_vx);
  EXPECT_FALSE(c.has_gait);
  EXPECT_TRUE(c.has_wz);
  EXPECT_FLOAT_EQ(c.wz_radps, -0.3f);
}

TEST(Script, SimpleCommands) {
  ScriptCommand c;
  ASSERT_EQ(parse("sit", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kSit);
  ASSERT_EQ(parse("stand", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kStand);
  ASSERT_EQ(parse("stop\r", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kStand);
  ASSERT_EQ(parse("off", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kOff);
  ASSERT_EQ(parse("gait walk", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kGait);
  EXPECT_EQ(c.gait, ScriptGait::kWalk);
  ASSERT_EQ(parse("height 0.14", &c), ScriptError::kNone);
  EXPECT_FLOAT_EQ(c.height_m, 0.14f);
  ASSERT_EQ(parse("pose 0.1 -0.05 2e-1", &c), ScriptError::kNone);
  EXPECT_FLOAT_EQ(c.pose_rad[0], 0.1f);
  EXPECT_FLOAT_EQ(c.pose_rad[1], -0.05f);
  EXPECT_FLOAT_EQ(c.pose_rad[2], 0.2f);
}

TEST(Script, EmptyAndCommentLinesAreNothing) {
  ScriptCommand c;
  EXPECT_EQ(parse("", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kNone);
  EXPECT_EQ(parse("   # only a comment", &c), ScriptError::kNone);
  EXPECT_EQ(c.verb, ScriptVerb::kNone);
}

TEST(Script, EveryErrorIsNamed) {
  ScriptCommand c;
  const std::vector<std::pair<std::string, ScriptError>> cases = {
      {std::string(kMaxLineLength + 1, 'a'), ScriptError::kLineTooLong},
      {"walk vx=0.1\x01", ScriptError::kBadCharacter},
      {"walk vx=0.\xC3\xA9", ScriptError::kBadCharacter},
      {"jump", ScriptError::kUnknownCommand},
      {"WALK", ScriptError::kUnknownCommand},
      {"walk speed=1", ScriptError::kUnknownKey},
      {"walk vx", ScriptError::kMissingValue},
      {"walk vx=", ScriptError::kMissingValue},
      {"height", ScriptError::kMissingValue},
      {"pose 0 0", ScriptError::kMissingValue},
      {"walk vx=abc", ScriptError::kBadNumber},
      {"walk vx=0.1.2", ScriptError::kBadNumber},
      {"walk vx=nan", ScriptError::kBadNumber},
      {"walk vx=inf", ScriptError::kBadNumber},
      {"walk vx=1e", ScriptError::kBadNumber},
      {"walk vx=1e999", ScriptError::kBadNumber},
      {"walk vx=1234567890", ScriptError::kBadNumber},
      {"walk vx=-", ScriptError::kBadNumber},
      {"walk vx=0.5", ScriptError::kOutOfRange},
      {"walk wz=-1.5", ScriptError::kOutOfRange},
      {"height 0.5", ScriptError::kOutOfRange},
      {"pose 0 0 1", ScriptError::kOutOfRange},
      {"walk gait=gallop", ScriptError::kUnknownGait},
      {"gait pace", ScriptError::kUnknownGait},
      {"sit now", ScriptError::kTooManyArgs},
      {"height 0.1 0.2", ScriptError::kTooManyArgs},
      {"walk vx=0.1 vx=0.2", ScriptError::kDuplicateKey},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(parse(text, &c), expected) << text;
    EXPECT_EQ(c.verb, ScriptVerb::kNone) << "a refused line must set nothing: " << text;
  }
  EXPECT_STREQ(script_error_name(ScriptError::kBadNumber), "bad_number");
  for (int e = 0; e < static_cast<int>(ScriptError::kCount); ++e) {
    EXPECT_STRNE(script_error_name(static_cast<ScriptError>(e)), "unknown");
  }
}

TEST(Script, Numbers) {
  float v = 0.0f;
  ASSERT_TRUE(parse_number("0.125", 5, &v));
  EXPECT_FLOAT_EQ(v, 0.125f);
  ASSERT_TRUE(parse_number(".5", 2, &v));
  EXPECT_FLOAT_EQ(v, 0.5f);
  ASSERT_TRUE(parse_number("-3.", 3, &v));
  EXPECT_FLOAT_EQ(v, -3.0f);
  ASSERT_TRUE(parse_number("+15e-2", 6, &v));
  EXPECT_FLOAT_EQ(v, 0.15f);
  ASSERT_TRUE(parse_number("000000001", 9, &v));
  EXPECT_FLOAT_EQ(v, 1.0f);
  EXPECT_FALSE(parse_number(".", 1, &v));
  EXPECT_FALSE(parse_number("", 0, &v));
  EXPECT_FALSE(parse_number("1e+", 3, &v));
  EXPECT_FALSE(parse_number("0x10", 4, &v));
}

struct Collected {
  std::vector<ScriptCommand> commands;
};

void collect(void* ctx, const ScriptCommand& c) {
  static_cast<Collected*>(ctx)->commands.push_back(c);
}

TEST(Script, InterpreterRunsLinesAndCountsRejections) {
  Collected got;
  ScriptInterpreter interp(kLimits, &collect, &got);
  const std::string text = "stand\nwalk vx=0.1;bogus line\n\n# c\nwalk vx=9\nsit";
  interp.run(text.data(), text.size());
  ASSERT_EQ(got.commands.size(), 3u);
  EXPECT_EQ(got.commands[0].verb, ScriptVerb::kStand);
  EXPECT_EQ(got.commands[1].verb, ScriptVerb::kWalk);
  EXPECT_EQ(got.commands[2].verb, ScriptVerb::kSit);
  const ScriptCounters& k = interp.counters();
  EXPECT_EQ(k.lines, 5u);
  EXPECT_EQ(k.accepted, 3u);
  EXPECT_EQ(k.rejected, 2u);
  EXPECT_EQ(k.by_error[static_cast<int>(ScriptError::kUnknownCommand)], 1u);
  EXPECT_EQ(k.by_error[static_cast<int>(ScriptError::kOutOfRange)], 1u);
  EXPECT_EQ(k.last_error, ScriptError::kOutOfRange);
  EXPECT_EQ(k.last_error_line, 4u);
}

}  // namespace
}  // namespace bluefoot::script
