# The HAL demo application: proves the SIL harness until the lower and motion brains exist. Two
# instances (the TM4C side and the RM48 side) exchange EXI packets over a UART, toggle GPIOs and
# read the ADC. Portable: builds for host and both chips.
bluefoot_firmware_library(bluefoot_hal_demo SOURCES src/hal_demo_app.cpp
                          PUBLIC_LIBS bluefoot_hal bluefoot_exi bluefoot_common)
