# The speed limiter (src/control/speed_limiter.h): a rider leans forward and keeps leaning,
# asking the driver-assigned set-point for more and more speed (up to its 3 m/s limit, as in
# scenario C). Near 1.5 m/s the controller tilts the platform back instead of capping the set-point:
# from 0.2 m/s below the limit the pitch it holds the chassis at moves back by 20° per m/s (plus an
# integral over the limit; at most 8°, at 10°/s), and the set-point reads the rider's lean from that
# attitude, so the same lean asks for less. What happens (src/control/README.md, "Speed limiter (tilt-back)"): the
# tilt begins at 5.8 s, the speed peaks at 1.545 m/s (3 % over) and settles at 1.483 m/s with the
# platform's reference 3.7° back, the rider still leaning; without tilt-back the lean takes the
# vehicle to 3 m/s.
name: tilt-back-speed-limit
description: A rider leaning forward is held near a 1.5 m/s limit by tilt-back, not by capping the set-point
duration_s: 16

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/lean-forward-hold.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  driver_lean:                       # as scenario C (see there why the gain is negative)
    gain_m_per_s2_per_deg: -0.25
    dead_band_deg: 0.3
    max_speed_m_per_s: 3.0
    max_reverse_speed_m_per_s: 0.5
    max_acceleration_m_per_s2: 1.0

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  detectors: [relative]
  tilt_back:
    enabled: true
    speed_limit_m_per_s: 1.5
    gain_deg_per_m_per_s: 20         # tilt per m/s over the limit
    integral_time_s: 2               # and per m of distance ridden over it, / 2 s
    onset_below_limit_m_per_s: 0.2   # the tilt begins at 1.3 m/s
    max_tilt_deg: 8
    rate_deg_per_s: 10

outputs:
  rate_Hz: 200
  snapshots: {times_s: [4.0, 10.0], views: [side]}
