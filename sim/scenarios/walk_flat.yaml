# The four-beat walk at 40 mm/s on flat ground.
name: walk_flat
duration_s: 60
seed: 1
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: walk, speed_mps: 0.04, turn_radps: 0.0}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
