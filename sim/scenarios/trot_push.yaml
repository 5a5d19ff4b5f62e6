# A lateral push while trotting at 100 mm/s: 0.1 s of sideways force on the trunk at 30 s.
# 60 N for 0.1 s (6 N s) is the largest of 10-160 N it survives: 80 N tips it over (docs/gait.md).
name: trot_push
duration_s: 60
seed: 2
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.10}
disturbances:
  - {time_s: 30.0, duration_s: 0.1, force_N: [0, 60, 0]}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
