# What both chip ports share (header only): the ring-buffered UART base of their UART drivers and
# the control-period wait. Register-level code stays in each port.
bluefoot_firmware_library(bluefoot_port_common PUBLIC_LIBS bluefoot_hal bluefoot_common bluefoot_ring_buffer)
bluefoot_add_gtest(port_common_test SOURCES src/ring_uart_test.cpp src/period_schedule_test.cpp
                   LIBS bluefoot_port_common bluefoot_host_check LABELS driver)
