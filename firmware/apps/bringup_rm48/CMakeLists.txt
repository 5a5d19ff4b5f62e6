# Bring-up image of the RM48 (builds in the rm48 preset only): PLL, RTI tick, SCI/LIN echo.
# Replaced by the motion brain application, which links into the same port.
if(NOT BLUEFOOT_TARGET STREQUAL "rm48")
  return()
endif()
add_executable(bringup_rm48 main.cpp)
target_link_libraries(bringup_rm48 PRIVATE bluefoot_port_rm48 bluefoot_bringup_common)
bluefoot_project_flags(bringup_rm48)
bluefoot_firmware_flags(bringup_rm48)
bluefoot_add_firmware_image(bringup_rm48 LINKER_SCRIPT ${BLUEFOOT_RM48_LD})
