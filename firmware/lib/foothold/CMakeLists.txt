# Foothold controller of thesis 5.3 (eq. 5.7-5.9): virtual robot, swing-foot attractors, step
# height, touch-down resets.
bluefoot_firmware_library(bluefoot_foothold SOURCES src/foothold_model.cpp src/foothold_float.cpp
                          PUBLIC_LIBS bluefoot_kinematics bluefoot_cpg bluefoot_params)

bluefoot_add_gtest(bluefoot_foothold_test SOURCES src/foothold_test.cpp src/foothold_gait_test.cpp
                   LIBS bluefoot_foothold)
