#include "scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bluefoot/params/param_table.h"

namespace bluefoot::sim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ParsesEveryShippedScenario) {
  for (const char* name : {"stand_flat", "stand_slope10", "stand_push", "rough_heightfield",
                           "step_and_stairs", "box_room", "low_battery"}) {
    const std::string path = std::string(BLUEFOOT_SCENARIO_DIR) + "/" + name + ".yaml";
    const Scenario s = load_scenario(path);
    EXPECT_EQ(s.name, name);
    EXPECT_GT(s.duration_s, 0.0);
  }
  const Scenario slope = load_scenario(std::string(BLUEFOOT_SCENARIO_DIR) + "/stand_slope10.yaml");
  EXPECT_NEAR(slope.world.terrain.slope_rad, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(slope.world.physics.friction, 0.8);
}

TEST(Scenario, BadValueNamesFileKeyAndExpectation) {
  const std::string e = error_of("name: x\nterrain:\n  type: slope\n  slope_deg: steep\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'terrain.slope_deg'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number (degrees)"), std::string::npos) << e;
  EXPECT_NE(e.find("'steep'"), std::string::npos) << e;
}

TEST(Scenario, EmptyDocumentIsAnErrorNotAllDefaults) {
  for (const char* text : {"", "\n# only a comment\n", "~\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find("empty document"), std::string::npos) << "text: '" << text << "' -> " << e;
  }
}

TEST(Scenario, OutOfRangeUnknownKeyAndBadChoiceAreErrors) {
  EXPECT_NE(error_of("physics: {friction: -1}").find("'physics.friction'"), std::string::npos);
  const std::string typo = error_of("duraton_s: 5\n");
  EXPECT_NE(typo.find("'duraton_s'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("no such key"), std::string::npos) << typo;
  const std::string choice = error_of("terrain: {type: lava}");
  EXPECT_NE(choice.find("one of 'flat'"), std::string::npos) << choice;
  EXPECT_NE(error_of("disturbances:\n  - {force_N: [1, 2]}\n").find("'disturbances[0].force_N'"),
            std::string::npos);
  EXPECT_NE(error_of("terrain: [1, 2]").find("expected a mapping"), std::string::npos);
  EXPECT_NE(error_of("name: [unclosed").find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("seed: 1.5").find("'seed'"), std::string::npos);
}

// The controller's defaults and ranges are the parameter table's `stand` rows (stand.toml).
TEST(Scenario, ControllerKeysFollowTheParameterTable) {
  const Scenario s = parse_scenario("name: x\n", "ok.yaml");
  EXPECT_EQ(s.controller.rise_s, static_cast<double>(params::kStandDefaults.rise_s));
  EXPECT_EQ(s.controller.foot_radius_m, static_cast<double>(params::kStandDefaults.foot_radius_m));
  const params::ParamInfo* rise = params::param_find("stand.rise_s");
  ASSERT_NE(rise, nullptr);
  const std::string e = error_of("controller: {rise_s: 0.05}\n");
  EXPECT_NE(e.find("'controller.rise_s'"), std::string::npos) << e;
  EXPECT_NE(e.find("a number (s) in [0.1, 60]"), std::string::npos) << e;
  // The schema's decimal bound itself is accepted although float32 0.3f exceeds 0.3.
  EXPECT_EQ(parse_scenario("controller: {sit_height_m: 0.3}\n", "ok.yaml").controller.sit_height_m,
            0.3);
}

// --- issue 13: every class of bad input is a ScenarioError naming the file, never an abort ---

TEST(ScenarioInput, ComplexAndEmptyKeysAreErrors) {
  for (const char* text : {"? [a, b]\n: 1\n", "terrain: {? [1]}\n", "name: x\n? {a: 1}\n: 2\n"}) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind("bad.yaml: ", 0), 0U) << text << " -> " << e;
    EXPECT_NE(e.find("keys that are plain text"), std::string::npos) << e;
  }
}

TEST(ScenarioInput, InvalidUtf8IsRefusedBeforeAnythingRuns) {
  for (const char* text : {"name: \"\xff\xfe\"\n",
                           "name: a\xc0\xaf"
                           "b\n",
                           "name: \xed\xa0\x80\n", "name: x\xe2\x82\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("bad.yaml: not valid UTF-8"), std::string::npos) << e;
  }
  EXPECT_EQ(parse_scenario("name: \"Gr\xc3\xbc\xc3\x9f"
                           "e \xe2\x9c\x93\"\n",
                           "ok.yaml")
                .name,
            "Gr\xc3\xbc\xc3\x9f"
            "e \xe2\x9c\x93");
}

TEST(ScenarioInput, DuplicateKeysAndExtraDocumentsAreErrors) {
  std::string e = error_of("duration_s: 5\nduration_s: 6\n");
  EXPECT_NE(e.find("'duration_s': expected each key once"), std::string::npos) << e;
  e = error_of("physics: {friction: 0.5, friction: 99}\n");  // the second one unchecked before
  EXPECT_NE(e.find("'physics.friction': expected each key once"), std::string::npos) << e;
  e = error_of("name: a\n---\nname: b\n");
  EXPECT_NE(e.find("expected one YAML document, got 2"), std::string::npos) << e;
}

TEST(ScenarioInput, IntegersAreDecimalOnly) {
  // YAML 1.2 would read 010 as octal 8 and 0x10 as 16: refused, with what is accepted.
  for (const char* text : {"seed: 010\n", "seed: 0x10\n", "seed: 0o7\n", "seed: 1e3\n",
                           "seed: -1\n", "physics: {iterations: 020}\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("expected a decimal integer in"), std::string::npos) << text << " -> " << e;
  }
  EXPECT_EQ(parse_scenario("seed: 10\n", "ok.yaml").seed, 10U);
  EXPECT_EQ(parse_scenario("seed: 0\n", "ok.yaml").seed, 0U);
}

TEST(ScenarioInput, EmptyListEntriesAreErrors) {
  for (const char* text : {"obstacles: [~]\n", "disturbances:\n  - ~\n", "commands: [null]\n",
                           "sensors: {lidars: [~]}\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("[0]': expected a mapping (an empty entry is not all defaults)"),
              std::string::npos)
        << text << " -> " << e;
  }
}

TEST(ScenarioInput, EveryValueHasItsPhysicalBound) {
  struct Case {
    const char* text;
    const char* key;
  };
  for (const Case& c :
       {Case{"obstacles: [{size_m: [-0.3, 0.3, 0.3]}]", "'obstacles[0].size_m'"},
        Case{"obstacles: [{size_m: [1e6, 1, 1]}]", "'obstacles[0].size_m'"},
        Case{"obstacles: [{size_m: [0, 1, 1]}]", "'obstacles[0].size_m'"},
        Case{"obstacles: [{position_m: [1e300, 0, 0]}]", "'obstacles[0].position_m'"},
        Case{"start_xyz_m: [1e300, 0, 0]", "'start_xyz_m'"},
        Case{"disturbances: [{force_N: [1000, 0, 0]}]", "'disturbances[0].force_N'"},
        Case{"disturbances: [{impulse_Ns: [100, 0, 0]}]", "'disturbances[0].impulse_Ns'"},
        Case{"disturbances: [{point_B_m: [5, 0, 0]}]", "'disturbances[0].point_B_m'"},
        Case{"sensors: {imu: {gyro: {bias: [1e9, 0, 0]}}}", "'sensors.imu.gyro.bias'"},
        Case{"sensors: {lidars: [{mount_B_m: [0, 0, 7]}]}", "'sensors.lidars[0].mount_B_m'"},
        Case{"duration_s: 1e13", "'duration_s'"}, Case{"duration_s: 1e-9", "'duration_s'"},
        Case{"terrain: {type: heightfield, field_size_m: 50, field_resolution_m: 0.005}",
             "'terrain.field_resolution_m'"}}) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.key), std::string::npos) << c.text << " -> " << e;
    EXPECT_NE(e.find("expected"), std::string::npos) << e;
  }
}

