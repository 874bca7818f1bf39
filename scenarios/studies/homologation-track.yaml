# The eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, sections 2.3/2.4)
# for riders of 70-100 kg, and beyond, to find where it stops passing: each obstacle of
# scenarios/homologation/ (the one-sided drop read both ways, as a sharp-rimmed pit and as 10 % ramps)
# met at 1.7, 2.2 and 2.8 m/s (8 ± 2 km/h), the kerb from standstill touching
# it, the 3.5 m/s² braking from 2.8 m/s and the dismount at rest and at 1 m/s, each for a 1.75 m rider
# of 70, 85, 100, 115 and 130 kg, with the product controller. Each run is judged (summary.json
# `homologation`: no fall, no pitch-limit shutdown, wheel slip below 0.5 m/s on the ground and below
# 0.3 m/s from 0.1 s after a landing, no wheel spun while braking, the drive cut within 1 s of the last
# foot leaving, no motor saturated before rider_absent, the vehicle within 2 cm of its first rest); the
# report's table and pass_fail.csv give the verdict per case (rows) and rider mass (columns), a
# failure as the limits it missed. scenarios/homologation/README.md, "The type-approval track".
# The 2.8 m/s rows ramp at 1.5 m/s², the others at 1 m/s²: the product controller overshoots a ramp's
# end by about 0.35 m/s, and a 1 m/s² ramp to 2.8 m/s ends at x = 3.92 m, just before the elements
# at x = 4 m, which it met at 3.16 m/s (11.4 km/h, beyond the annex's 10). At 1.5 m/s² the ramp ends
# at x = 2.61 m and every row meets its element within 2 % of its speed
# (tests/sim/homologation_track_test.cpp).
#
#   ridersim sweep scenarios/studies/homologation-track.yaml --jobs 2
name: homologation-track
description: The eKFV type-approval track's elements at 1.7-2.8 m/s and from standstill, braking and dismount, for riders of 70-130 kg
cases:
  - name: kerb-3cm-90deg 1.7 m/s
    scenario: ../homologation/kerb-3cm-90deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: kerb-3cm-90deg 2.2 m/s
    scenario: ../homologation/kerb-3cm-90deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: kerb-3cm-90deg 2.8 m/s
    scenario: ../homologation/kerb-3cm-90deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: kerb-3cm-45deg 1.7 m/s
    scenario: ../homologation/kerb-3cm-45deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: kerb-3cm-45deg 2.2 m/s
    scenario: ../homologation/kerb-3cm-45deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: kerb-3cm-45deg 2.8 m/s
    scenario: ../homologation/kerb-3cm-45deg.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: pothole-5cm 1.7 m/s
    scenario: ../homologation/pothole-5cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: pothole-5cm 2.2 m/s
    scenario: ../homologation/pothole-5cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: pothole-5cm 2.8 m/s
    scenario: ../homologation/pothole-5cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: step-2cm-up 1.7 m/s
    scenario: ../homologation/step-2cm-up.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: step-2cm-up 2.2 m/s
    scenario: ../homologation/step-2cm-up.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: step-2cm-up 2.8 m/s
    scenario: ../homologation/step-2cm-up.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: step-2cm-down 1.7 m/s
    scenario: ../homologation/step-2cm-down.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: step-2cm-down 2.2 m/s
    scenario: ../homologation/step-2cm-down.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: step-2cm-down 2.8 m/s
    scenario: ../homologation/step-2cm-down.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: one-side-drop-10cm 1.7 m/s
    scenario: ../homologation/one-side-drop-10cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: one-side-drop-10cm 2.2 m/s
    scenario: ../homologation/one-side-drop-10cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: one-side-drop-10cm 2.8 m/s
    scenario: ../homologation/one-side-drop-10cm.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - name: one-side-drop-10cm ramped 1.7 m/s
    scenario: ../homologation/one-side-drop-10cm-ramped.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 1.7, rate_m_per_s2: 1.0}}]}
  - name: one-side-drop-10cm ramped 2.2 m/s
    scenario: ../homologation/one-side-drop-10cm-ramped.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]}
  - name: one-side-drop-10cm ramped 2.8 m/s
    scenario: ../homologation/one-side-drop-10cm-ramped.yaml
    set: {setpoint.speed: [{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.5}}]}
  - {name: kerb-3cm-standstill, scenario: ../homologation/kerb-3cm-standstill.yaml}
  - {name: braking-3.5mps2 from 2.8 m/s, scenario: ../homologation/braking-3.5mps2.yaml}
  - {name: dismount at rest, scenario: ../homologation/dismount.yaml}
  - {name: dismount at 1 m/s, scenario: ../homologation/dismount-1mps.yaml}
grid:
  keys:
    subject.mass_kg: [70, 85, 100, 115, 130]
