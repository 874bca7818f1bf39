# expect: status=2 key=simulation.fall_roll_deg message=expected a number in [5, 89]
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}
simulation: {fall_roll_deg: 90}