TEST(ScenarioInput, OverridesAreCheckedLikeTheirKeysWithTheSameWords) {
  struct Case {
    const char* file_text;
    ScenarioOverrides o;
  };
  auto with = [](auto set) {
    ScenarioOverrides o;
    set(o);
    return o;
  };
  const Case cases[] = {
      {"duration_s: 1e13\n", with([](ScenarioOverrides& o) { o.duration_s = "1e13"; })},
      {"duration_s: 1e-9\n", with([](ScenarioOverrides& o) { o.duration_s = "1e-9"; })},
      {"duration_s: 1e9\n", with([](ScenarioOverrides& o) { o.duration_s = "1e9"; })},
      {"seed: 010\n", with([](ScenarioOverrides& o) { o.seed = "010"; })},
      {"seed: -1\n", with([](ScenarioOverrides& o) { o.seed = "-1"; })},
      {"physics: {friction: -1}\n", with([](ScenarioOverrides& o) { o.friction = "-1"; })},
      {"physics: {friction: 1e9}\n", with([](ScenarioOverrides& o) { o.friction = "1e9"; })},
      {"physics: {iterations: 0}\n", with([](ScenarioOverrides& o) { o.iterations = "0"; })},
      {"physics: {iterations: 2.5}\n", with([](ScenarioOverrides& o) { o.iterations = "2.5"; })},
      {"physics: {stepper: fast}\n", with([](ScenarioOverrides& o) { o.stepper = "fast"; })},
      {"commands: [{speed_mps: 5}]\n", with([](ScenarioOverrides& o) { o.speed_mps = "5"; })},
      {"commands: [{turn_radps: -4}]\n", with([](ScenarioOverrides& o) { o.turn_radps = "-4"; })},
      {"commands: [{gait: gallop}]\n", with([](ScenarioOverrides& o) { o.gait = "gallop"; })},
  };
  for (const Case& c : cases) {
    const std::string from_file = error_of(c.file_text);
    ASSERT_FALSE(from_file.empty()) << c.file_text;
    Scenario s = parse_scenario("name: x\n", "ok.yaml");
    std::string from_cli;
    try {
      apply_overrides(s, c.o);
    } catch (const ScenarioError& e) {
      from_cli = e.what();
    }
    ASSERT_FALSE(from_cli.empty()) << c.file_text;
    EXPECT_EQ(from_cli.rfind("--", 0), 0U) << from_cli;
    // The same words from "expected" on (the file names its line, the command line does not).
    const std::string want = from_file.substr(from_file.find("expected"));
    const std::string got = from_cli.substr(from_cli.find("expected"));
    EXPECT_EQ(got, want.substr(0, want.find(" (line"))) << c.file_text;
  }
  Scenario s = parse_scenario("name: x\n", "ok.yaml");
  ScenarioOverrides o;
  o.duration_s = "2.5";
  o.seed = "9007199254740993";
  o.speed_mps = "-1e-3";
  apply_overrides(s, o);
  EXPECT_EQ(s.duration_s, 2.5);
  EXPECT_EQ(s.seed, 9007199254740993ULL);
  ASSERT_EQ(s.commands.size(), 1U);
  EXPECT_EQ(s.commands[0].speed_mps, -1e-3);
}

TEST(ScenarioInput, OnlyBoundedRegularFilesAreRead) {
  for (const char* path : {"/dev/zero", "/dev/null", "/tmp"}) {
    try {
      load_scenario(path);
      ADD_FAILURE() << path;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(path) + ": not a regular file"),
                std::string::npos)
          << e.what();
    }
  }
  const std::string big = ::testing::TempDir() + "/big_scenario.yaml";
  {
    std::ofstream f(big);
    f << "name: big\n";
    for (size_t i = 0; i < kMaxScenarioBytes / 10 + 10; ++i) {
      f << "#234567890";
    }
  }
  try {
    load_scenario(big);
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}

TEST(Scenario, MissingFileIsAnError) {
  try {
    load_scenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace bluefoot::sim
