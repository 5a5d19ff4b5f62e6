# Host programs behind tools/bluefoot (C++ command-line front ends of the libraries).
bluefoot_add_subdirectories()
# Stopping a command stops everything it started (issue 14; tools/bluefoot_cli/procs.py).
bluefoot_add_pytest(tools.stop_signals ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_stop_signals.py)
bluefoot_add_pytest(tools.cli_input ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_cli_input.py)
