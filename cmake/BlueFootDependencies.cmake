# Third-party libraries, all from Debian 12 packages (tools/setup/debian-packages.txt).
# Notes from docs/toolchain_notes.md 1: ODE and LCM ship no CMake config files; Debian's lcm.pc
# is broken (needs glib), so LCM is found by hand; PCL must be linked by component, not
# ${PCL_LIBRARIES}, or VTK and Qt land on the link line.

# Eigen is header-only and used by firmware libraries too (with EIGEN_NO_MALLOC).
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include /usr/local/include PATH_SUFFIXES eigen3
          NO_CMAKE_FIND_ROOT_PATH REQUIRED)
if(NOT TARGET bluefoot::eigen)
  add_library(bluefoot::eigen INTERFACE IMPORTED GLOBAL)
  # SYSTEM: third-party headers never produce project warnings.
  set_target_properties(bluefoot::eigen PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${EIGEN3_INCLUDE_DIR}
                                                   INTERFACE_INCLUDE_DIRECTORIES ${EIGEN3_INCLUDE_DIR})
endif()

# 3.11: the EXI generator reads its TOML schema with the standard library (tomllib).
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)

if(BLUEFOOT_TARGET STREQUAL "host")
  find_package(GTest REQUIRED)
  include(GoogleTest)
  find_package(benchmark REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

  find_path(LCM_INCLUDE_DIR lcm/lcm.h REQUIRED)
  find_library(LCM_LIBRARY lcm REQUIRED)
  find_program(LCM_GEN lcm-gen REQUIRED)
  if(NOT TARGET bluefoot::lcm)
    add_library(bluefoot::lcm UNKNOWN IMPORTED GLOBAL)
    set_target_properties(bluefoot::lcm PROPERTIES IMPORTED_LOCATION ${LCM_LIBRARY}
                                                   INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})
  endif()
endif()
