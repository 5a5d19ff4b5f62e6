// The table's access functions against the fixture groups of tests/fixtures (every type), so
// the behaviour is pinned whatever the real schema holds.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "bluefoot/params/param_table.h"

namespace bluefoot::params {
namespace {

TEST(ParamFixture, GeneratedStructsHoldTheSchemaDefaults) {
  EXPECT_FLOAT_EQ(kDemoDefaults.gain, 2.5F);
  EXPECT_EQ(kDemoDefaults.count, -3);
  EXPECT_EQ(kDemoDefaults.period, 10000u);
  EXPECT_TRUE(kDemoDefaults.enabled);
  EXPECT_FLOAT_EQ(kSecondDefaults.tiny, 1e-5F);
  EXPECT_FLOAT_EQ(kParamDefaults.demo.gain, 2.5F);
  EXPECT_EQ(kParamCount, 5u);
  EXPECT_EQ(param_count(), 5u);
}

TEST(ParamFixture, RowsInSchemaOrderFoundByIdAndName) {
  const char* names[] = {"demo.gain", "demo.count", "demo.period", "demo.enabled", "second.tiny"};
  for (size_t i = 0; i < param_count(); ++i) {
    const ParamInfo* row = param_at(i);
    ASSERT_NE(row, nullptr);
    EXPECT_STREQ(row->name, names[i]);
    EXPECT_EQ(param_find(row->id), row);
    EXPECT_EQ(param_find(row->name), row);
  }
  EXPECT_EQ(param_at(5), nullptr);
  EXPECT_EQ(param_find(static_cast<uint16_t>(64004)), nullptr);
  EXPECT_EQ(param_find("demo"), nullptr);
  EXPECT_EQ(param_find(static_cast<const char*>(nullptr)), nullptr);
  EXPECT_STREQ(param_find("demo.gain")->unit, "N*m/rad");
  EXPECT_EQ(param_find("demo.count")->type, ParamType::kI32);
}

TEST(ParamFixture, RangeCheckRefusesNonFiniteOutsideAndFractionalIntegers) {
  const ParamInfo& gain = *param_find("demo.gain");
  const ParamInfo& count = *param_find("demo.count");
  EXPECT_TRUE(param_in_range(gain, 0.0F));
  EXPECT_TRUE(param_in_range(gain, 10.0F));
  EXPECT_FALSE(param_in_range(gain, 10.0001F));
  EXPECT_FALSE(param_in_range(gain, -1e-7F));
  EXPECT_FALSE(param_in_range(gain, std::numeric_limits<float>::quiet_NaN()));
  EXPECT_FALSE(param_in_range(gain, std::numeric_limits<float>::infinity()));
  EXPECT_TRUE(param_in_range(count, -10.0F));
  EXPECT_FALSE(param_in_range(count, 1.5F));
}

TEST(ParamFixture, SetWritesTheRightFieldOnlyAfterTheCheck) {
  ParamSet set = kParamDefaults;
  EXPECT_EQ(param_set(set, 64000, 7.25F), ParamSetResult::kOk);
  EXPECT_FLOAT_EQ(set.demo.gain, 7.25F);
  EXPECT_EQ(param_set(set, 64001, 9.0F), ParamSetResult::kOk);
  EXPECT_EQ(set.demo.count, 9);
  EXPECT_EQ(param_set(set, 64002, 100000.0F), ParamSetResult::kOk);
  EXPECT_EQ(set.demo.period, 100000u);
  EXPECT_EQ(param_set(set, 64003, 0.0F), ParamSetResult::kOk);
  EXPECT_FALSE(set.demo.enabled);
  EXPECT_EQ(param_set(set, 62000, 1e-4F), ParamSetResult::kOk);
  EXPECT_FLOAT_EQ(set.second.tiny, 1e-4F);
  // Refusals leave the set as it was.
  const ParamSet before = set;
  EXPECT_EQ(param_set(set, 64000, std::numeric_limits<float>::quiet_NaN()),
            ParamSetResult::kOutOfRange);
  EXPECT_EQ(param_set(set, 64001, 11.0F), ParamSetResult::kOutOfRange);
  EXPECT_EQ(param_set(set, 64003, 2.0F), ParamSetResult::kOutOfRange);
  EXPECT_EQ(param_set(set, 1, 0.0F), ParamSetResult::kUnknownId);
  EXPECT_EQ(std::memcmp(&before, &set, sizeof set), 0);
  // Reading goes through the same offsets.
  EXPECT_FLOAT_EQ(param_get(set, *param_find("demo.gain")), 7.25F);
  EXPECT_FLOAT_EQ(param_get(set, *param_find("demo.count")), 9.0F);
  EXPECT_FLOAT_EQ(param_get(set, *param_find("demo.enabled")), 0.0F);
}

}  // namespace
}  // namespace bluefoot::params
