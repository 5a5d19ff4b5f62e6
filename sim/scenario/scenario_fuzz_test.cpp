// Scenario mutation fuzz (in-process, so it runs in seconds and under ASan in the host-asan
// preset): seeded random mutants of every shipped scenario -- deleted and doubled lines, numbers
// replaced by boundary and absurd values, wrong types, unknown and duplicate keys, complex keys,
// empty list entries, extra documents, invalid UTF-8, binary junk, truncation, obstacles inside
// the robot, hard pushes -- each parsed and, if accepted, run for a few steps. Every mutant must
// either run to its end or fail with a ScenarioError/SimulationError whose message names the
// file; none may crash, hang or abort (ODE's abort included). BLUEFOOT_SCENARIO_MUTANTS sets the
// number of mutants (default kDefaultMutants; docs/simulator.md reports a 1e5 run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "run/simulation.h"
#include "scenario/scenario.h"

namespace bluefoot::sim {
namespace {

constexpr int kDefaultMutants = 2100;  // 300 per shipped scenario
constexpr double kRunSeconds = 0.01;   // 10 physics steps of every accepted mutant

const char* const kShipped[] = {"stand_flat",        "stand_slope10",   "stand_push",
                                "rough_heightfield", "step_and_stairs", "box_room",
                                "low_battery"};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(const std::string& t) {
  std::vector<std::string> out;
  std::string line;
  std::istringstream in(t);
  while (std::getline(in, line)) {
    out.push_back(line);
  }
  return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    out += l + "\n";
  }
  return out;
}

class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  std::string mutate(const std::string& text) {
    std::string t = text;
    const int n = 1 + pick(3);
    for (int i = 0; i < n; ++i) {
      t = mutate_once(t);
    }
    return t;
  }

 private:
  int pick(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }
  template <size_t N>
  const char* any(const char* const (&a)[N]) {
    return a[pick(static_cast<int>(N))];
  }

  std::string mutate_once(const std::string& text) {
    std::vector<std::string> lines = split_lines(text);
    const int li = lines.empty() ? 0 : pick(static_cast<int>(lines.size()));
    static const char* const kNumbers[] = {"0",
                                           "-0",
                                           "-1",
                                           "1e300",
                                           "-1e300",
                                           "1e-300",
                                           ".nan",
                                           ".inf",
                                           "-.inf",
                                           "nan",
                                           "010",
                                           "0x10",
                                           "86400",
                                           "86401",
                                           "1e13",
                                           "1e-9",
                                           "1e9",
                                           "0.0005",
                                           "1e6",
                                           "-1e6",
                                           "1000",
                                           "100.5",
                                           "0.3",
                                           "2",
                                           "-10",
                                           "99999999999999999999",
                                           "0o17",
                                           "9223372036854775807",
                                           "-9223372036854775808"};
    static const char* const kWrongTypes[] = {"[1, 2]", "{a: 1}", "~",     "abc", "\"\"",
                                              "[~]",    "true",   "[[1]]", "''",  "{}"};
    static const char* const kInserts[] = {
        "bogus_key: 1",
        "? [a, b]\n: 1",
        "terrain: {? [1]}",
        "obstacles: [~]",
        "disturbances:\n  - ~",
        "---\nname: second",
        "obstacles: [{size_m: [0.3, 0.3, 0.3], position_m: [0, 0, 0.1]}]",
        "obstacles: [{size_m: [1e6, 1, 1], position_m: [3, 0, 0.5]}]",
        "obstacles: [{size_m: [-1, 1, 1]}]",
        "disturbances: [{time_s: 0.002, duration_s: 0.005, force_N: [100, 0, 0]}]",
        "disturbances: [{time_s: 0.002, impulse_Ns: [10, -10, 10]}]",
        "terrain: {type: stairs, distance_m: 0, stairs_rise_m: 0.2, stairs_run_m: 0.02}",
        "terrain: {type: heightfield, field_size_m: 50, field_resolution_m: 0.005}",
        "start_xyz_m: [1e300, 0, 0]",
        "seed: 010",
        "name: \"\\xff\\xfe\"",
        "controller: {stand_height_m: 0.3}",
        "physics: {contact_cfm: 1, contact_erp: 1, armature_kgm2: 1}",
    };
    switch (pick(12)) {
      case 0:  // delete a line (a key, a list entry, half a block)
        if (!lines.empty()) {
          lines.erase(lines.begin() + li);
        }
        return join_lines(lines);
      case 1:  // double a line: a duplicate key or list entry
        if (!lines.empty()) {
          lines.insert(lines.begin() + li, lines[static_cast<size_t>(li)]);
        }
        return join_lines(lines);
      case 2:
      case 3:
        return replace_value(lines, li, any(kNumbers));
      case 4:
        return replace_value(lines, li, any(kWrongTypes));
      case 5: {  // insert a line, indented like its neighbour or not at all
        std::string ins = any(kInserts);
        if (!lines.empty() && pick(2) == 0) {
          const std::string& l = lines[static_cast<size_t>(li)];
          ins = l.substr(0, l.find_first_not_of(' ')) + ins;
        }
        lines.insert(lines.begin() + li, ins);
        return join_lines(lines);
      }
      case 6: {  // invalid UTF-8 somewhere
        static const char* const kBad[] = {"\xff\xfe", "\xc0\xaf", "\xed\xa0\x80", "\xe2\x82",
                                           "\xf8\x88\x80\x80\x80"};
        const size_t at = text.empty() ? 0 : static_cast<size_t>(rng_() % text.size());
        return text.substr(0, at) + any(kBad) + text.substr(at);
      }
      case 7: {  // binary junk over a span
        std::string t = text;
        const size_t at = t.empty() ? 0 : static_cast<size_t>(rng_() % t.size());
        const size_t len = 1 + static_cast<size_t>(pick(64));
        for (size_t k = 0; k < len && at + k < t.size(); ++k) {
          t[at + k] = static_cast<char>(rng_() & 0xFF);
        }
        return t;
      }
      case 8:  // truncated
        return text.substr(0, text.empty() ? 0 : static_cast<size_t>(rng_() % text.size()));
      case 9:  // a line's indentation lost
        if (!lines.empty()) {
          std::string& l = lines[static_cast<size_t>(li)];
          l.erase(0, l.find_first_not_of(' ') == std::string::npos ? 0 : l.find_first_not_of(' '));
        }
        return join_lines(lines);
      case 10:  // a top-level key appended
        return text + any(kInserts) + "\n";
      default:  // pure junk
      {
        std::string t(static_cast<size_t>(pick(200)), '\0');
        for (char& c : t) {
          c = static_cast<char>(rng_() & 0xFF);
        }
        return t;
      }
    }
  }

