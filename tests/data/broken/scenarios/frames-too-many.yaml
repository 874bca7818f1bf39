# expect: status=2 key=outputs.frames.every_ms message=at most 20000 are drawn
name: broken
duration_s: 3600
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {frames: {every_ms: 10}}
