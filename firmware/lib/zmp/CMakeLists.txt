# ZMP trunk placement of thesis 5.4 (eq. 5.10-5.13): static ZMP from the point-mass model, trunk
# reference pulled toward the support, workspace force.
bluefoot_firmware_library(bluefoot_zmp SOURCES src/zmp_model.cpp src/zmp_float.cpp
                          PUBLIC_LIBS bluefoot_kinematics bluefoot_params)

bluefoot_add_gtest(bluefoot_zmp_test SOURCES src/zmp_test.cpp LIBS bluefoot_zmp)
# The three gait libraries composed (CPG -> foothold -> IK -> ZMP): the walk's support margin.
bluefoot_add_gtest(bluefoot_zmp_gait_test SOURCES src/zmp_gait_test.cpp
                   LIBS bluefoot_zmp bluefoot_foothold)

# Fails if one second of the whole gait loop (CPG, foothold, IK, ZMP) touches the heap (operator
# new replaced, malloc & co. wrapped).
bluefoot_add_gtest(bluefoot_gait_no_alloc_test SOURCES src/gait_no_alloc_test.cpp
                   LIBS bluefoot_zmp bluefoot_foothold bluefoot_alloc_hook_test)

# The same float32 gait loop on the chips under QEMU (and natively), compared value by value.
# Tolerance 1e-4 (absolute below 1): newlib's and glibc's sinf/expf/atan2f differ by an ulp, and
# the contracting CPG keeps such differences at that size over the 300 steps.
bluefoot_add_target_test(NAME gait SOURCES src/gait_target_test.cpp
                         LIBS bluefoot_zmp bluefoot_foothold TOLERANCE 1e-4)
bluefoot_add_heap_free_test(gait.heap_free target_test_gait)
