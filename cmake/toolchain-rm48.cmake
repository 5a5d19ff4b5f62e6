# RM48L952: Cortex-R4F, VFPv3-D16, LITTLE-endian (TRM 1.3.1; docs/hardware_facts.md 3). Never -mbig-endian:
# that is the TMS570, and Debian has no big-endian multilib anyway (docs/toolchain_notes.md 3).
set(BLUEFOOT_TARGET rm48 CACHE STRING "" FORCE)
set(BLUEFOOT_CPU_FLAGS "-mcpu=cortex-r4f -mthumb -mfpu=vfpv3-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
