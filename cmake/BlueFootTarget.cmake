# Firmware images and on-target tests (docs/firmware.md).
#
# bluefoot_add_target_test(NAME n SOURCES ... [LIBS ...] [TOLERANCE rel])
#   One test source (it defines bluefoot_target_test_run(), see
#   firmware/target_test/include/bluefoot/target_test/target_test.h), three builds:
#   host preset:    a native program build/host/target_tests/<n>_native, ctest `native.<n>`;
#   tm4c123 preset: an ELF for QEMU mps2-an386 (Cortex-M4F), ctest `qemu.<n>`;
#   rm48 preset:    an ELF for QEMU -M none -cpu cortex-r5f (Cortex-R4F code), ctest `qemu.<n>`.
#   In a chip preset a second ctest `qemu.<n>.vs_host` runs the QEMU ELF and the host program and
#   compares every reported number (float32 within TOLERANCE, relative, default 1e-5; integers
#   exactly). It needs the host preset built first (tools/bluefoot test builds host first).
#
# bluefoot_add_firmware_image(<target> LINKER_SCRIPT ld)
#   Turns an executable into a chip image: linker script, map file, .bin beside the ELF, the
#   -fstack-usage/-fcallgraph-info files the stack check reads, and the budget test
#   `image.<target>.budgets` (size vs flash/RAM budget, no heap symbols, worst stack path per stack;
#   the stacks of each chip are listed in tools/bluefoot_cli/firmware_report.py).
#
# bluefoot_chip_port(<chip> DRIVERS ... TESTS ... PORT ... LINKER_SCRIPT ld)
#   One chip port (firmware/ports/<chip>, headers in its include/). Host preset: the DRIVERS
#   against the simulated register file (bluefoot_<chip>_drivers_sim) and their GoogleTest
#   program <chip>_drivers_test from TESTS. The chip's own preset: the same DRIVERS against real
#   registers (bluefoot_<chip>_drivers), the composition root and start-up PORT as the OBJECT
#   library bluefoot_port_<chip> (so the vector table is always linked), and the image's linker
#   script as BLUEFOOT_<CHIP>_LD. Other presets: nothing.
#
# bluefoot_chip_app(<name> CHIP <chip> SOURCES ... [LIBS ...])
#   A chip application, built only in that chip's preset: linked into bluefoot_port_<chip> and
#   made a firmware image (bluefoot_add_firmware_image) with the port's linker script.

set(BLUEFOOT_HOST_BUILD_DIR ${CMAKE_SOURCE_DIR}/build/host
    CACHE PATH "host preset build tree whose native test programs the QEMU results are compared with")
set(BLUEFOOT_QEMU_RUNNER ${CMAKE_SOURCE_DIR}/tools/bluefoot_cli/qemu.py)

set(_tt ${CMAKE_SOURCE_DIR}/firmware/target_test/ld)
if(BLUEFOOT_TARGET STREQUAL "tm4c123")
  set(BLUEFOOT_QEMU_MACHINE m4)
  set(BLUEFOOT_TARGET_TEST_LD ${_tt}/mps2_an386.ld)
elseif(BLUEFOOT_TARGET STREQUAL "rm48")
  set(BLUEFOOT_QEMU_MACHINE r5)
  set(BLUEFOOT_TARGET_TEST_LD ${_tt}/r5f_none.ld)
endif()

function(bluefoot_add_target_test)
  cmake_parse_arguments(ARG "" "NAME;TOLERANCE" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TOLERANCE)
    set(ARG_TOLERANCE 1e-5)
  endif()
  set(exe target_test_${ARG_NAME})
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE bluefoot_target_test_rt ${ARG_LIBS})
  bluefoot_project_flags(${exe})
  bluefoot_firmware_flags(${exe})
  if(BLUEFOOT_TARGET STREQUAL "host")
    set_target_properties(${exe} PROPERTIES OUTPUT_NAME ${ARG_NAME}_native
                                            RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/target_tests)
    add_test(NAME native.${ARG_NAME}
             COMMAND ${Python3_EXECUTABLE} ${BLUEFOOT_QEMU_RUNNER} native $<TARGET_FILE:${exe}>)
    set_tests_properties(native.${ARG_NAME} PROPERTIES LABELS "target_test" TIMEOUT 30)
    return()
  endif()
  set_target_properties(${exe} PROPERTIES OUTPUT_NAME ${ARG_NAME} SUFFIX .elf
                                          RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/target_tests)
  target_link_options(${exe} PRIVATE -T${BLUEFOOT_TARGET_TEST_LD}
                      -Wl,-Map=${CMAKE_BINARY_DIR}/target_tests/${ARG_NAME}.map)
  set_property(TARGET ${exe} APPEND PROPERTY LINK_DEPENDS ${BLUEFOOT_TARGET_TEST_LD})
  add_test(NAME qemu.${ARG_NAME}
           COMMAND ${Python3_EXECUTABLE} ${BLUEFOOT_QEMU_RUNNER} run --machine ${BLUEFOOT_QEMU_MACHINE}
                   $<TARGET_FILE:${exe}>)
  add_test(NAME qemu.${ARG_NAME}.vs_host
           COMMAND ${Python3_EXECUTABLE} ${BLUEFOOT_QEMU_RUNNER} compare --machine ${BLUEFOOT_QEMU_MACHINE}
                   --tolerance ${ARG_TOLERANCE}
                   --native ${BLUEFOOT_HOST_BUILD_DIR}/target_tests/${ARG_NAME}_native
                   $<TARGET_FILE:${exe}>)
  set_tests_properties(qemu.${ARG_NAME} qemu.${ARG_NAME}.vs_host
                       PROPERTIES LABELS "target_test;qemu" TIMEOUT 60)
