# The on-target cost benchmark (docs/firmware.md "Cost"): ring buffer, EXI, bring-up status line,
# kinematics, under QEMU -icount (tools/bluefoot bench firmware) and natively.
bluefoot_add_target_test(NAME firmware_bench SOURCES firmware_bench_test.cpp
                         LIBS bluefoot_ring_buffer bluefoot_bringup_common bluefoot_exi
                              bluefoot_exi_stream bluefoot_kinematics)
