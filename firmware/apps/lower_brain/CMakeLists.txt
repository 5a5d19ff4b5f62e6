# The lower brain application (TM4C123; docs/lower_brain.md): the same sources in the TM4C image
# and in SIL. Portable library + the chip's main.
bluefoot_firmware_library(bluefoot_lower_brain
  SOURCES src/lower_brain_model.cpp src/inputs.cpp src/safety.cpp src/lower_brain_app.cpp
          src/lower_brain_links.cpp
  PUBLIC_LIBS bluefoot_hal bluefoot_exi bluefoot_ax12 bluefoot_robot_model bluefoot_common)

bluefoot_add_gtest(bluefoot_lower_brain_test
  SOURCES src/inputs_test.cpp src/safety_test.cpp src/lower_brain_app_test.cpp
  LIBS bluefoot_lower_brain bluefoot_port_host bluefoot_ax12_fake_servos)

bluefoot_chip_app(lower_brain CHIP tm4c123 SOURCES src/main_tm4c123.cpp LIBS bluefoot_lower_brain)

# In-process mutation fuzz of the EXI routing path, ASan + UBSan on this target only:
# `lower_brain_routing_fuzz [inputs] [seed]`; ctest a short run, docs/lower_brain.md reports 1e7.
if(BLUEFOOT_TARGET STREQUAL "host")
  set(LB_SANITIZE -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all)
  # The application's and the bus master's sources built again, instrumented.
  add_executable(lower_brain_routing_fuzz fuzz/routing_fuzz.cpp src/lower_brain_model.cpp
    src/inputs.cpp src/safety.cpp src/lower_brain_app.cpp src/lower_brain_links.cpp
    ../../lib/ax12/src/protocol.cpp ../../lib/ax12/src/parser.cpp ../../lib/ax12/src/bus_model.cpp
    ../../lib/ax12/src/bus_scheduler.cpp)
  target_include_directories(lower_brain_routing_fuzz PRIVATE include ../../lib/ax12/include)
  target_link_libraries(lower_brain_routing_fuzz PRIVATE bluefoot_exi bluefoot_params
                        bluefoot_robot_model bluefoot_hal bluefoot_common bluefoot_port_host)
  target_compile_options(lower_brain_routing_fuzz PRIVATE ${LB_SANITIZE} -g)
  target_link_options(lower_brain_routing_fuzz PRIVATE ${LB_SANITIZE})
  bluefoot_project_flags(lower_brain_routing_fuzz)
  add_test(NAME lower_brain.routing_fuzz COMMAND lower_brain_routing_fuzz 50000 1)
  set_tests_properties(lower_brain.routing_fuzz PROPERTIES TIMEOUT 120 LABELS "fuzz")
endif()
