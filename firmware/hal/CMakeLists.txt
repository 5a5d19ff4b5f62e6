# The narrow hardware interfaces (header-only). Implementations live in firmware/ports/<target>/.
add_library(bluefoot_hal INTERFACE)
target_include_directories(bluefoot_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
