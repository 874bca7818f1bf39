# expect: status=2 key=safety.torque_headroom.warning_percent_peak message=expected a number in [10, 100]
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
safety: {torque_headroom: {enabled: true, warning_percent_peak: 150}}
