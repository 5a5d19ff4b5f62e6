# TM4C123GH6PM port (docs/firmware.md). The drivers build twice: for the chip against real
# registers, and on the host against the simulated register file for their unit tests.
set(_drivers src/sysctl.cpp src/uart_driver.cpp src/gpio_driver.cpp src/adc_driver.cpp
             src/systick_clock.cpp src/safe_state.cpp board/autopilot_board.cpp)

if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_tm4c123_drivers_sim STATIC ${_drivers})
  target_include_directories(bluefoot_tm4c123_drivers_sim PUBLIC include)
  target_link_libraries(bluefoot_tm4c123_drivers_sim PUBLIC bluefoot_hal bluefoot_ring_buffer
                                                            bluefoot_mmio_sim)
  bluefoot_project_flags(bluefoot_tm4c123_drivers_sim)
  bluefoot_firmware_flags(bluefoot_tm4c123_drivers_sim)
  bluefoot_add_gtest(tm4c123_drivers_test
                     SOURCES src/uart_driver_test.cpp src/gpio_driver_test.cpp
                             src/sysctl_test.cpp src/adc_driver_test.cpp
                     LIBS bluefoot_tm4c123_drivers_sim LABELS driver)
  # The drivers are built without RTTI (firmware rules): UBSan's vptr check would need it.
  target_compile_options(tm4c123_drivers_test PRIVATE -fno-sanitize=vptr)
  return()
endif()

add_library(bluefoot_tm4c123_drivers STATIC ${_drivers})
target_include_directories(bluefoot_tm4c123_drivers PUBLIC include)
target_link_libraries(bluefoot_tm4c123_drivers PUBLIC bluefoot_hal bluefoot_ring_buffer bluefoot_mmio)
bluefoot_project_flags(bluefoot_tm4c123_drivers)
bluefoot_firmware_flags(bluefoot_tm4c123_drivers)

# The composition root and start-up: an OBJECT library so the vector table is always linked.
add_library(bluefoot_port_tm4c123 OBJECT src/port.cpp startup/startup_tm4c123.cpp)
target_include_directories(bluefoot_port_tm4c123 PUBLIC include)
target_link_libraries(bluefoot_port_tm4c123 PUBLIC bluefoot_tm4c123_drivers)
bluefoot_project_flags(bluefoot_port_tm4c123)
bluefoot_firmware_flags(bluefoot_port_tm4c123)
set(BLUEFOOT_TM4C123_LD ${CMAKE_CURRENT_SOURCE_DIR}/startup/tm4c123gh6pm.ld CACHE INTERNAL "")
