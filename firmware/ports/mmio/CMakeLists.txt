# bluefoot_mmio: the register access macro (header only) for the chip drivers.
# bluefoot_mmio_sim (host only): the same macro redirected into a simulated register file.
add_library(bluefoot_mmio INTERFACE)
target_include_directories(bluefoot_mmio INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(BLUEFOOT_TARGET STREQUAL "host")
  add_library(bluefoot_mmio_sim STATIC src/register_file.cpp)
  target_include_directories(bluefoot_mmio_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(bluefoot_mmio_sim PUBLIC BLUEFOOT_MMIO_SIMULATED)
  bluefoot_project_flags(bluefoot_mmio_sim)
endif()
