# Trot at 80 mm/s up a 10 deg slope (rising along +x), with 6 cm steps: with the default 3 cm
# steps the hind feet land early and slide, and the robot slips back at 5 mm/s (docs/gait.md).
name: trot_slope_up
duration_s: 60
seed: 1
terrain: {type: slope, slope_deg: 10}
physics: {stepper: exact, friction: 0.8}
controller:
  type: firmware
  params: {foothold.step_height_min_m: 0.06, foothold.step_height_max_m: 0.08}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.08}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
