# Bring-up image of the TM4C123 (builds in the tm4c123 preset only): clock, tick, UART echo,
# GPIO, ADC. Replaced by the lower brain application, which links into the same port.
bluefoot_chip_app(bringup_tm4c123 CHIP tm4c123 SOURCES main.cpp LIBS bluefoot_bringup_common)
