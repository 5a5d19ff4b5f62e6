// The `faults:` scenario key: what it accepts and the errors that name file, key and expectation.
#include "scenario/faults.h"

#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario.h"

namespace bluefoot::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario("name: t\n" + yaml, "f.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Faults, ParsesLinksAndServos) {
  const Scenario s = parse_scenario(
      "name: t\nfaults:\n  links:\n"
      "    - {link: gs_tm4c, bit_error_rate: 1.0e-4, drop_rate: 0.01, cut_s: [[5, 7], [9, 9.5]]}\n"
      "    - {link: servo_bus, drop_rate: 0.001}\n"
      "  servos:\n    - {id: 7, silent_s: [[3, 4]], corrupt_rate: 0.002}\n",
      "f.yaml");
  ASSERT_EQ(s.faults.links.size(), 2u);
  const LinkFaults* g = s.faults.link("gs_tm4c");
  ASSERT_NE(g, nullptr);
  EXPECT_DOUBLE_EQ(g->bit_error_rate, 1e-4);
  EXPECT_DOUBLE_EQ(g->drop_rate, 0.01);
  ASSERT_EQ(g->cut_s.size(), 2u);
  EXPECT_TRUE(in_window(g->cut_s, 9.2));
  EXPECT_FALSE(in_window(g->cut_s, 7.0));
  EXPECT_EQ(s.faults.link("tm4c_gs"), nullptr);
  const ServoFaults* v = s.faults.servo(7);
  ASSERT_NE(v, nullptr);
  EXPECT_TRUE(in_window(v->silent_s, 3.5));
  EXPECT_DOUBLE_EQ(v->corrupt_rate, 0.002);
}

TEST(Faults, NoKeyNoFaults) {
  EXPECT_TRUE(parse_scenario("name: t\n", "f.yaml").faults.empty());
}

TEST(Faults, WrongNamesAndValuesNameFileKeyAndExpectation) {
  EXPECT_NE(error_of("faults: {links: [{link: gs_rm48}]}\n")
                .find("f.yaml: key 'faults.links[0].link': expected one of 'gs_tm4c'"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: [{link: gs_tm4c, bit_error_rate: 2}]}\n")
                .find("key 'faults.links[0].bit_error_rate': expected a number (probability) in "
                      "[0, 1], got '2' (line 2)"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: [{link: gs_tm4c, cut_s: [[7, 5]]}]}\n")
                .find("key 'faults.links[0].cut_s[0]': expected a list of [FROM, TO]"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: [{link: gs_tm4c, cut: [[1, 2]]}]}\n")
                .find("key 'faults.links[0].cut': expected no such key"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {servos: [{id: 17}]}\n")
                .find("key 'faults.servos[0].id': expected a decimal integer in [1, 16], got "
                      "'17'"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {servos: [{id: 1}, {id: 1}]}\n").find("each servo listed once"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {servos: [{silent_s: [[1, 2]]}]}\n")
                .find("key 'faults.servos[0].id': expected a servo id, an integer in [1, 16]"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: [{link: gs_tm4c}, {link: gs_tm4c}]}\n")
                .find("each link listed once"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: {link: gs_tm4c}}\n")
                .find("key 'faults.links': expected a list of mappings"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {lnks: []}\n").find("key 'faults.lnks': expected no such key"),
            std::string::npos);
  EXPECT_NE(error_of("faults: {links: [{link: gs_tm4c, drop_rate: .nan}]}\n")
                .find("faults.links[0].drop_rate"),
            std::string::npos);
}

}  // namespace
}  // namespace bluefoot::sim
