# One implementation of the HAL per target. The host port is the simulator's (SIL).
# mmio: the one register access macro (real MMIO on the chips, a simulated register file on the
# host, where the chip drivers are unit-tested: the host build compiles both chip ports' drivers).
# common: what both chip ports share (ring-buffered UART base, control-period wait).
add_subdirectory(mmio)
add_subdirectory(common)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${BLUEFOOT_TARGET}/CMakeLists.txt)
  add_subdirectory(${BLUEFOOT_TARGET})
endif()
if(BLUEFOOT_TARGET STREQUAL "host")
  add_subdirectory(tm4c123)
  add_subdirectory(rm48)
endif()
