# TM4C123GH6PM port (docs/firmware.md). The drivers build twice: for the chip against real
# registers, and on the host against the simulated register file for their unit tests
# (bluefoot_chip_port, cmake/BlueFootTarget.cmake).
bluefoot_chip_port(tm4c123
  DRIVERS src/sysctl.cpp src/uart_driver.cpp src/gpio_driver.cpp src/adc_driver.cpp
          src/systick_clock.cpp src/safe_state.cpp src/watchdog_driver.cpp
          board/autopilot_board.cpp
  TESTS src/uart_driver_test.cpp src/gpio_driver_test.cpp src/sysctl_test.cpp
        src/adc_driver_test.cpp src/watchdog_driver_test.cpp
  PORT src/port.cpp startup/startup_tm4c123.cpp
  LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/startup/tm4c123gh6pm.ld)
