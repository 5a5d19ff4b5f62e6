# Navigation (issue 12): the upper brain walks the robot through a seeded random box world to the
# red goal ball 2.2 m ahead (docs/upper_brain.md "Navigation runs"). The seed picks the boxes; the
# generator keeps a walkable path for the robot's footprint. Runs with bluefoot_nav_sim
# (tools/bluefoot sim picks it for a scenario with a goal); it ends when the goal is reached.
name: nav_random
duration_s: 120
seed: 1
terrain: {type: flat}
physics: {stepper: exact, friction: 0.8}
controller: {type: firmware}
# The motion brain is put in the trot; the upper brain's OdroidToRm48 commands set its speed and
# turn rate while they are fresh.
commands:
  - {time_s: 0, script: "walk vx=0.0000 vy=0.0000 wz=0.0000 gait=trot"}
goal: {position_m: [2.2, 0.0]}
random_boxes:
  count: 5
  side_min_m: 0.15
  side_max_m: 0.40
  height_m: 0.20
  area_min_m: [0.45, -0.8]
  area_max_m: [1.85, 0.8]
  clearance_m: 0.30
sensors:
  imu: {enabled: true}
