# Gait regression scenarios (docs/gait.md, "Scenario metrics"): the motion brain in SIL, one ctest
# entry per scenario so that they run in parallel; each asserts its metrics (check_scenario.py).
set(_sim $<TARGET_FILE:bluefoot_sim>)
set(_dir ${CMAKE_SOURCE_DIR}/sim/scenarios)
set(_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scenario.py ${_sim})

function(gait_scenario name)
  add_test(NAME gait.${name} COMMAND ${_check} ${ARGN})
  set_tests_properties(gait.${name} PROPERTIES LABELS "sim;gait" TIMEOUT 240)
endfunction()

# Trot at 60, 80, 100 and 150 mm/s for 60 s: speed within 15 %, drift under 10 %, trot pattern.
foreach(_v 0.06 0.08 0.10 0.15)
  string(REPLACE "." "" _n ${_v})
  add_test(NAME gait.trot_${_n}
           COMMAND ${_check} ${_dir}/trot_flat.yaml --override-speed ${_v} --speed ${_v}
                   --speed-tol 0.15 --lateral-ratio 0.10 --trot-tol 0.05 --gait trot)
  set_tests_properties(gait.trot_${_n} PROPERTIES LABELS "sim;gait" TIMEOUT 240)
endforeach()
gait_scenario(walk_40 ${_dir}/walk_flat.yaml --speed 0.04 --speed-tol 0.15 --lateral-ratio 0.10)
gait_scenario(turn_spot ${_dir}/turn_spot.yaml --yaw-rate 0.3 --yaw-tol 0.15 --trot-tol 0.05)
gait_scenario(walk_turn ${_dir}/walk_turn.yaml --yaw-rate 0.3 --yaw-tol 0.15 --min-travel 1.0)
gait_scenario(gait_switch ${_dir}/gait_switch.yaml --speed 0.05 --speed-tol 0.3)
gait_scenario(slope_up ${_dir}/trot_slope_up.yaml --min-travel 0.5)
gait_scenario(slope_down ${_dir}/trot_slope_down.yaml --min-travel 0.5)
gait_scenario(rough ${_dir}/trot_rough.yaml --speed 0.08 --speed-tol 0.15)
gait_scenario(push ${_dir}/trot_push.yaml --speed 0.10 --speed-tol 0.15)
# The same run twice: byte-identical logs (20 s of the default trot keeps it short).
gait_scenario(deterministic ${_dir}/trot_flat.yaml --duration 20 --twice)
