# BlueFoot: firmware, simulator and upper brain of a 16-servo quadruped.
# One tree, three kinds of build (see CMakePresets.json):
#   host     everything: portable libraries, simulator, upper brain, tools, tests
#   tm4c123  portable libraries + the TM4C123 ("lower brain") images and their QEMU tests
#   rm48     portable libraries + the RM48 ("motion brain") images and their QEMU tests
cmake_minimum_required(VERSION 3.25)
project(bluefoot VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Which target this build is for: "host" unless a chip toolchain file set it.
if(NOT DEFINED BLUEFOOT_TARGET)
  set(BLUEFOOT_TARGET host)
endif()
set(BLUEFOOT_TARGET ${BLUEFOOT_TARGET} CACHE STRING "host, tm4c123 or rm48")
option(BLUEFOOT_WERROR "Treat warnings in project code as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BlueFootOptions)
include(BlueFootDependencies)
include(BlueFootTarget)

enable_testing()

add_subdirectory(exi_protocol)
add_subdirectory(firmware)
if(BLUEFOOT_TARGET STREQUAL "host")
  add_subdirectory(sim)
  add_subdirectory(upper_brain)
  add_subdirectory(tools)
  add_subdirectory(tests)
endif()
