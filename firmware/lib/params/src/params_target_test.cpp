// The parameter table on the chips (QEMU Cortex-M4F and Cortex-R5F) and natively: every row is
// found by id and by name, its default lies in its range, the defaults struct holds the row's
// default, and an out-of-range or NaN write is refused and leaves the value alone. Reported values
// are compared between the chip and the host run; the ELF is checked for heap functions.
#include <cmath>
#include <cstdint>

#include "bluefoot/params/param_table.h"
#include "bluefoot/target_test/target_test.h"

namespace {

using namespace bluefoot::params;

void every_row_is_consistent() {
  ParamSet set = kParamDefaults;
  bluefoot::target_test::report_int("param_count", static_cast<int32_t>(param_count()));
  for (size_t i = 0; i < param_count(); ++i) {
    const ParamInfo* row = param_at(i);
    BF_EXPECT(row != nullptr);
    if (row == nullptr) {
      return;
    }
    BF_EXPECT(param_find(row->id) == row);
    BF_EXPECT(param_find(row->name) == row);
    BF_EXPECT(param_in_range(*row, row->default_value));
    BF_EXPECT(param_get(set, *row) == row->default_value);
    bluefoot::target_test::report_value(row->name, param_get(set, *row));
    // Refused writes change nothing.
    BF_EXPECT(param_set(set, row->id, NAN) == ParamSetResult::kOutOfRange);
    if (row->max < 3.0e38F) {
      BF_EXPECT(param_set(set, row->id, row->max * 2.0F + 1.0F) == ParamSetResult::kOutOfRange);
    }
    BF_EXPECT(param_get(set, *row) == row->default_value);
    // The bounds themselves are accepted.
    BF_EXPECT(param_set(set, row->id, row->min) == ParamSetResult::kOk);
    BF_EXPECT(param_get(set, *row) == row->min);
  }
  BF_EXPECT(param_at(param_count()) == nullptr);
  BF_EXPECT(param_find(static_cast<uint16_t>(0)) == nullptr);
  BF_EXPECT(param_find("no.such_param") == nullptr);
}

}  // namespace

void bluefoot_target_test_run() {
  every_row_is_consistent();
}
