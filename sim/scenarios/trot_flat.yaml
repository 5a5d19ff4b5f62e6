# The default scenario: the motion brain sits, stands up and trots at 100 mm/s for a minute on
# flat ground (the commands reach it as ground-station scripts over the TM4C's UART).
name: trot_flat
duration_s: 60
seed: 1
terrain:
  type: flat
physics:
  stepper: exact
  friction: 0.8
controller:
  type: firmware
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.10, turn_radps: 0.0}
sensors:
  imu: {enabled: true}
  battery: {net2_charge: 1.0}
