# bluefoot_cpg_tool: host front end of the CPG library, behind `tools/bluefoot cpg`
# (tools/bluefoot_cli/commands/cpg.py).
add_executable(bluefoot_cpg_tool cpg_tool.cpp)
target_link_libraries(bluefoot_cpg_tool PRIVATE bluefoot_cpg)
bluefoot_project_flags(bluefoot_cpg_tool)

bluefoot_add_pytest(cpg_cli ${CMAKE_CURRENT_SOURCE_DIR}/test_cpg_cli.py)
