# The robot model: the one source of every robot constant (docs/robot_model.md).
bluefoot_firmware_library(bluefoot_robot_model SOURCES src/robot_model.cpp)

bluefoot_add_gtest(bluefoot_robot_model_test SOURCES src/robot_model_test.cpp src/servo_units_test.cpp
                   LIBS bluefoot_robot_model)
