# Standing, pushed: a 5 N sideways push for 0.1 s at 5 s, an impulse forward at 10 s.
name: stand_push
duration_s: 15
seed: 2
terrain: {type: flat}
physics: {friction: 0.8}
controller: {type: stand}
disturbances:
  - {time_s: 5.0, duration_s: 0.1, force_N: [0, 5, 0]}
  - {time_s: 10.0, impulse_Ns: [0.3, 0, 0], point_B_m: [0, 0, 0.05]}
