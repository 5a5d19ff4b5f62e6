# Leg kinematics (thesis 4.1) and the COG (eq. 5.11): FK, IK, Jacobian, damped least squares.
bluefoot_firmware_library(bluefoot_kinematics SOURCES src/kinematics_float.cpp
                          PUBLIC_LIBS bluefoot_robot_model bluefoot::eigen)

bluefoot_add_gtest(bluefoot_kinematics_test
                   SOURCES src/leg_fk_test.cpp src/leg_ik_test.cpp src/leg_velocity_test.cpp src/cog_test.cpp
                   LIBS bluefoot_kinematics)
