# The byte ring between UART interrupts and the main loop (header only).
bluefoot_firmware_library(bluefoot_ring_buffer)
bluefoot_add_target_test(NAME ring_buffer SOURCES ring_buffer_test.cpp LIBS bluefoot_ring_buffer)
