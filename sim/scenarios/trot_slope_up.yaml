# Trot at 80 mm/s up a 10 deg slope (rising along +x) with the default 3 cm steps and the ZMP
# controller told the direction of gravity (a 2 s low-pass of the accelerometer, off by default:
# it costs push robustness); without it the robot barely climbs (docs/gait.md).
name: trot_slope_up
duration_s: 60
seed: 1
terrain: {type: slope, slope_deg: 10}
physics: {stepper: exact, friction: 0.8}
controller:
  type: firmware
  params: {gravity_filter_s: 2.0}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.08}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
