# Firmware applications (composition roots), the same sources on the chip and in SIL.
file(GLOB _apps LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_app ${_apps})
  if(IS_DIRECTORY ${_app} AND EXISTS ${_app}/CMakeLists.txt)
    add_subdirectory(${_app})
  endif()
endforeach()
