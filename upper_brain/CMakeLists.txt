# The ODROID "upper brain" (thesis chapter VI): LIDAR drivers, terrain from point clouds (PCL),
# goal tracking (OpenCV), footholds and navigation. Linux only (host preset). docs/upper_brain.md.

# Under ASan, Eigen stops trusting glibc's 16-byte aligned malloc (Memory.h checks
# __SANITIZE_ADDRESS__) and pads its own allocations, while Debian's PCL, built without ASan, frees
# them with plain free(): a bad free in host-asan. glibc's malloc is 16-byte aligned on x86-64 and
# Eigen's default alignment is 16 here, so tell Eigen so in every upper-brain target.
add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)

# LIDAR drivers: parsers as byte-in state machines, the serial port behind a small interface.
add_library(bluefoot_upper_drivers STATIC
  drivers/scip_parser.cpp drivers/urg_driver.cpp drivers/xv11_parser.cpp drivers/xv11_driver.cpp drivers/time_sync.cpp
  drivers/termios_port.cpp drivers/custom_baud.cpp)
target_include_directories(bluefoot_upper_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bluefoot_project_flags(bluefoot_upper_drivers)

# Test support: a simulated device behind a pseudo-terminal; the fuzz harness.
add_library(bluefoot_upper_testing STATIC drivers/testing/pty_device.cpp drivers/testing/virtual_port.cpp
                                          drivers/lidar_fuzz.cpp)
target_link_libraries(bluefoot_upper_testing PUBLIC bluefoot_upper_drivers bluefoot_lidar_wire util
                                                    pthread)
bluefoot_project_flags(bluefoot_upper_testing)

bluefoot_add_gtest(upper_drivers_test
  SOURCES drivers/scip_parser_test.cpp drivers/xv11_parser_test.cpp drivers/time_sync_test.cpp
          drivers/urg_driver_pty_test.cpp drivers/urg_drift_test.cpp
          drivers/xv11_driver_pty_test.cpp drivers/xv11_drift_test.cpp
          drivers/lidar_fuzz_test.cpp
  LIBS bluefoot_upper_testing)

add_executable(upper_lidar_fuzz drivers/lidar_fuzz_main.cpp)
target_link_libraries(upper_lidar_fuzz PRIVATE bluefoot_upper_testing)
bluefoot_project_flags(upper_lidar_fuzz)

# Terrain: scans to points (pose per beam), the moving elevation map, PCL filters and planes.
# No bluefoot_exi here: it carries EIGEN_NO_MALLOC (firmware rule), which PCL's Eigen use breaks.
# PCL linked by component (docs: toolchain notes; ${PCL_LIBRARIES} drags VTK and Qt in).
find_package(PCL 1.10 REQUIRED COMPONENTS common filters sample_consensus segmentation search kdtree)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs video)
add_library(bluefoot_upper_terrain STATIC
  terrain/pose_history.cpp terrain/scan_projection.cpp terrain/elevation_map.cpp
  terrain/pcl_terrain.cpp terrain/terrain_mapper.cpp terrain/foot_height_correction.cpp)
target_include_directories(bluefoot_upper_terrain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bluefoot_upper_terrain SYSTEM PUBLIC ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bluefoot_upper_terrain PUBLIC bluefoot::eigen bluefoot_lcmtypes
  ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
  ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
  opencv_core opencv_imgproc opencv_imgcodecs)
bluefoot_project_flags(bluefoot_upper_terrain)

bluefoot_add_gtest(upper_terrain_test SOURCES terrain/terrain_test.cpp LIBS bluefoot_upper_terrain)
bluefoot_add_gtest(upper_foot_height_test SOURCES terrain/foot_height_correction_test.cpp
                   LIBS bluefoot_upper_terrain)

# Surface reconstruction on small windows (MLS normals and curvature, greedy triangulation). Apart
# from bluefoot_upper_terrain: libpcl_surface loads VTK's shared libraries (its optional
# dependency), which only the users of this library need.
find_package(PCL 1.10 REQUIRED COMPONENTS surface)
add_library(bluefoot_upper_surface STATIC terrain/surface_patch.cpp)
target_link_libraries(bluefoot_upper_surface PUBLIC bluefoot_upper_terrain ${PCL_SURFACE_LIBRARIES})
bluefoot_project_flags(bluefoot_upper_surface)
bluefoot_add_gtest(upper_surface_test SOURCES terrain/surface_patch_test.cpp
  LIBS bluefoot_upper_surface)

# The RM48 link (EXI Tables 7-8). bluefoot_exi is PRIVATE: its EIGEN_NO_MALLOC stays in here.
add_library(bluefoot_upper_link STATIC link/rm48_link.cpp)
target_include_directories(bluefoot_upper_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_upper_link PRIVATE bluefoot_exi)
bluefoot_project_flags(bluefoot_upper_link)
bluefoot_add_gtest(upper_link_test SOURCES link/rm48_link_test.cpp LIBS bluefoot_upper_link)

