# expect: status=2 key=controller.sensors.encoder_counts_per_rev message=expected a number in [0, 1e+07], found 4294967297
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
controller: {sensors: {encoder_counts_per_rev: 4294967297}}
