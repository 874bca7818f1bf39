# expect: status=2 key=safety.fault.time_s message=expected a number in [0, 2], found 3
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
safety: {fault: {time_s: 3}}
