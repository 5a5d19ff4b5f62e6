# A walking turn: trot at 80 mm/s turning at 0.3 rad/s (a circle of 0.27 m radius).
name: walk_turn
duration_s: 60
seed: 1
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.08, turn_radps: 0.3}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
