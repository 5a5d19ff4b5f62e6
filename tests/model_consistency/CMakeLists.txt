# The simulator places its bodies with its own DH walk (sim/world/link_frames.h); the control code
# uses bluefoot_kinematics. This checks that both give the same link frames, so the simulated robot
# is the robot the kinematics describe.
bluefoot_add_gtest(bluefoot_model_consistency_test SOURCES sim_link_frames_test.cpp
                   LIBS bluefoot_kinematics bluefoot_sim_world)
