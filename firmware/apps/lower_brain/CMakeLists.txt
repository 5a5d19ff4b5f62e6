# The lower brain application (TM4C123; docs/lower_brain.md): the same sources in the TM4C image
# and in SIL. Portable library + the chip's main.
bluefoot_firmware_library(bluefoot_lower_brain
  SOURCES src/lower_brain_model.cpp src/inputs.cpp src/safety.cpp src/lower_brain_app.cpp
          src/lower_brain_links.cpp
  PUBLIC_LIBS bluefoot_hal bluefoot_exi bluefoot_ax12 bluefoot_robot_model bluefoot_common)

bluefoot_add_gtest(bluefoot_lower_brain_test
  SOURCES src/inputs_test.cpp src/safety_test.cpp src/lower_brain_app_test.cpp
  LIBS bluefoot_lower_brain bluefoot_port_host bluefoot_ax12_fake_servos bluefoot_sim_check)

bluefoot_chip_app(lower_brain CHIP tm4c123 SOURCES src/main_tm4c123.cpp LIBS bluefoot_lower_brain)
