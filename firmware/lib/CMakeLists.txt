# Portable firmware libraries: no heap, no exceptions, no RTTI, float32; no HAL or OS header.
# Each builds for host, tm4c123 and rm48. Every sub-folder with a CMakeLists.txt is a library;
# `common` first because the others use its check macros.
add_subdirectory(common)
file(GLOB _libs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_lib ${_libs})
  get_filename_component(_name ${_lib} NAME)
  if(IS_DIRECTORY ${_lib} AND EXISTS ${_lib}/CMakeLists.txt AND NOT _name STREQUAL "common")
    add_subdirectory(${_lib})
  endif()
endforeach()
