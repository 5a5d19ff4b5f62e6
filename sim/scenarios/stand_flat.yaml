# The default scenario: sit, stand up through the IK, hold for a minute on flat ground.
name: stand_flat
duration_s: 60
seed: 1
terrain:
  type: flat
physics:
  stepper: exact        # dWorldStep: QuickStep creeps on slopes (docs/simulator.md)
  friction: 0.8
controller:
  type: stand
  sit_s: 0.5
  rise_s: 2.0
commands:
  - {time_s: 0, gait: walk, speed_mps: 0.0, turn_radps: 0.0}
sensors:
  imu: {enabled: true}
  lidars:
    - {model: urg04lx, noise_std_m: 0.01, dropout: 0.01}
  battery: {net2_charge: 1.0}
