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

if(NOT BLUEFOOT_TARGET STREQUAL "host")
  return()
endif()

# ---- Host only: tests, fuzz loop, benchmark ----
find_package(nlohmann_json 3 REQUIRED)
set(EXI_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden/vectors.json)

bluefoot_add_gtest(exi_test
  SOURCES src/crc16_test.cpp src/codec_test.cpp src/stream_decoder_test.cpp src/golden_test.cpp
  LIBS bluefoot_exi nlohmann_json::nlohmann_json)
target_compile_definitions(exi_test PRIVATE BLUEFOOT_EXI_GOLDEN="${EXI_GOLDEN}")

bluefoot_add_pytest(exi.python ${CMAKE_CURRENT_SOURCE_DIR}/python/tests)
