// libFuzzer entry point for the stream decoder (optional, clang only; not part of ctest):
//   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
//         -DBLUEFOOT_EXI_LIBFUZZER=ON && ninja -C build/fuzz exi_libfuzzer
//   build/fuzz/exi_protocol/exi_libfuzzer -max_total_time=60
#include <cstddef>
#include <cstdint>

#include "fuzz_check_test.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bluefoot::exi::fuzz::check_input(data, size, nullptr);
  return 0;
}
