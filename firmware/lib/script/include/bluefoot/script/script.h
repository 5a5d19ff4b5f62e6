// The motion brain's script interpreter (thesis 3.1.1: scripts from the ground station, routed
// by the TM4C to the RM48). The thesis ran Squirrel; BlueFoot keeps a small, bounded command
// language instead, because the RM48 has no heap. Portable: no heap, no exceptions, no libc
// number parsing (the decimal reader is bounded and locale-free).
//
// Grammar (one command per line; lines end at '\n' or ';'; '#' starts a comment to the line end;
// words separated by spaces or tabs; keywords and keys are lower case):
//
//   line    := [command] [comment]
//   command := "sit" | "stand" | "stop" | "off"
//            | "walk" {key "=" number | "gait=" gaitname}
//            | "gait" gaitname
//            | "height" number
//            | "pose" number number number
//   key     := "vx" | "vy" | "wz"              (m/s, m/s, rad/s; body frame, REP-103)
//   gaitname:= "trot" | "walk"
//   number  := ["+"|"-"] digits ["." digits] [("e"|"E") ["+"|"-"] digits]   (or ".5")
//
//   sit            sit down (joint-space motion to the sitting pose)
//   stand, stop    stand (from sitting: stand up; from walking: stop walking)
//   off            servos limp (no targets sent)
//   walk ...       walk with the given velocity; keys not given keep their last value
//   gait G         choose the gait for the next or the current walk
//   height H       trunk height over the ground, m
//   pose R P Y     trunk roll, pitch, yaw relative to the heading frame, rad
//
// Every number is checked against ScriptLimits. A malformed line is rejected as a whole (nothing
// of it takes effect), counted, and named by its ScriptError; later lines still run.
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::script {

enum class ScriptError : uint8_t {
  kNone = 0,
  kLineTooLong,     ///< more than kMaxLineLength characters
  kBadCharacter,    ///< a byte outside printable ASCII, tab, CR
  kUnknownCommand,  ///< first word is no command
  kUnknownKey,      ///< walk key other than vx, vy, wz, gait
  kMissingValue,    ///< a key without "=value" or a command without its argument
  kBadNumber,       ///< not a number in the grammar (or too many digits)
  kOutOfRange,      ///< a number outside its ScriptLimits range
  kUnknownGait,     ///< gait other than trot or walk
  kTooManyArgs,     ///< words after the command's arguments
  kDuplicateKey,    ///< the same walk key twice on one line
  kCount,
};

/// Short name of an error ("bad_number"), for counters and logs.
const char* script_error_name(ScriptError e);

enum class ScriptGait : uint8_t { kTrot = 0, kWalk = 1 };

enum class ScriptVerb : uint8_t { kNone = 0, kSit, kStand, kOff, kWalk, kGait, kHeight, kPose };

/// One accepted command. For kWalk, `has_*` say which fields the line set.
struct ScriptCommand {
  ScriptVerb verb = ScriptVerb::kNone;
  bool has_vx = false, has_vy = false, has_wz = false, has_gait = false;
  float vx_mps = 0.0f;    ///< forward velocity, body x
  float vy_mps = 0.0f;    ///< lateral velocity, body y
  float wz_radps = 0.0f;  ///< turn rate about body z
  ScriptGait gait = ScriptGait::kTrot;
  float height_m = 0.0f;   ///< kHeight
  float pose_rad[3] = {};  ///< kPose: roll, pitch, yaw
};

/// The ranges a command must lie in (the application fills them from its parameter table).
struct ScriptLimits {
  float max_speed_mps;   ///< |vx|, |vy| at most this
  float max_turn_radps;  ///< |wz| at most this
  float min_height_m, max_height_m;
  float max_tilt_rad;  ///< |roll|, |pitch| at most this
  float max_yaw_rad;   ///< |yaw| at most this
};

inline constexpr size_t kMaxLineLength = 96;

/// Parses one line (without its terminator). kNone with verb kNone: an empty or comment line.
ScriptError parse_line(const char* line, size_t len, const ScriptLimits& limits,
                       ScriptCommand* out);

/// Parses a bounded decimal number (grammar above) from exactly [s, s+len); false if malformed.
bool parse_number(const char* s, size_t len, float* out);

struct ScriptCounters {
  uint32_t lines;     ///< non-empty lines seen
  uint32_t accepted;  ///< commands that took effect
  uint32_t rejected;  ///< lines refused
  uint32_t by_error[static_cast<int>(ScriptError::kCount)];
  ScriptError last_error;
  uint32_t last_error_line;  ///< index (from 1) of the last refused line, over all texts
};

/// Receives each accepted command, in order.
using ScriptSink = void (*)(void* context, const ScriptCommand& command);

/// Splits texts into lines and runs each one. Bounded: at most `len` bytes are read per call.
class ScriptInterpreter {
 public:
  ScriptInterpreter(const ScriptLimits& limits, ScriptSink sink, void* context)
      : limits_(limits), sink_(sink), context_(context) {}
  /// Runs every line of one script text (a packet's payload). A line that runs past the end of
  /// the text is taken as ended there (one packet holds whole lines).
  void run(const char* text, size_t len);
  const ScriptCounters& counters() const { return counters_; }
  const ScriptLimits& limits() const { return limits_; }

 private:
  void run_line(const char* line, size_t len);

  ScriptLimits limits_;
  ScriptSink sink_;
  void* context_;
  ScriptCounters counters_{};
};

}  // namespace bluefoot::script
