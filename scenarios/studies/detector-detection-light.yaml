# The panic crouches of detector-detection.yaml for light riders, the ones the paper's absolute
# 150 N threshold misses (scenarios/studies/README.md, "Does the 150 N detector catch every rider's panic crouch?"):
# 42-54 kg at 1.55 and 1.65 m, women, every detector recording.
#
#   ridersim sweep scenarios/studies/detector-detection-light.yaml --jobs 1
name: detector-detection-light
description: "Four panic crouches at 1.5 m/s for light riders (42-54 kg), every panic detector recording"
scenario: ../D-short-panic-crouch.yaml
set:
  subject.sex: female
grid:
  keys:
    subject.mass_kg: [42, 46, 50, 54]
    subject.height_m: [1.55, 1.65]
    driver.motion: [../motions/panic-crouch-at-3s-20deg-0.4s.yaml, ../motions/panic-crouch-at-3s-25deg-0.4s.yaml,
                    ../motions/panic-crouch-at-3s-25deg-0.3s.yaml, ../motions/panic-crouch-at-3s-30deg-0.5s.yaml]