endfunction()

# Stack use per function and the call graph, for the stack check of every chip image.
if(NOT BLUEFOOT_TARGET STREQUAL "host")
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fstack-usage> $<$<COMPILE_LANGUAGE:C,CXX>:-fcallgraph-info=su>)
endif()

set(BLUEFOOT_FIRMWARE_REPORT ${CMAKE_SOURCE_DIR}/tools/bluefoot_cli/firmware_report.py)

function(bluefoot_add_firmware_image target)
  cmake_parse_arguments(ARG "" "LINKER_SCRIPT" "" ${ARGN})
  if(BLUEFOOT_TARGET STREQUAL "host")
    message(FATAL_ERROR "bluefoot_add_firmware_image(${target}) is for the chip presets only")
  endif()
  set(dir ${CMAKE_BINARY_DIR}/images)
  set_target_properties(${target} PROPERTIES SUFFIX .elf RUNTIME_OUTPUT_DIRECTORY ${dir})
  target_link_options(${target} PRIVATE -T${ARG_LINKER_SCRIPT} -Wl,-Map=${dir}/${target}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${ARG_LINKER_SCRIPT})
  add_custom_command(TARGET ${target} POST_BUILD
                     COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> ${dir}/${target}.bin
                     COMMENT "raw image ${target}.bin")
  file(GENERATE OUTPUT ${dir}/${target}.json CONTENT
"{\"name\": \"${target}\", \"chip\": \"${BLUEFOOT_TARGET}\", \"elf\": \"$<TARGET_FILE:${target}>\",
 \"bin\": \"${dir}/${target}.bin\", \"map\": \"${dir}/${target}.map\", \"build_dir\": \"${CMAKE_BINARY_DIR}\"}
")
  add_test(NAME image.${target}.budgets
           COMMAND ${Python3_EXECUTABLE} ${BLUEFOOT_FIRMWARE_REPORT} check ${dir}/${target}.json)
  set_tests_properties(image.${target}.budgets PROPERTIES LABELS "image" TIMEOUT 60)
endfunction()

function(bluefoot_chip_port chip)
  cmake_parse_arguments(ARG "" "LINKER_SCRIPT" "DRIVERS;TESTS;PORT" ${ARGN})
  if(BLUEFOOT_TARGET STREQUAL "host")
    set(drivers bluefoot_${chip}_drivers_sim)
    set(mmio bluefoot_mmio_sim)
  elseif(BLUEFOOT_TARGET STREQUAL "${chip}")
    set(drivers bluefoot_${chip}_drivers)
    set(mmio bluefoot_mmio)
  else()
    return()
  endif()
  add_library(${drivers} STATIC ${ARG_DRIVERS})
  target_include_directories(${drivers} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${drivers} PUBLIC bluefoot_hal bluefoot_port_common bluefoot_robot_model ${mmio})
  bluefoot_project_flags(${drivers})
  bluefoot_firmware_flags(${drivers})
  if(BLUEFOOT_TARGET STREQUAL "host")
    bluefoot_add_gtest(${chip}_drivers_test SOURCES ${ARG_TESTS} LIBS ${drivers} bluefoot_host_check
                       LABELS driver)
    return()
  endif()
  add_library(bluefoot_port_${chip} OBJECT ${ARG_PORT})
  target_include_directories(bluefoot_port_${chip} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(bluefoot_port_${chip} PUBLIC ${drivers})
  bluefoot_project_flags(bluefoot_port_${chip})
  bluefoot_firmware_flags(bluefoot_port_${chip})
  string(TOUPPER ${chip} CHIP)
  set(BLUEFOOT_${CHIP}_LD ${ARG_LINKER_SCRIPT} CACHE INTERNAL "linker script of the ${chip} images")
endfunction()

function(bluefoot_chip_app name)
  cmake_parse_arguments(ARG "" "CHIP" "SOURCES;LIBS" ${ARGN})
  if(NOT BLUEFOOT_TARGET STREQUAL "${ARG_CHIP}")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE bluefoot_port_${ARG_CHIP} ${ARG_LIBS})
  bluefoot_project_flags(${name})
  bluefoot_firmware_flags(${name})
  string(TOUPPER ${ARG_CHIP} CHIP)
  bluefoot_add_firmware_image(${name} LINKER_SCRIPT ${BLUEFOOT_${CHIP}_LD})
endfunction()

# A ctest test (chip presets only) that fails if the ELF of <target> defines or references any heap
# function (the one list: tools/bluefoot_cli/heap_check.py).
#   bluefoot_add_heap_free_test(<test name> <target>)
function(bluefoot_add_heap_free_test name target)
  if(BLUEFOOT_TARGET STREQUAL "host")
    return()
  endif()
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bluefoot_cli/heap_check.py
                   --nm arm-none-eabi-nm $<TARGET_FILE:${target}>)
endfunction()
