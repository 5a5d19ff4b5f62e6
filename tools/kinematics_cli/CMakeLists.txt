# bluefoot_kin_tool: host front end of the robot model and kinematics libraries, behind
# `tools/bluefoot kin` and `tools/bluefoot model` (tools/bluefoot_cli/commands/{kin,model}.py).
add_executable(bluefoot_kin_tool kin_tool.cpp model_json.cpp)
target_link_libraries(bluefoot_kin_tool PRIVATE bluefoot_kinematics)
bluefoot_project_flags(bluefoot_kin_tool)

bluefoot_add_pytest(kin_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_kin_cli.py)
bluefoot_add_pytest(model_urdf ${CMAKE_CURRENT_SOURCE_DIR}/test_urdf.py)
