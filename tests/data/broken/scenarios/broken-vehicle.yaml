# expect: status=2 in=zero-wheel-mass.yaml key=wheel.mass_kg message=expected a number in [0.1, 100], found 0
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../vehicles/zero-wheel-mass.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}
