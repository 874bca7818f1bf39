# expect: status=2 key=outputs.snapshots.every_s message=expected 0 (none) or a number in [0.01, 3600]
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {snapshots: {every_s: 1.0e-6}}
