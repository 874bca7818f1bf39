# expect: status=2 key=vehicle.file message=is a device
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: /dev/zero}
setpoint:
  speed:
    - hold: {duration_s: 1}
