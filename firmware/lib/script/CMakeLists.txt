# The motion brain's script interpreter (thesis 3.1.1): a bounded command language, no heap.
bluefoot_firmware_library(bluefoot_script SOURCES src/script.cpp)
bluefoot_add_gtest(bluefoot_script_test SOURCES src/script_test.cpp src/script_fuzz_test.cpp
                   LIBS bluefoot_script)
