# System tests of the simulator that need more than one program (unit tests live beside the code).
add_test(NAME sim.multiprocess_lockstep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multiprocess_test.sh $<TARGET_FILE:bluefoot_sil_demo>)
set_tests_properties(sim.multiprocess_lockstep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS sim)
bluefoot_add_pytest(sim.cli ${CMAKE_CURRENT_SOURCE_DIR}/test_sim_cli.py LABELS sim)
bluefoot_add_pytest(sim.input ${CMAKE_CURRENT_SOURCE_DIR}/test_sim_input.py LABELS sim)
bluefoot_add_pytest(sim.stop_signals ${CMAKE_CURRENT_SOURCE_DIR}/test_sim_signals.py LABELS sim)
# The robot world in three processes (bluefoot_sim --multiprocess) against the in-process run.
add_test(NAME sim.multiprocess_world
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multiprocess_sim_test.sh $<TARGET_FILE:bluefoot_sim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/../scenarios/lower_brain_stand.yaml)
set_tests_properties(sim.multiprocess_world PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS sim)
# The default trot (both real applications, the motion brain walking) for 6 s.
add_test(NAME sim.multiprocess_trot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multiprocess_sim_test.sh $<TARGET_FILE:bluefoot_sim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/../scenarios/trot_flat.yaml 6)
set_tests_properties(sim.multiprocess_trot PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS sim)
bluefoot_add_pytest(sim.multiprocess_signals ${CMAKE_CURRENT_SOURCE_DIR}/test_multiprocess_signals.py
                    LABELS sim)
