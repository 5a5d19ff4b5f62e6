# The motion brain (RM48) application: state machine, gait control, IK, the EXI links to the
# TM4C and the ODROID. The same sources in the RM48 image and in SIL (sim/run/firmware_rig).
bluefoot_firmware_library(bluefoot_motion_brain
  SOURCES src/motion_brain_app.cpp src/motion_state.cpp src/walk_controller.cpp
          src/gait_phases.cpp src/gait_pattern.cpp src/joint_guard.cpp src/given_foothold.cpp
  PUBLIC_LIBS bluefoot_hal bluefoot_exi bluefoot_kinematics bluefoot_script bluefoot_params bluefoot_cpg bluefoot_foothold bluefoot_zmp
              bluefoot_attitude_hal
              bluefoot_common)

bluefoot_add_gtest(bluefoot_motion_brain_test
  SOURCES src/motion_state_test.cpp src/gait_pattern_test.cpp src/joint_guard_test.cpp
          src/motion_brain_app_test.cpp src/push_reflex_test.cpp
          src/given_foothold_test.cpp
  LIBS bluefoot_motion_brain bluefoot_port_host)

# The RM48 image: the port's drivers under the motion brain, one step per 10 ms.
bluefoot_chip_app(motion_brain_rm48 CHIP rm48 SOURCES src/main_rm48.cpp LIBS bluefoot_motion_brain)

# The whole application on the chips under QEMU (and natively), compared with the host run; its
# walking step's instruction count is what `tools/bluefoot bench gait` reports.
bluefoot_add_target_test(NAME motion_brain SOURCES src/motion_brain_target_test.cpp
                         LIBS bluefoot_motion_brain bluefoot_ring_buffer TOLERANCE 1e-3)
bluefoot_add_heap_free_test(motion_brain.heap_free target_test_motion_brain)

# Performance: a Google Benchmark program (never a ctest test). tools/bluefoot bench gait.
if(BLUEFOOT_TARGET STREQUAL "host")
  add_executable(bluefoot_motion_brain_benchmark src/motion_brain_benchmark.cpp)
  target_link_libraries(bluefoot_motion_brain_benchmark PRIVATE bluefoot_motion_brain
                        bluefoot_ring_buffer benchmark::benchmark)
  bluefoot_project_flags(bluefoot_motion_brain_benchmark)
endif()
