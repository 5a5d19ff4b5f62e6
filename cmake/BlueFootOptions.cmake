# Compiler flags and helper functions shared by every BlueFoot target.
#
# bluefoot_project_flags(<target>)      warnings (-Wall -Wextra -Wpedantic [-Werror]) for project code
# bluefoot_firmware_flags(<target>)     the firmware rules: no exceptions, no RTTI, float32 maths
# bluefoot_firmware_library(<name> ...) a portable library that builds for host, tm4c123 and rm48
# bluefoot_add_gtest(<name> SOURCES ... LIBS ...)  a host GoogleTest executable registered with ctest

set(BLUEFOOT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion -Wconversion -Wno-sign-conversion)

function(bluefoot_project_flags target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:C,CXX>:${BLUEFOOT_WARNINGS}>)
  if(BLUEFOOT_WERROR)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:C,CXX>:-Werror>)
  endif()
endfunction()

function(bluefoot_firmware_flags target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
    $<$<COMPILE_LANGUAGE:C,CXX>:-fno-math-errno -ffunction-sections -fdata-sections>)
  # Eigen must never allocate inside firmware code (docs/toolchain_notes.md 3: EIGEN_NO_MALLOC works).
  target_compile_definitions(${target} PUBLIC EIGEN_NO_MALLOC)
endfunction()

# A portable firmware library: same sources for host and both chips.
#   bluefoot_firmware_library(<name> SOURCES a.cpp b.cpp [PUBLIC_LIBS x y] [INCLUDE_DIR include])
function(bluefoot_firmware_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;PUBLIC_LIBS" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR include)
  endif()
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INCLUDE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS})
    bluefoot_project_flags(${name})
    bluefoot_firmware_flags(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_INCLUDE_DIR})
    target_link_libraries(${name} INTERFACE ${ARG_PUBLIC_LIBS})
  endif()
endfunction()

# A host GoogleTest executable, registered with ctest (one ctest entry per TEST()).
#   bluefoot_add_gtest(<name> SOURCES t.cpp [LIBS a b] [LABELS l])
function(bluefoot_add_gtest name)
  if(NOT BLUEFOOT_TARGET STREQUAL "host")
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  bluefoot_project_flags(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# The Python that runs the project's Python tests: the repository's venv (tools/bluefoot setup).
set(BLUEFOOT_PYTHON ${CMAKE_SOURCE_DIR}/.venv/bin/python)

# A pytest file or folder registered as one ctest entry.
#   bluefoot_add_pytest(<name> <path> [LABELS l])
function(bluefoot_add_pytest name path)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND ${BLUEFOOT_PYTHON} -m pytest -q -p no:cacheprovider ${path}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "python;${ARG_LABELS}"
                       ENVIRONMENT "BLUEFOOT_BUILD_DIR=${CMAKE_BINARY_DIR}")
endfunction()

# add_subdirectory() for every sub-folder of the current one that has a CMakeLists.txt, in name
# order, except those listed after EXCEPT (added by hand, e.g. because others depend on them).
function(bluefoot_add_subdirectories)
  cmake_parse_arguments(ARG "" "" "EXCEPT" ${ARGN})
  file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _dirs)
  foreach(_d ${_dirs})
    get_filename_component(_name ${_d} NAME)
    if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt AND NOT _name IN_LIST ARG_EXCEPT)
      add_subdirectory(${_d})
    endif()
  endforeach()
endfunction()
