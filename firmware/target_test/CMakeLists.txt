# Runtime of the on-target tests (a test layer beside the ports, not a port: any firmware test may
# use it; it uses only the HAL-free libraries and the protocol) (see cmake/BlueFootTarget.cmake, bluefoot_add_target_test):
# host: a native main(); tm4c123 preset: QEMU mps2-an386 (Cortex-M4F); rm48 preset: QEMU
# `-M none -cpu cortex-r5f` (the Cortex-R4F code runs unchanged there, docs/toolchain_notes.md 4).
if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_target_test_rt OBJECT src/target_test.cpp src/host_platform.cpp)
elseif(BLUEFOOT_TARGET STREQUAL "tm4c123")
  add_library(bluefoot_target_test_rt OBJECT src/target_test.cpp src/target_platform.cpp
                                              src/startup_mps2_an386.cpp)
else()
  add_library(bluefoot_target_test_rt OBJECT src/target_test.cpp src/target_platform.cpp
                                              src/startup_r5f.S)
endif()
target_include_directories(bluefoot_target_test_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
bluefoot_project_flags(bluefoot_target_test_rt)
bluefoot_firmware_flags(bluefoot_target_test_rt)

bluefoot_add_target_test(NAME float_math SOURCES tests/float_math_test.cpp)

# A deterministic EXI stream (golden frames of bluefoot_exi_golden, garbage, damaged copies) for
# the firmware bench and the bring-up echo test.
add_library(bluefoot_exi_stream STATIC tests/exi_stream.cpp)
target_include_directories(bluefoot_exi_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(bluefoot_exi_stream PUBLIC bluefoot_exi_golden)
bluefoot_project_flags(bluefoot_exi_stream)
bluefoot_firmware_flags(bluefoot_exi_stream)


# The runtime's fault path: an undefined instruction must end the run with a FAULT exit code.
if(NOT BLUEFOOT_TARGET STREQUAL "host")
  add_executable(target_test_fault tests/fault_test.cpp)
  target_link_libraries(target_test_fault PRIVATE bluefoot_target_test_rt)
  bluefoot_project_flags(target_test_fault)
  bluefoot_firmware_flags(target_test_fault)
  set_target_properties(target_test_fault PROPERTIES OUTPUT_NAME fault SUFFIX .elf
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/target_tests)
  target_link_options(target_test_fault PRIVATE -T${BLUEFOOT_TARGET_TEST_LD})
  add_test(NAME qemu.fault_is_reported
           COMMAND ${Python3_EXECUTABLE} ${BLUEFOOT_QEMU_RUNNER} fault --machine ${BLUEFOOT_QEMU_MACHINE}
                   $<TARGET_FILE:target_test_fault>)
  set_tests_properties(qemu.fault_is_reported PROPERTIES LABELS "target_test;qemu" TIMEOUT 60)
endif()
