# Stair mapping while walking (issue 12): the motion brain trots toward three 2 cm steps (15 cm
# treads from 0.6 m: the ground before them is in view from the start) under the upper brain's
# commands, the goal ball on the top tread; the upper brain maps the steps from its URG while
# the robot walks (docs/upper_brain.md "Accuracy in SIL while walking").
name: stairs_walk
duration_s: 10
seed: 1
terrain:
  type: stairs
  distance_m: 0.6
  stairs_count: 3
  stairs_rise_m: 0.02
  stairs_run_m: 0.15
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
commands:
  - {time_s: 0, script: "walk vx=0.0000 vy=0.0000 wz=0.0000 gait=trot"}
goal: {position_m: [1.2, 0.0]}
sensors:
  imu: {enabled: true}
