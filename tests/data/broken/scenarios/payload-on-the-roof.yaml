# expect: status=2 key=disturbances[0].payload.attached_to message=expected chassis, handlebar or a segment of the driver
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: segmented, motion: ../../../../motions/still.yaml}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
disturbances:
  - payload: {mass_kg: 5, attached_to: roof, position_m: [0, 1.2, 0]}