  // The value after "key: " (or after "- ") replaced.
  std::string replace_value(std::vector<std::string> lines, int li, const char* value) {
    if (lines.empty()) {
      return value;
    }
    std::string& l = lines[static_cast<size_t>(li)];
    const size_t colon = l.find(": ");
    if (colon != std::string::npos) {
      l = l.substr(0, colon + 2) + value;
    } else if (l.find("- ") != std::string::npos) {
      l = l.substr(0, l.find("- ") + 2) + value;
    } else {
      l += value;
    }
    return join_lines(lines);
  }

  std::mt19937_64 rng_;
};

int mutant_count() {
  const char* env = std::getenv("BLUEFOOT_SCENARIO_MUTANTS");
  const int n = env != nullptr ? std::atoi(env) : 0;
  return n > 0 ? n : kDefaultMutants;
}

TEST(ScenarioFuzz, EveryMutantRunsOrFailsNamingItsFile) {
  std::vector<std::string> originals;
  for (const char* name : kShipped) {
    originals.push_back(read_file(std::string(BLUEFOOT_SCENARIO_DIR) + "/" + name + ".yaml"));
    ASSERT_FALSE(originals.back().empty()) << name;
  }
  const int total = mutant_count();
  int ran = 0, refused = 0, stopped = 0;
  for (int i = 0; i < total; ++i) {
    const size_t which = static_cast<size_t>(i) % originals.size();
    Mutator m(0x5eed0000ULL + static_cast<uint64_t>(i));
    const std::string text = m.mutate(originals[which]);
    const std::string source =
        std::string("mutant_") + std::to_string(i) + "_of_" + kShipped[which] + ".yaml";
    try {
      Scenario s = parse_scenario(text, source);
      s.duration_s = std::min(s.duration_s, kRunSeconds);
      RunOptions o;  // sensors and LCM publishing on, as in a real run
      Simulation sim(s, o);
      const RunSummary r = sim.run();
      ASSERT_GT(r.steps, 0) << source;
      ++ran;
    } catch (const ScenarioError& e) {
      ASSERT_EQ(std::string(e.what()).rfind(source, 0), 0U) << e.what();
      ++refused;
    } catch (const SimulationError& e) {
      ASSERT_NE(std::string(e.what()).find(source), std::string::npos) << e.what();
      ASSERT_EQ(e.kind(), SimulationError::Kind::kDiverged) << e.what();
      ++stopped;
    }
  }
  std::printf("scenario mutants: %d, ran %d, refused %d, stopped by the divergence guard %d\n",
              total, ran, refused, stopped);
  EXPECT_EQ(ran + refused + stopped, total);
  // The mutations must leave some scenarios valid, or the run path would go untested.
  EXPECT_GT(ran, total / 20);
  EXPECT_GT(refused, total / 5);
}

}  // namespace
}  // namespace bluefoot::sim
