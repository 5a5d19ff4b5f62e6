# One implementation of the HAL per target. The host port is the simulator's (SIL).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${BLUEFOOT_TARGET}/CMakeLists.txt)
  add_subdirectory(${BLUEFOOT_TARGET})
endif()
