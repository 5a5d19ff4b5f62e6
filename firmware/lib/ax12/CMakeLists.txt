# Dynamixel AX-12A, Protocol 1.0: packets, parser and the non-blocking bus master (docs/lower_brain.md).
bluefoot_firmware_library(bluefoot_ax12
  SOURCES src/protocol.cpp src/parser.cpp src/bus_model.cpp src/bus_scheduler.cpp
  PUBLIC_LIBS bluefoot_robot_model bluefoot_params)

# The fake servos of the host tests (header only; also used by the lower brain's tests).
if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_ax12_fake_servos INTERFACE)
  target_include_directories(bluefoot_ax12_fake_servos INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(bluefoot_ax12_fake_servos INTERFACE bluefoot_ax12)
endif()

bluefoot_add_gtest(bluefoot_ax12_test
  SOURCES src/protocol_test.cpp src/parser_test.cpp src/bus_scheduler_test.cpp src/golden_test.cpp
  LIBS bluefoot_ax12 bluefoot_ax12_fake_servos)
if(TARGET bluefoot_ax12_test)
  target_compile_definitions(bluefoot_ax12_test PRIVATE
    AX12_GOLDEN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/golden/vectors.txt")
endif()

# In-process mutation fuzz of the status parser with ASan + UBSan on this target only:
# `ax12_status_fuzz [inputs] [seed]`; ctest runs a short 200 000, docs/lower_brain.md reports 1e7.
if(BLUEFOOT_TARGET STREQUAL "host")
  set(AX12_SANITIZE -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all)
  add_executable(ax12_status_fuzz fuzz/status_fuzz.cpp src/protocol.cpp src/parser.cpp
                                  src/bus_model.cpp src/bus_scheduler.cpp)
  target_include_directories(ax12_status_fuzz PRIVATE include)
  target_link_libraries(ax12_status_fuzz PRIVATE bluefoot_robot_model bluefoot_params)
  target_compile_options(ax12_status_fuzz PRIVATE ${AX12_SANITIZE} -O1 -g)
  target_link_options(ax12_status_fuzz PRIVATE ${AX12_SANITIZE})
  bluefoot_project_flags(ax12_status_fuzz)
  add_test(NAME ax12.status_fuzz COMMAND ax12_status_fuzz 200000 1)
  set_tests_properties(ax12.status_fuzz PROPERTIES TIMEOUT 120 LABELS "fuzz")
endif()

# The achieved bus cycle against the fake servos, as a table (docs/lower_brain.md); not a test.
if(BLUEFOOT_TARGET STREQUAL "host")
  add_executable(ax12_cycle_table bench/cycle_table.cpp)
  target_link_libraries(ax12_cycle_table PRIVATE bluefoot_ax12_fake_servos)
  bluefoot_project_flags(ax12_cycle_table)
endif()

# The same code on the chips under QEMU (and natively), compared count by count; heap-free ELF.
bluefoot_add_target_test(NAME ax12 SOURCES src/ax12_target_test.cpp LIBS bluefoot_ax12)
bluefoot_add_heap_free_test(ax12.heap_free target_test_ax12)
