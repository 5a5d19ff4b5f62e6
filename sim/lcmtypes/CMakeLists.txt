# LCM message types of the simulator (lcmt_<thing>, utime first, units in field comments).
# lcm-gen runs at build time: C++ headers for the simulator, Python modules for the tools.
file(GLOB _lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_hpp "")
set(_py "")
foreach(_f ${_lcm_files})
  get_filename_component(_n ${_f} NAME_WE)
  list(APPEND _hpp ${_gen}/cpp/bluefoot/${_n}.hpp)
  list(APPEND _py ${_gen}/python/bluefoot/${_n}.py)
endforeach()
add_custom_command(
  OUTPUT ${_hpp} ${_py}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${_gen}/cpp ${_lcm_files}
  COMMAND ${LCM_GEN} --python --ppath ${_gen}/python ${_lcm_files}
  DEPENDS ${_lcm_files}
  COMMENT "lcm-gen: simulator message types")
add_custom_target(bluefoot_lcmtypes_gen DEPENDS ${_hpp} ${_py})
add_library(bluefoot_lcmtypes INTERFACE)
add_dependencies(bluefoot_lcmtypes bluefoot_lcmtypes_gen)
# SYSTEM: lcm-gen's code warns under -Wmaybe-uninitialized (docs/toolchain_notes.md 1).
target_include_directories(bluefoot_lcmtypes SYSTEM INTERFACE ${_gen}/cpp)
target_link_libraries(bluefoot_lcmtypes INTERFACE bluefoot::lcm)
# Where tools/bluefoot finds the Python modules (BLUEFOOT_BUILD_DIR/sim/lcmtypes/gen/python).
set(BLUEFOOT_LCMTYPES_PYTHON ${_gen}/python CACHE INTERNAL "")

# For lcm-spy: the same types as a jar (CLASSPATH=build/host/sim/lcmtypes/bluefoot_lcmtypes.jar),
# built with the host preset when a JDK and Debian's lcm.jar are there.
find_package(Java COMPONENTS Development QUIET)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(Java_FOUND AND LCM_JAR)
  set(_jar ${CMAKE_CURRENT_BINARY_DIR}/bluefoot_lcmtypes.jar)
  set(_jdir ${_gen}/java)
  add_custom_command(
    OUTPUT ${_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_jdir}
    COMMAND ${LCM_GEN} --java --jpath ${_jdir}/src ${_lcm_files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_jdir}/classes
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${_jdir}/classes ${_jdir}/src/bluefoot/*.java
    COMMAND ${Java_JAR_EXECUTABLE} cf ${_jar} -C ${_jdir}/classes .
    DEPENDS ${_lcm_files}
    COMMENT "lcm-gen --java + javac: bluefoot_lcmtypes.jar for lcm-spy")
  add_custom_target(bluefoot_lcmtypes_jar ALL DEPENDS ${_jar})
endif()
