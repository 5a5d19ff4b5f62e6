# CPG of thesis 5.2 (eq. 5.1-5.4): coupled Hopf oscillators, duty-factor shaping, reflexes.
bluefoot_firmware_library(bluefoot_cpg SOURCES src/cpg_model.cpp src/cpg_float.cpp
                          PUBLIC_LIBS bluefoot_robot_model bluefoot_params)

bluefoot_add_gtest(bluefoot_cpg_test
                   SOURCES src/cpg_oscillator_test.cpp src/cpg_lock_test.cpp src/cpg_reflex_test.cpp
                   LIBS bluefoot_cpg)
