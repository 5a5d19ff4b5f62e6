# Bring-up image of the TM4C123 (builds in the tm4c123 preset only): clock, tick, UART echo,
# GPIO, ADC. Replaced by the lower brain application, which links into the same port.
if(NOT BLUEFOOT_TARGET STREQUAL "tm4c123")
  return()
endif()
add_executable(bringup_tm4c123 main.cpp)
target_link_libraries(bringup_tm4c123 PRIVATE bluefoot_port_tm4c123 bluefoot_bringup_common)
bluefoot_project_flags(bringup_tm4c123)
bluefoot_firmware_flags(bringup_tm4c123)
bluefoot_add_firmware_image(bringup_tm4c123 LINKER_SCRIPT ${BLUEFOOT_TM4C123_LD})
