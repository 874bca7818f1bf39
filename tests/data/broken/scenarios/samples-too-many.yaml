# expect: status=2 key=outputs.rate_Hz message=samples; at most 1e+06
name: broken
duration_s: 3600
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {rate_Hz: 1000}
