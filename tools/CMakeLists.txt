# Host programs behind tools/bluefoot (C++ command-line front ends of the libraries).
bluefoot_add_subdirectories()

# `tools/bluefoot exi ...` and `tools/bluefoot bench exi` through the real entry point (registered
# here, by the tools, not by exi_protocol/: the protocol knows nothing of its clients).
bluefoot_add_pytest(exi.cli ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_exi_cli.py)
# tools/bluefoot ax12 against the golden vectors of firmware/lib/ax12 (codec and command line).
bluefoot_add_pytest(ax12.cli ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_ax12_cli.py)
# Negative numbers as values, no private argparse attributes, one build helper.
bluefoot_add_pytest(cli.argv ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_argv.py)
bluefoot_add_pytest(cli.bench_doc ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_bench_doc.py)
# Stopping a command stops everything it started (issue 14; tools/bluefoot_cli/procs.py).
bluefoot_add_pytest(tools.stop_signals ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_stop_signals.py)
bluefoot_add_pytest(tools.cli_input ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_cli_input.py)
# Scenarios with a goal run with the upper brain in the loop (bluefoot_nav_sim, issue 12).
bluefoot_add_pytest(cli.nav_runner ${CMAKE_CURRENT_SOURCE_DIR}/bluefoot_cli/tests/test_nav_runner.py)
