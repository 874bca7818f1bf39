# expect: status=2 key=knee_flexion_deg message=expected a number in [0, 150], found 200
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set driver.posture={file} --out {out}
ankle_dorsiflexion_deg: 15
knee_flexion_deg: 200
hip_flexion_deg: 30
lumbar_flexion_deg: 30
neck_flexion_deg: -20
head_flexion_deg: 0
elbow_direction: [-1, -1, 0]
