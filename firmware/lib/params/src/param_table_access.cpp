// Look-ups and range-checked access to the generated rows (param_table.cpp in the build tree).
#include <cmath>
#include <cstring>

#include "bluefoot/params/param_table.h"

namespace bluefoot::params {

extern const ParamInfo kParamTable[];  // generated; kParamCount rows and one unused last row

size_t param_count() {
  return kParamCount;
}

const ParamInfo* param_at(size_t i) {
  return i < kParamCount ? &kParamTable[i] : nullptr;
}

const ParamInfo* param_find(uint16_t id) {
  for (size_t i = 0; i < kParamCount; ++i) {
    if (kParamTable[i].id == id) {
      return &kParamTable[i];
    }
  }
  return nullptr;
}

const ParamInfo* param_find(const char* name) {
  if (name == nullptr) {
    return nullptr;
  }
  for (size_t i = 0; i < kParamCount; ++i) {
    if (std::strcmp(kParamTable[i].name, name) == 0) {
      return &kParamTable[i];
    }
  }
  return nullptr;
}

bool param_in_range(const ParamInfo& info, float value) {
  if (!std::isfinite(value) || value < info.min || value > info.max) {
    return false;
  }
  return info.type == ParamType::kF32 || std::nearbyint(value) == value;
}

namespace {

// Values are read and written through memcpy at the row's offset: the generated offsets come from
// offsetof on ParamSet, so the types match by construction.
const unsigned char* bytes_of(const ParamSet& set, const ParamInfo& info) {
  return reinterpret_cast<const unsigned char*>(&set) + info.offset;
}

unsigned char* bytes_of(ParamSet& set, const ParamInfo& info) {
  return reinterpret_cast<unsigned char*>(&set) + info.offset;
}

}  // namespace

float param_get(const ParamSet& set, const ParamInfo& info) {
  switch (info.type) {
    case ParamType::kF32: {
      float v;
      std::memcpy(&v, bytes_of(set, info), sizeof v);
      return v;
    }
    case ParamType::kI32: {
      int32_t v;
      std::memcpy(&v, bytes_of(set, info), sizeof v);
      return static_cast<float>(v);
    }
    case ParamType::kU32: {
      uint32_t v;
      std::memcpy(&v, bytes_of(set, info), sizeof v);
      return static_cast<float>(v);
    }
    case ParamType::kBool: {
      bool v;
      std::memcpy(&v, bytes_of(set, info), sizeof v);
      return v ? 1.0f : 0.0f;
    }
  }
  return 0.0f;
}

ParamSetResult param_set(ParamSet& set, uint16_t id, float value) {
  const ParamInfo* info = param_find(id);
  if (info == nullptr) {
    return ParamSetResult::kUnknownId;
  }
  if (!param_in_range(*info, value)) {
    return ParamSetResult::kOutOfRange;
  }
  switch (info->type) {
    case ParamType::kF32:
      std::memcpy(bytes_of(set, *info), &value, sizeof value);
      break;
    case ParamType::kI32: {
      const int32_t v = static_cast<int32_t>(value);
      std::memcpy(bytes_of(set, *info), &v, sizeof v);
      break;
    }
    case ParamType::kU32: {
      const uint32_t v = static_cast<uint32_t>(value);
      std::memcpy(bytes_of(set, *info), &v, sizeof v);
      break;
    }
    case ParamType::kBool: {
      const bool v = value != 0.0f;
      std::memcpy(bytes_of(set, *info), &v, sizeof v);
      break;
    }
  }
  return ParamSetResult::kOk;
}

}  // namespace bluefoot::params
