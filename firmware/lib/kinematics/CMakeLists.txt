# Leg kinematics (thesis 4.1) and the COG (eq. 5.11): FK, IK, Jacobian, damped least squares.
bluefoot_firmware_library(bluefoot_kinematics SOURCES src/kinematics_float.cpp src/leg_odometry.cpp
                          PUBLIC_LIBS bluefoot_robot_model bluefoot::eigen)

bluefoot_add_gtest(bluefoot_kinematics_test
                   SOURCES src/leg_fk_test.cpp src/leg_ik_test.cpp src/leg_velocity_test.cpp src/cog_test.cpp
                           src/leg_odometry_test.cpp
                   LIBS bluefoot_kinematics)

# Fails if FK/IK/Jacobian/COG touch the heap (operator new replaced, malloc & co. wrapped).
bluefoot_add_gtest(bluefoot_kinematics_no_alloc_test SOURCES src/no_alloc_test.cpp
                   LIBS bluefoot_kinematics bluefoot_alloc_hook_test)

# The same float32 code on the chips under QEMU (and natively), compared value by value.
bluefoot_add_target_test(NAME kinematics SOURCES src/kinematics_target_test.cpp
                         LIBS bluefoot_kinematics)
# The chip ELF links no heap: no malloc, free, _sbrk or operator new in its symbol table.
bluefoot_add_heap_free_test(kinematics.heap_free target_test_kinematics)

# Performance: a Google Benchmark program (never a ctest test). tools/bluefoot bench kinematics.
if(BLUEFOOT_TARGET STREQUAL "host")
  add_executable(bluefoot_kinematics_benchmark src/kinematics_benchmark.cpp)
  target_link_libraries(bluefoot_kinematics_benchmark PRIVATE bluefoot_kinematics
                                                              benchmark::benchmark)
  bluefoot_project_flags(bluefoot_kinematics_benchmark)
endif()
