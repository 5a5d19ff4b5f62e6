# RM48L952 port (docs/firmware.md). Drivers build for the chip and, against the simulated
# register file, on the host for their unit tests.
set(_drivers src/sci_uart.cpp src/rti_clock.cpp src/system.cpp src/spi_bus.cpp)

if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_rm48_drivers_sim STATIC ${_drivers})
  target_include_directories(bluefoot_rm48_drivers_sim PUBLIC include)
  target_link_libraries(bluefoot_rm48_drivers_sim PUBLIC bluefoot_hal bluefoot_ring_buffer
                                                         bluefoot_mmio_sim)
  bluefoot_project_flags(bluefoot_rm48_drivers_sim)
  bluefoot_firmware_flags(bluefoot_rm48_drivers_sim)
  bluefoot_add_gtest(rm48_drivers_test SOURCES src/sci_uart_test.cpp src/rti_clock_test.cpp src/spi_bus_test.cpp
                     LIBS bluefoot_rm48_drivers_sim LABELS driver)
  # The drivers are built without RTTI (firmware rules): UBSan's vptr check would need it.
  target_compile_options(rm48_drivers_test PRIVATE -fno-sanitize=vptr)
  return()
endif()

add_library(bluefoot_rm48_drivers STATIC ${_drivers})
target_include_directories(bluefoot_rm48_drivers PUBLIC include)
target_link_libraries(bluefoot_rm48_drivers PUBLIC bluefoot_hal bluefoot_ring_buffer bluefoot_mmio)
bluefoot_project_flags(bluefoot_rm48_drivers)
bluefoot_firmware_flags(bluefoot_rm48_drivers)

add_library(bluefoot_port_rm48 OBJECT src/port.cpp startup/c_start.cpp startup/startup_rm48.S)
target_include_directories(bluefoot_port_rm48 PUBLIC include)
target_link_libraries(bluefoot_port_rm48 PUBLIC bluefoot_rm48_drivers)
bluefoot_project_flags(bluefoot_port_rm48)
bluefoot_firmware_flags(bluefoot_port_rm48)
set(BLUEFOOT_RM48_LD ${CMAKE_CURRENT_SOURCE_DIR}/startup/rm48l952.ld CACHE INTERNAL "")
