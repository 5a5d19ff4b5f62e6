# Turning on the spot at 0.3 rad/s with the trot (motion brain in SIL).
name: turn_spot
duration_s: 60
seed: 1
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.0, turn_radps: 0.3}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
