# expect: status=2 key=subject.mass_kg message=BMI of 89.8
name: broken
duration_s: 2
subject: {height_m: 1.6, mass_kg: 230, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}
