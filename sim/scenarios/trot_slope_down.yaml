# Trot at 80 mm/s down a 10 deg slope (facing -x, the way down).
name: trot_slope_down
duration_s: 60
seed: 1
start_yaw_deg: 180
terrain: {type: slope, slope_deg: 10}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.08}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
