# Walk -> trot -> walk while moving: the phases blend without stopping.
name: gait_switch
duration_s: 60
seed: 1
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: walk, speed_mps: 0.05}
  - {time_s: 20, gait: trot, speed_mps: 0.08}
  - {time_s: 40, gait: walk, speed_mps: 0.05}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
