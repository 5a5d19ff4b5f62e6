// The parameter table (docs/parameters.md): every tunable constant of the firmware (gains, CPG
// constants, noise densities, gates, timeouts, thresholds) with its id, unit, range and doc, in the
// style of PX4's parameters. The facts live in firmware/lib/params/schema/<group>.toml; the structs
// (bluefoot/params/<group>_params.h), their defaults and the rows below are generated from them at
// build time, and the tools and docs read the same files. Physical facts of the robot (lengths,
// masses) stay in RobotModel.
//
// No heap; the rows are constant data. Integer parameters are held in float for the range columns,
// which is exact because the schema refuses integers beyond 2^24.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bluefoot/params/all_params.h"

namespace bluefoot::params {

enum class ParamType : uint8_t { kF32, kI32, kU32, kBool };

/// One row of the table.
struct ParamInfo {
  uint16_t id;       ///< stable id, never reused (group id_base + 0..999)
  const char* name;  ///< "group.field"
  const char* unit;  ///< SI unit text, "1" when dimensionless
  ParamType type;
  float default_value;  ///< the schema's default
  float min;            ///< smallest accepted value
  float max;            ///< largest accepted value
  const char* doc;
  uint16_t offset;  ///< byte offset of the value inside ParamSet
};

/// Rows of the table, in schema order (groups by file name, then file order).
size_t param_count();
/// Row i, or nullptr past the end.
const ParamInfo* param_at(size_t i);
/// The row with this id, or nullptr.
const ParamInfo* param_find(uint16_t id);
/// The row with this full name ("cpg.gamma"), or nullptr (also for nullptr).
const ParamInfo* param_find(const char* name);

/// True when `value` is finite, within [min, max] and, for an integer or bool type, integral.
bool param_in_range(const ParamInfo& info, float value);

/// The value of `info` in `set`, as float (bool: 0 or 1).
float param_get(const ParamSet& set, const ParamInfo& info);

enum class ParamSetResult : uint8_t {
  kOk,
  kUnknownId,   ///< no row has this id
  kOutOfRange,  ///< NaN, infinite, outside [min, max], or not integral for an integer type
};

/// Sets one value of `set` after the range check; `set` is unchanged unless kOk.
ParamSetResult param_set(ParamSet& set, uint16_t id, float value);

}  // namespace bluefoot::params
