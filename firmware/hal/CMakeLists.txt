# The narrow hardware interfaces (header-only). Implementations live in firmware/ports/<target>/.
add_library(bluefoot_hal INTERFACE)
target_include_directories(bluefoot_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# hal::ImuSample as the attitude filter's input (header-only glue between the IMU interface and
# firmware/lib/attitude; the motion brain and the SIL tests use it).
add_library(bluefoot_attitude_hal INTERFACE)
target_include_directories(bluefoot_attitude_hal INTERFACE
                           ${CMAKE_CURRENT_SOURCE_DIR}/attitude_input/include)
target_link_libraries(bluefoot_attitude_hal INTERFACE bluefoot_attitude bluefoot_hal)
