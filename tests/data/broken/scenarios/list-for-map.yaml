# expect: status=2 key=subject message=expected a map, found a list
name: broken
duration_s: 2
subject: [1.75, 70, male, winter]
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}
