# The ODE simulator and the software-in-the-loop harness: see docs/simulator.md.
add_subdirectory(lcmtypes)
add_subdirectory(sensors/lidar_wire)  # LIDAR serial emulators (no ODE), also used by upper_brain tests

# Links, harness and logging (no physics): what a SIL node needs.
add_library(bluefoot_sim_link STATIC
  support/rng.cpp support/event_log.cpp support/stop_request.cpp
  link/uart_line.cpp link/lcm_uart.cpp link/half_duplex.cpp
  harness/sil_harness.cpp harness/lockstep.cpp harness/board_io.cpp harness/hal_demo_setup.cpp)
target_include_directories(bluefoot_sim_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(bluefoot_sim_link PUBLIC bluefoot_port_host bluefoot_lcmtypes bluefoot::lcm
                                               bluefoot_hal_demo nlohmann_json::nlohmann_json)
bluefoot_project_flags(bluefoot_sim_link)

bluefoot_add_gtest(bluefoot_sim_link_test
  SOURCES link/uart_line_test.cpp link/lcm_uart_test.cpp link/half_duplex_test.cpp
          link/table2_links_test.cpp harness/board_io_test.cpp
  LIBS bluefoot_sim_link)

# The ODE world: robot from the robot model, servo model, terrain, contacts, disturbances.
add_library(bluefoot_sim_world STATIC
  world/link_frames.cpp world/servo_model.cpp world/sticking_contact.cpp world/terrain.cpp
  world/world.cpp world/ax12_bus.cpp
  sensors/imu_sensor.cpp sensors/lidar_sensor.cpp sensors/battery_model.cpp)
target_include_directories(bluefoot_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_sim_world PUBLIC bluefoot_robot_model bluefoot_kinematics bluefoot_hal
                                                bluefoot::eigen
                                                PkgConfig::ODE)
bluefoot_project_flags(bluefoot_sim_world)

bluefoot_add_gtest(bluefoot_sim_world_test
  SOURCES world/servo_model_test.cpp world/world_test.cpp sensors/sensors_test.cpp
          world/ax12_bus_test.cpp
  LIBS bluefoot_sim_world bluefoot_sim_link)

# Scenarios, the test controller, one run, the command-line program.
find_package(yaml-cpp REQUIRED)
add_library(bluefoot_sim_run STATIC
  scenario/scenario.cpp scenario/map_reader.cpp control/stand_controller.cpp run/metrics.cpp
  scenario/free_path.cpp scenario/random_boxes.cpp
  run/simulation.cpp
  run/sim_messages.cpp
  run/servo_bus_endpoint.cpp run/attitude_metrics.cpp run/attitude_monitor.cpp firmware/firmware_rig.cpp
  firmware/gait_metrics.cpp)
target_include_directories(bluefoot_sim_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_sim_run PUBLIC bluefoot_sim_world bluefoot_sim_link bluefoot_kinematics bluefoot_params
                                              bluefoot_motion_brain yaml-cpp)
bluefoot_project_flags(bluefoot_sim_run)

# The clock master and its lockstep nodes as processes (also bluefoot_nav_sim's).
add_library(bluefoot_sim_multiprocess STATIC app/multiprocess.cpp)
target_link_libraries(bluefoot_sim_multiprocess PUBLIC bluefoot_sim_run nlohmann_json::nlohmann_json)
bluefoot_project_flags(bluefoot_sim_multiprocess)
add_executable(bluefoot_sim app/bluefoot_sim_main.cpp)
target_link_libraries(bluefoot_sim PRIVATE bluefoot_sim_multiprocess)
bluefoot_project_flags(bluefoot_sim)

add_executable(bluefoot_sil_demo app/sil_demo_main.cpp)
target_link_libraries(bluefoot_sil_demo PRIVATE bluefoot_sim_link)
bluefoot_project_flags(bluefoot_sil_demo)

# Attitude EKF in SIL on the simulator's IMU (issue 9; docs/attitude.md).
bluefoot_add_gtest(bluefoot_attitude_sil_test SOURCES run/attitude_sil_test.cpp
                   LIBS bluefoot_sim_run bluefoot_attitude_hal bluefoot_host_check)
if(TARGET bluefoot_attitude_sil_test)
  target_compile_definitions(bluefoot_attitude_sil_test PRIVATE
                             BLUEFOOT_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
endif()

bluefoot_add_gtest(bluefoot_sim_run_test
  SOURCES scenario/scenario_test.cpp scenario/scenario_fuzz_test.cpp run/simulation_test.cpp
          scenario/free_path_test.cpp
          run/run_failures_test.cpp
          harness/hal_demo_test.cpp
          world/sticking_contact_test.cpp run/servo_bus_endpoint_test.cpp
  LIBS bluefoot_sim_run)
if(TARGET bluefoot_sim_run_test)
  target_compile_definitions(bluefoot_sim_run_test PRIVATE
    BLUEFOOT_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
endif()

add_subdirectory(tests)

add_executable(bluefoot_sim_benchmark bench/sim_benchmark.cpp)
target_link_libraries(bluefoot_sim_benchmark PRIVATE bluefoot_sim_run benchmark::benchmark)
target_compile_definitions(bluefoot_sim_benchmark PRIVATE
  BLUEFOOT_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
bluefoot_project_flags(bluefoot_sim_benchmark)

# The lower brain in SIL (issue 11): the `faults:` scenario key, the TM4C board running the
# lower brain with its simulated peers, the bus cycles counted on the wire.
target_sources(bluefoot_sim_run PRIVATE scenario/faults.cpp run/lower_brain_sil.cpp
                                        run/ground_station.cpp run/servo_wire_monitor.cpp
                                        run/line_faults.cpp
                                        run/servo_bus_substeps.cpp run/lockstep_sim.cpp
                                        run/summary_merge.cpp)
target_link_libraries(bluefoot_sim_run PUBLIC bluefoot_lower_brain)
bluefoot_add_gtest(bluefoot_sim_lower_brain_test
                   SOURCES scenario/faults_test.cpp run/lower_brain_sil_test.cpp
                           run/lockstep_sim_test.cpp
                   LIBS bluefoot_sim_run)
