# expect: status=2 key=outputs.snapshots.every_s message=at most 1000 are drawn
name: broken
duration_s: 100
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {snapshots: {every_s: 0.05, views: [side, front]}}
