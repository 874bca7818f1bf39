# expect: status=2 key=description message=not valid UTF-8 text (byte 0xED
name: broken
description: "a surrogate í € half"
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
