# Bring-up application logic shared by both chip images (HAL only; tested on the host).
bluefoot_firmware_library(bluefoot_bringup_common SOURCES bringup.cpp PUBLIC_LIBS bluefoot_hal bluefoot_exi)
bluefoot_add_target_test(NAME bringup_format SOURCES bringup_format_test.cpp
                         LIBS bluefoot_bringup_common)
bluefoot_add_target_test(NAME bringup_echo SOURCES bringup_echo_test.cpp
                         LIBS bluefoot_bringup_common bluefoot_exi_stream bluefoot_ring_buffer)
