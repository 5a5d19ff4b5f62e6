# Stairs ahead of the robot (three 2 cm steps from 0.3 m), seen by the URG; the robot stands.
name: step_and_stairs
duration_s: 10
seed: 4
terrain:
  type: stairs
  distance_m: 0.3
  stairs_count: 3
  stairs_rise_m: 0.02
  stairs_run_m: 0.15
controller: {type: stand}
sensors:
  lidars:
    - {model: urg04lx, noise_std_m: 0.005}
