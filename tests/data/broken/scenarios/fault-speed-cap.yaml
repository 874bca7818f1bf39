# expect: status=2 key=safety.fault.action message=a fault stops the vehicle
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
safety: {fault: {time_s: 1, action: speed_cap}}
