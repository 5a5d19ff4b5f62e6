# Firmware tooling checks that need no board: flash command lines, the QEMU result comparison.
bluefoot_add_pytest(firmware.tools ${CMAKE_CURRENT_SOURCE_DIR})
