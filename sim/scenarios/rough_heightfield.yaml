# Standing on seeded rough ground (1 cm bumps outside a flat disc at the start).
name: rough_heightfield
duration_s: 20
seed: 3
terrain:
  type: heightfield
  field_size_m: 4.0
  field_resolution_m: 0.05
  field_amplitude_m: 0.01
  field_flat_radius_m: 0.05
physics: {friction: 0.9}
controller: {type: stand}
