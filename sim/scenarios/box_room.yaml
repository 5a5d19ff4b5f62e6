# Box obstacles around the robot, PLDS on the head (stereo configuration, thesis 2.2.1).
name: box_room
duration_s: 10
seed: 5
terrain: {type: flat}
obstacles:
  - {size_m: [0.1, 2.0, 0.3], position_m: [1.0, 0, 0.15]}
  - {size_m: [2.0, 0.1, 0.3], position_m: [0, 0.8, 0.15]}
  - {size_m: [0.2, 0.2, 0.2], position_m: [-0.5, -0.5, 0.1], yaw_deg: 30}
controller: {type: stand}
sensors:
  lidars:
    - {model: plds, noise_std_m: 0.01, dropout: 0.02}
