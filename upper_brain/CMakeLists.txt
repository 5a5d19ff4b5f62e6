# The ODROID "upper brain" (thesis chapter VI): LIDAR drivers, terrain from point clouds (PCL),
# goal tracking (OpenCV), footholds and navigation. Linux only (host preset). docs/upper_brain.md.

# LIDAR drivers: parsers as byte-in state machines, the serial port behind a small interface.
add_library(bluefoot_upper_drivers STATIC
  drivers/scip_parser.cpp drivers/urg_driver.cpp drivers/xv11_parser.cpp drivers/time_sync.cpp
  drivers/termios_port.cpp)
target_include_directories(bluefoot_upper_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bluefoot_project_flags(bluefoot_upper_drivers)

# Test support: a simulated device behind a pseudo-terminal; the fuzz harness.
add_library(bluefoot_upper_testing STATIC drivers/testing/pty_device.cpp drivers/lidar_fuzz.cpp)
target_link_libraries(bluefoot_upper_testing PUBLIC bluefoot_upper_drivers bluefoot_lidar_wire util
                                                    pthread)
bluefoot_project_flags(bluefoot_upper_testing)

bluefoot_add_gtest(upper_drivers_test
  SOURCES drivers/scip_parser_test.cpp drivers/xv11_parser_test.cpp drivers/time_sync_test.cpp
          drivers/urg_driver_pty_test.cpp drivers/lidar_fuzz_test.cpp
  LIBS bluefoot_upper_testing)

add_executable(upper_lidar_fuzz drivers/lidar_fuzz_main.cpp)
target_link_libraries(upper_lidar_fuzz PRIVATE bluefoot_upper_testing)
bluefoot_project_flags(upper_lidar_fuzz)
