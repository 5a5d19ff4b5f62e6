# The host (SIL) port of the HAL: plain fixed-size drivers whose far side the simulator drives
# (sim/harness). No heap, no LCM here: the links and the world live in sim/.
bluefoot_firmware_library(bluefoot_port_host
  SOURCES src/host_uart.cpp src/host_gpio.cpp src/host_devices.cpp src/host_board.cpp
          src/host_port.cpp
  PUBLIC_LIBS bluefoot_hal bluefoot_common bluefoot_ring_buffer bluefoot_port_common
              bluefoot_robot_model)
# The host port's bluefoot_check_failed() (prints and aborts), for every host program and test.
add_library(bluefoot_host_check STATIC src/check_failed.cpp)
bluefoot_project_flags(bluefoot_host_check)
target_link_libraries(bluefoot_port_host PUBLIC bluefoot_host_check)
bluefoot_add_gtest(bluefoot_port_host_test SOURCES src/host_port_test.cpp LIBS bluefoot_port_host)
