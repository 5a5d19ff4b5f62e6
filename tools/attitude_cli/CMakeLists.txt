# bluefoot_attitude_tool: the attitude EKF on a recorded IMU CSV, behind `tools/bluefoot ekf`
# (tools/bluefoot_cli/commands/ekf.py).
add_executable(bluefoot_attitude_tool attitude_tool.cpp imu_csv.cpp)
target_link_libraries(bluefoot_attitude_tool PRIVATE bluefoot_attitude)
bluefoot_project_flags(bluefoot_attitude_tool)

bluefoot_add_pytest(attitude_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_ekf_cli.py)
