# expect: status=2 key=duration_s errors=6 message=missing required key
# yaml-cpp 0.7 accepts a double quote left open up to a final newline: the rest of the file becomes
# the name (too long for a folder name: one more error), and the keys after it are reported missing.
name: "broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}
