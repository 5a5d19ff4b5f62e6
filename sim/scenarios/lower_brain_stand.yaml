# The lower brain application on the simulated TM4C stands the robot up: the ground station
# commands online at 0.2 s, the RM48 stand-in sends the sit-and-rise pose as Rm48ToTm4c, and only
# the lower brain's AX-12 bytes move the servos (docs/lower_brain.md). At 6 s the XBee link is cut:
# torque off 1 s after the last packet, power off 20 ms later, nothing re-enabled. Servo 7 is
# silent from 4 s (reported lost) and every line has a bit error rate of 1e-5.
name: lower_brain_stand
duration_s: 8
seed: 11
terrain: {type: flat}
controller: {type: lower_brain}
faults:
  links:
    - {link: gs_tm4c, bit_error_rate: 1.0e-5, cut_s: [[6, 100]]}
    - {link: tm4c_gs, bit_error_rate: 1.0e-5}
    - {link: tm4c_rm48, bit_error_rate: 1.0e-5}
    - {link: rm48_tm4c, bit_error_rate: 1.0e-5}
    - {link: servo_bus, bit_error_rate: 1.0e-5}
  servos:
    - {id: 7, silent_s: [[4, 100]]}
