# A short navigation run for the multi-process test (upper_brain/tests/multiprocess_nav_test.sh):
# the red goal ball 0.8 m ahead, in the camera's view from the start (so frames are detected and
# correct the goal estimate), and two boxes in the URG's field (so the map and the planner have
# obstacles). A few simulated seconds: the motion brain stands up, the upper brain starts
# commanding at 3 s.
name: nav_short
duration_s: 5
seed: 3
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, script: "walk vx=0.0000 vy=0.0000 wz=0.0000 gait=trot"}
goal: {position_m: [0.8, 0.05]}
obstacles:
  - {size_m: [0.2, 0.2, 0.2], position_m: [0.5, 0.45, 0.1]}
  - {size_m: [0.25, 0.2, 0.2], position_m: [0.6, -0.45, 0.1], yaw_deg: 20}
sensors:
  imu: {enabled: true}
