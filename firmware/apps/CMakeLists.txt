# Firmware applications (composition roots), the same sources on the chip and in SIL.
bluefoot_add_subdirectories()
