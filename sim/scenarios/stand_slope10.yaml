# Stand for a minute on a 10 degree slope (rising along +x), friction 0.8: the issue's second
# standing check. The trunk starts parallel to the slope.
name: stand_slope10
duration_s: 60
seed: 1
terrain:
  type: slope
  slope_deg: 10
physics:
  friction: 0.8
controller: {type: stand}
sensors:
  lidars:
    - {model: urg04lx}
