# How much a push's answers depend on the rider's passive joints, which are not measured for a real
# rider: scenario I's 100 N, 0.2 s push at standstill with the passive joints' damping and stiffness
# each halved and doubled (bodies/driver-joints.yaml, driver.damping_scale / stiffness_scale). The
# safety detector is off so that the rider-vehicle response itself shows (with it on, a growing sway
# fires the platform-force detector). Columns disturbance_*: the peak pitch change, the travel, the
# peak speed change and the settling time (src/model/README.md, "Disturbances").
#
#   ridersim sweep scenarios/studies/push-sensitivity.yaml --jobs 2
name: push-sensitivity
description: Scenario I's push at standstill with the rider's passive damping and stiffness halved and doubled
scenario: ../I-push-standstill.yaml
set:
  duration_s: 9
  safety.enabled: false
grid:
  keys:
    driver.damping_scale: [0.5, 1, 2]
    driver.stiffness_scale: [0.5, 1, 2]
