# Trunk attitude (thesis 2.3.1): a multiplicative EKF over the 12-axis IMU (docs/attitude.md).
bluefoot_firmware_library(bluefoot_attitude
                          SOURCES src/attitude_filter.cpp src/attitude_model.cpp
                          PUBLIC_LIBS bluefoot_robot_model bluefoot_params bluefoot::eigen)

bluefoot_add_gtest(bluefoot_attitude_test
                   SOURCES src/jacobian_test.cpp src/attitude_filter_test.cpp
                           src/lever_arm_test.cpp src/mag_calibration_test.cpp
                   LIBS bluefoot_attitude)

# The same float32 filter on the chips under QEMU (and natively), compared value by value; its
# instructions per update (BENCH). The chip ELF links no heap.
bluefoot_add_target_test(NAME attitude SOURCES src/attitude_target_test.cpp LIBS bluefoot_attitude
                         TOLERANCE 1e-3)
bluefoot_add_heap_free_test(attitude.heap_free target_test_attitude)
