# The LIDARs' serial protocols, device side (SCIP 2.0 URG-04LX, XV-11/PLDS): byte-exact emulators
# fed with ranges. No ODE, no LCM: the simulator feeds them from its ray-cast LIDAR model and the
# upper brain's driver tests run them behind a pseudo-terminal (docs/upper_brain.md).
add_library(bluefoot_lidar_wire STATIC scip_encoder.cpp urg_emulator.cpp xv11_emulator.cpp)
target_include_directories(bluefoot_lidar_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
bluefoot_project_flags(bluefoot_lidar_wire)

bluefoot_add_gtest(bluefoot_lidar_wire_test SOURCES lidar_wire_test.cpp LIBS bluefoot_lidar_wire)
