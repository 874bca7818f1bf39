# expect: status=2 key=outputs.snapshots.times_s message=would both be written as
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {snapshots: {times_s: [0.5, 1.001, 1.004]}}
