// The golden frames of exi_protocol/golden/vectors.json as byte arrays, for programs without a
// file system: the on-target tests and the firmware bench. The data is generated at build time
// by codegen/generate_golden_cpp.py into the library bluefoot_exi_golden (link it to use this).
#pragma once

#include <cstddef>
#include <cstdint>

namespace bluefoot::exi {

/// One golden frame, exactly as vectors.json gives it.
struct GoldenVector {
  const char* name;      ///< the vector's name in vectors.json
  const uint8_t* bytes;  ///< the whole frame, sync byte to frame CRC
  size_t size;           ///< bytes
};

/// Every golden frame, in the order of vectors.json.
extern const GoldenVector kGoldenVectors[];
/// Number of entries in kGoldenVectors.
extern const size_t kGoldenVectorCount;

}  // namespace bluefoot::exi
