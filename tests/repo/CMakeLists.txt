# Formatting is checked by the tool, not by eye (.clang-format at the root).
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME repo.clang_format
         COMMAND ${BLUEFOOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_format.py ${CLANG_FORMAT}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
bluefoot_add_pytest(repo.layout ${CMAKE_CURRENT_SOURCE_DIR}/test_layout.py)
bluefoot_add_pytest(repo.firmware_rules ${CMAKE_CURRENT_SOURCE_DIR}/test_firmware_rules.py)
bluefoot_add_pytest(repo.layers ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.py)