# Footholds on the map and potential-field navigation.
add_library(bluefoot_upper_nav STATIC nav/foothold_cost.cpp nav/potential_field.cpp nav/grid_planner.cpp)
target_link_libraries(bluefoot_upper_nav PUBLIC bluefoot_upper_terrain)
bluefoot_project_flags(bluefoot_upper_nav)
bluefoot_add_gtest(upper_nav_test SOURCES nav/nav_test.cpp LIBS bluefoot_upper_nav)
# Footholds on the MLS surface (apart: bluefoot_upper_surface loads VTK).
add_library(bluefoot_upper_foothold_surface STATIC nav/foothold_surface.cpp)
target_link_libraries(bluefoot_upper_foothold_surface PUBLIC bluefoot_upper_nav bluefoot_upper_surface)
bluefoot_project_flags(bluefoot_upper_foothold_surface)
bluefoot_add_gtest(upper_foothold_surface_test SOURCES nav/foothold_surface_test.cpp
  LIBS bluefoot_upper_foothold_surface)

# Goal tracking (OpenCV) and the ray-cast camera renderer of the scene.
add_library(bluefoot_upper_vision STATIC vision/scene_renderer.cpp vision/goal_tracker.cpp)
# The ray caster's per-pixel loop, optimised in every preset (the host-asan test renders 300 frames).
set_source_files_properties(vision/scene_renderer.cpp PROPERTIES COMPILE_OPTIONS "-O2")
target_include_directories(bluefoot_upper_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bluefoot_upper_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bluefoot_upper_vision PUBLIC bluefoot::eigen opencv_core opencv_imgproc
                                                   opencv_video)
bluefoot_project_flags(bluefoot_upper_vision)
bluefoot_add_gtest(upper_vision_test SOURCES vision/vision_test.cpp LIBS bluefoot_upper_vision)

# Per-call costs (tools/bluefoot bench upper).
add_executable(upper_benchmark bench/upper_benchmark.cpp bench/surface_benchmark.cpp
                               bench/xv11_benchmark.cpp)
target_link_libraries(upper_benchmark PRIVATE bluefoot_upper_nav bluefoot_upper_vision
                                              bluefoot_upper_surface bluefoot_upper_foothold_surface
                                              bluefoot_upper_drivers bluefoot_lidar_wire
                                              benchmark::benchmark)
bluefoot_project_flags(upper_benchmark)

# The terrain pipeline on the simulator's stairs (ray-cast URG model -> SCIP bytes -> map).
# sil/sil_world carries the simulator's world (and with it the firmware's EIGEN_NO_MALLOC): its
# headers expose no Eigen allocation and it is kept apart from the PCL libraries.
add_library(bluefoot_upper_sil STATIC sil/sil_world.cpp sil/xv11_sil_device.cpp)
target_include_directories(bluefoot_upper_sil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_upper_sil PUBLIC bluefoot::eigen PRIVATE bluefoot_sim_world
                                                                        bluefoot_lidar_wire)
bluefoot_project_flags(bluefoot_upper_sil)
bluefoot_add_gtest(upper_stairs_sil_test SOURCES sil/stairs_terrain_test.cpp
  LIBS bluefoot_upper_terrain bluefoot_upper_link bluefoot_upper_drivers bluefoot_lidar_wire
       bluefoot_upper_sil)
# The program's XV-11 path (app/lidar_source) on the SIL XV-11, in virtual time.
bluefoot_add_gtest(upper_xv11_sil_test SOURCES sil/xv11_terrain_test.cpp app/lidar_source.cpp
  LIBS bluefoot_upper_terrain bluefoot_upper_testing bluefoot_upper_sil)

# The upper brain in the walking simulation, in process (docs/upper_brain.md, "In the loop"):
# the ODROID's devices on the simulator's side (URG emulator on a simulated line, the RM48 link),
# kept apart from the PCL/OpenCV code by a header without simulator types.
add_library(bluefoot_upper_sil_devices STATIC sil/odroid_devices.cpp sil/sim_serial_port.cpp
                                              sil/odroid_crossing.cpp)
target_include_directories(bluefoot_upper_sil_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_upper_sil_devices PUBLIC bluefoot::eigen bluefoot::lcm
                      PRIVATE bluefoot_sim_run bluefoot_lidar_wire)
bluefoot_project_flags(bluefoot_upper_sil_devices)
bluefoot_add_gtest(upper_crossing_test SOURCES sil/odroid_crossing_test.cpp
  LIBS bluefoot_upper_sil_devices bluefoot_sim_run)
add_library(bluefoot_upper_sil_node STATIC sil/odroid_sil.cpp app/upper_node.cpp)
target_include_directories(bluefoot_upper_sil_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bluefoot_upper_sil_node PUBLIC bluefoot_upper_sil_devices
  PRIVATE bluefoot_upper_nav bluefoot_upper_foothold_surface bluefoot_upper_vision
          bluefoot_upper_link bluefoot_upper_drivers)
