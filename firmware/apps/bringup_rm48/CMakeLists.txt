# Bring-up image of the RM48 (builds in the rm48 preset only): PLL, RTI tick, SCI/LIN echo.
# Replaced by the motion brain application, which links into the same port.
bluefoot_chip_app(bringup_rm48 CHIP rm48 SOURCES main.cpp LIBS bluefoot_bringup_common)
