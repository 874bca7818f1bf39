# expect: status=2 in=--set key=safety.tilt_back.max_tilt_deg message=reaches the safety pitch limit
# command: run {data}/scenarios/tilt-back-speed-limit.yaml --set safety.tilt_back.max_tilt_deg=12 --set safety.pitch_limit_deg=10 --out {out}
