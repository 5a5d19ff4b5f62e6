# Faults on the lower brain chain while standing (docs/lower_brain.md). Both applications run as in
# the default run (`type: lower_brain` is the same rig as `type: firmware`): the ground station
# commands online at 0.1 s and sends "stand", the motion brain sits and stands up, and only the
# lower brain's AX-12 bytes move the servos. Servo 7 is silent from 4 s (reported lost; the motion
# brain refuses feedback without it and holds its pose), at 6 s the XBee link is cut: torque off
# 1 s after the last packet, power off 20 ms later, nothing re-enabled. Every line has a bit error
# rate of 1e-5.
name: lower_brain_stand
duration_s: 8
seed: 11
terrain: {type: flat}
controller: {type: lower_brain}
commands:
  - {time_s: 0, script: stand}
faults:
  links:
    - {link: gs_tm4c, bit_error_rate: 1.0e-5, cut_s: [[6, 100]]}
    - {link: tm4c_gs, bit_error_rate: 1.0e-5}
    - {link: tm4c_rm48, bit_error_rate: 1.0e-5}
    - {link: rm48_tm4c, bit_error_rate: 1.0e-5}
    - {link: servo_bus, bit_error_rate: 1.0e-5}
  servos:
    - {id: 7, silent_s: [[4, 100]]}
