#include "scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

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