bluefoot_project_flags(bluefoot_upper_sil_node)
# Stair accuracy on the walking robot (docs/upper_brain.md "Accuracy in SIL").
add_library(bluefoot_upper_sil_stairs STATIC sil/stairs_accuracy.cpp)
target_link_libraries(bluefoot_upper_sil_stairs PUBLIC bluefoot_upper_sil_node
                      PRIVATE bluefoot_upper_terrain)
bluefoot_project_flags(bluefoot_upper_sil_stairs)
bluefoot_add_gtest(upper_stairs_walk_sil_test SOURCES sil/stairs_walk_sil_test.cpp
  LIBS bluefoot_upper_sil_stairs bluefoot_sim_run)
if(TARGET upper_stairs_walk_sil_test)
  target_compile_definitions(upper_stairs_walk_sil_test PRIVATE
    BLUEFOOT_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios")
endif()
find_package(nlohmann_json 3 REQUIRED)
add_executable(bluefoot_nav_sim sil/nav_sim_main.cpp sil/nav_metrics.cpp sil/nav_summary.cpp)
target_link_libraries(bluefoot_nav_sim PRIVATE bluefoot_upper_sil_node bluefoot_sim_multiprocess)
bluefoot_project_flags(bluefoot_nav_sim)
add_library(bluefoot_upper_nav_testing STATIC sil/testing/nav_run.cpp
  sil/testing/nav_seed_results.cpp sil/nav_metrics.cpp)
target_link_libraries(bluefoot_upper_nav_testing PUBLIC bluefoot_upper_sil_node bluefoot_sim_run)
target_include_directories(bluefoot_upper_nav_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bluefoot_project_flags(bluefoot_upper_nav_testing)
bluefoot_add_gtest(upper_nav_sil_test SOURCES sil/nav_sil_test.cpp LIBS bluefoot_upper_nav_testing)
# The ten-seed goal check: one ctest entry per seed (ctest spreads them over the cores), then a
# summary that needs all ten (the nav_seeds fixture) and asserts the rate and the mean SPL.
if(BLUEFOOT_TARGET STREQUAL "host")
  set(_nav_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/nav_seed_results)
  file(MAKE_DIRECTORY ${_nav_seed_dir})
  add_executable(upper_nav_seeds_test sil/nav_seeds_test.cpp)
  add_executable(upper_nav_seeds_summary_test sil/nav_seeds_summary_test.cpp)
  foreach(_t upper_nav_seeds_test upper_nav_seeds_summary_test)
    target_link_libraries(${_t} PRIVATE bluefoot_upper_nav_testing GTest::gtest_main)
    bluefoot_project_flags(${_t})
  endforeach()
  foreach(_t upper_nav_sil_test upper_nav_seeds_test upper_nav_seeds_summary_test)
    target_compile_definitions(${_t} PRIVATE
      BLUEFOOT_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios"
      BLUEFOOT_NAV_SEED_DIR="${_nav_seed_dir}")
  endforeach()
  gtest_discover_tests(upper_nav_seeds_test DISCOVERY_TIMEOUT 60
    PROPERTIES FIXTURES_SETUP nav_seeds)
  gtest_discover_tests(upper_nav_seeds_summary_test DISCOVERY_TIMEOUT 60
    PROPERTIES FIXTURES_REQUIRED nav_seeds)
endif()

# The upper brain as its own lockstep process (a fourth, beside the simulator, the lower and the
# motion brain) against the in-process run: the same summary and log (docs/upper_brain.md).
add_test(NAME upper.multiprocess_nav
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/multiprocess_nav_test.sh
                 $<TARGET_FILE:bluefoot_nav_sim> ${CMAKE_CURRENT_SOURCE_DIR}/tests/nav_short.yaml)
set_tests_properties(upper.multiprocess_nav PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS sim)

# The program (tools/bluefoot upper).
add_executable(bluefoot_upper app/upper_main.cpp app/upper_node.cpp app/lidar_source.cpp)
target_link_libraries(bluefoot_upper PRIVATE bluefoot_upper_nav bluefoot_upper_foothold_surface
  bluefoot_upper_vision
  bluefoot_upper_link bluefoot_upper_testing bluefoot_upper_sil opencv_videoio)
target_include_directories(bluefoot_upper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
bluefoot_project_flags(bluefoot_upper)
bluefoot_add_pytest(upper.cli ${CMAKE_CURRENT_SOURCE_DIR}/tests)
# The program's SIL runs pace a URG / XV-11 device model in real time behind a pty, as the real
# sensors stream whether or not the reader keeps up: sharing a core with another test, the ASan
# build fell behind and the pty dropped bytes (counted parser errors). It runs alone.
set_tests_properties(upper.cli PROPERTIES RUN_SERIAL TRUE)
