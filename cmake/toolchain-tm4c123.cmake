# TM4C123GH6PM: Cortex-M4F, single-precision FPU, Thumb-2, little-endian (docs/hardware_facts.md 2).
set(BLUEFOOT_TARGET tm4c123 CACHE STRING "" FORCE)
set(BLUEFOOT_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
