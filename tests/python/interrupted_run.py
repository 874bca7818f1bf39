"""Run by test_interrupt.py in a Python of its own, which the test interrupts with SIGINT.

argv: scenario, folder. A short run into the folder first (its figures tell how long a model takes to
build here), then a long one into the same folder, which the test interrupts while it simulates.
"""

import sys
import time

import ridersim

scenario, folder = sys.argv[1], sys.argv[2]
start = time.monotonic()
ridersim.run(scenario, set={"duration_s": 0.1}, outputs=folder)
print(f"ready {time.monotonic() - start}", flush=True)
try:
    ridersim.run(scenario, set={"duration_s": 600}, outputs=folder)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(42)
sys.exit(1)  # not interrupted
