# RM48L952 port (docs/firmware.md). Drivers build for the chip and, against the simulated
# register file, on the host for their unit tests (bluefoot_chip_port, cmake/BlueFootTarget.cmake).
bluefoot_chip_port(rm48
  DRIVERS src/sci_uart.cpp src/rti_clock.cpp src/system.cpp src/spi_bus.cpp src/imu12.cpp
  TESTS src/sci_uart_test.cpp src/rti_clock_test.cpp src/spi_bus_test.cpp src/imu12_test.cpp
  PORT src/port.cpp startup/c_start.cpp startup/startup_rm48.S
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/startup/rm48l952.ld)
