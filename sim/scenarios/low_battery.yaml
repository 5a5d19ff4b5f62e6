# The servo net starts nearly empty (8 % charge): its voltage is low and sags with the load,
# for the lower brain's low-battery handling.
name: low_battery
duration_s: 10
seed: 6
terrain: {type: flat}
controller: {type: stand}
sensors:
  battery: {net2_charge: 0.08, net1_charge: 0.5}
