# Trot at 80 mm/s over the seeded rough heightfield (1 cm, flat disc of 5 cm at the start).
name: trot_rough
duration_s: 60
seed: 3
terrain:
  type: heightfield
  field_size_m: 12.0
  field_resolution_m: 0.05
  field_amplitude_m: 0.01
  field_flat_radius_m: 0.05
physics: {stepper: exact, friction: 0.9}
controller: {type: firmware}
commands:
  - {time_s: 0, gait: trot, speed_mps: 0.08}
sensors: {imu: {enabled: true}, battery: {net2_charge: 1.0}}
