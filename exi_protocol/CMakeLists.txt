# The EXI inter-processor packet protocol (docs/protocol.md). One schema (schema/exi_packets.toml);
# the C++ packet structs and codecs are generated from it at build time for the host and both chips,
# the Python codec (python/bluefoot_exi) builds itself from it at import time.
if(Python3_VERSION VERSION_LESS 3.11)
  message(FATAL_ERROR "exi_protocol: the schema generator needs Python >= 3.11 (tomllib), found ${Python3_VERSION}")
endif()

set(EXI_SCHEMA ${CMAKE_CURRENT_SOURCE_DIR}/schema/exi_packets.toml)
set(EXI_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(EXI_GEN_SOURCES ${EXI_GEN_DIR}/bluefoot/exi/packets.h ${EXI_GEN_DIR}/packets.cpp)
file(GLOB EXI_PY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/python/bluefoot_exi/*.py)
add_custom_command(
  OUTPUT ${EXI_GEN_SOURCES}
  COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/codegen/generate_cpp.py
          --schema ${EXI_SCHEMA} --out ${EXI_GEN_DIR}
  DEPENDS ${EXI_SCHEMA} ${CMAKE_CURRENT_SOURCE_DIR}/codegen/generate_cpp.py ${EXI_PY_SOURCES}
  COMMENT "Generating the EXI packet codec from schema/exi_packets.toml"
  VERBATIM)

set(EXI_SOURCES src/crc16.cpp src/frame.cpp src/stream_decoder.cpp ${EXI_GEN_SOURCES})
bluefoot_firmware_library(bluefoot_exi SOURCES ${EXI_SOURCES})
target_include_directories(bluefoot_exi PUBLIC ${EXI_GEN_DIR})

# The golden frames as byte arrays (include/bluefoot/exi/golden_vectors.h) for programs without a
# file system: this on-target test, the firmware bench and the bring-up tests.
set(EXI_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden/vectors.json)
set(EXI_GOLDEN_CPP ${EXI_GEN_DIR}/golden_vectors.cpp)
add_custom_command(
  OUTPUT ${EXI_GOLDEN_CPP}
  COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/codegen/generate_golden_cpp.py
          --golden ${EXI_GOLDEN} --out ${EXI_GOLDEN_CPP}
  DEPENDS ${EXI_GOLDEN} ${CMAKE_CURRENT_SOURCE_DIR}/codegen/generate_golden_cpp.py
  COMMENT "Generating the EXI golden vectors source"
  VERBATIM)
bluefoot_firmware_library(bluefoot_exi_golden SOURCES ${EXI_GOLDEN_CPP})

# On-target test: golden vectors and a damaged stream through the codec natively, on QEMU's
# Cortex-M4F and Cortex-R5F, each chip run compared with the host run (qemu.exi.vs_host).
bluefoot_add_target_test(NAME exi SOURCES src/exi_target_test.cpp LIBS bluefoot_exi bluefoot_exi_golden)
# The chip ELF with the codec and decoder links no heap.
bluefoot_add_heap_free_test(exi.heap_free target_test_exi)

if(NOT BLUEFOOT_TARGET STREQUAL "host")
  return()
endif()

# ---- Host only: tests, fuzz loop, benchmark ----
find_package(nlohmann_json 3 REQUIRED)

bluefoot_add_gtest(exi_test
  SOURCES src/crc16_test.cpp src/codec_test.cpp src/stream_decoder_test.cpp src/golden_test.cpp
  LIBS bluefoot_exi nlohmann_json::nlohmann_json)
target_compile_definitions(exi_test PRIVATE BLUEFOOT_EXI_GOLDEN="${EXI_GOLDEN}")

# The C++ decoder as a stdin filter, for the Python-vs-C++ parity test in python/tests.
add_executable(exi_decoder_parity fuzz/decoder_parity_test.cpp)
target_link_libraries(exi_decoder_parity PRIVATE bluefoot_exi)
bluefoot_project_flags(exi_decoder_parity)
bluefoot_add_pytest(exi.python ${CMAKE_CURRENT_SOURCE_DIR}/python/tests)

# Deterministic mutation fuzz loop, 10^6 inputs, with ASan + UBSan on this target only: the codec
# sources are compiled into it again, instrumented, instead of linking the plain library.
add_executable(exi_mutation_fuzz fuzz/mutation_fuzz_test.cpp src/crc16.cpp src/frame.cpp
                                 src/stream_decoder.cpp ${EXI_GEN_DIR}/packets.cpp)
target_include_directories(exi_mutation_fuzz PRIVATE include ${EXI_GEN_DIR})
set(EXI_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(exi_mutation_fuzz PRIVATE ${EXI_SANITIZE} -O1 -g)
target_link_options(exi_mutation_fuzz PRIVATE ${EXI_SANITIZE})
bluefoot_project_flags(exi_mutation_fuzz)
add_test(NAME exi.mutation_fuzz COMMAND exi_mutation_fuzz 1000000 1)
set_tests_properties(exi.mutation_fuzz PROPERTIES TIMEOUT 120 LABELS "fuzz")

option(BLUEFOOT_EXI_LIBFUZZER "Build the libFuzzer target exi_libfuzzer (clang only)" OFF)
if(BLUEFOOT_EXI_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BLUEFOOT_EXI_LIBFUZZER needs clang++ (CMAKE_CXX_COMPILER=clang++)")
  endif()
  add_executable(exi_libfuzzer fuzz/stream_decoder_libfuzzer.cpp src/crc16.cpp src/frame.cpp
                               src/stream_decoder.cpp ${EXI_GEN_DIR}/packets.cpp)
  target_include_directories(exi_libfuzzer PRIVATE include ${EXI_GEN_DIR})
  target_compile_options(exi_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(exi_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

# Encode/decode throughput (a host program, not a test): tools/bluefoot bench exi --run.
add_executable(exi_bench bench/exi_bench.cpp)
target_link_libraries(exi_bench PRIVATE bluefoot_exi benchmark::benchmark)
bluefoot_project_flags(exi_bench)
