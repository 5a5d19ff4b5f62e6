// The real table (schema/*.toml): every row is reachable, unique and within its own range, and
// the generated defaults struct agrees with the rows.
#include <cstring>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bluefoot/params/param_table.h"

namespace bluefoot::params {
namespace {

TEST(ParamTable, RowsAreUniqueReachableAndTheirDefaultsInRange) {
  const ParamSet set = kParamDefaults;
  std::set<uint16_t> ids;
  std::set<std::string> names;
  ASSERT_EQ(param_count(), kParamCount);
  for (size_t i = 0; i < param_count(); ++i) {
    const ParamInfo& row = *param_at(i);
    EXPECT_TRUE(ids.insert(row.id).second) << row.name;
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_EQ(param_find(row.id), &row);
    EXPECT_EQ(param_find(row.name), &row);
    EXPECT_NE(std::strchr(row.name, '.'), nullptr) << row.name;
    EXPECT_GT(std::strlen(row.unit), 0u) << row.name;
    EXPECT_GT(std::strlen(row.doc), 0u) << row.name;
    EXPECT_TRUE(param_in_range(row, row.default_value)) << row.name;
    EXPECT_EQ(param_get(set, row), row.default_value) << row.name;
  }
}

}  // namespace
}  // namespace bluefoot::params
