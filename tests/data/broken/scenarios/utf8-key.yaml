# expect: status=2 key=outputs.pl\xFCts errors=2 message=the key is not valid UTF-8
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {plüts: false}
