#!/usr/bin/env python3
"""The eKFV obstacles (Annex 2.3/2.4) with the product controller: one run per ground file, rider
mass and speed, and the pass/fail figures the product-controller table of src/control/README.md gives.

    python3 tests/control/obstacle_track.py RIDERSIM OUTDIR [--mode product] [--masses 70,100]
        [--speeds 1.7,2.2,2.8] [--grounds kerb-3cm-90deg,...] [--set key=value ...]

Each run is scenarios/G-kerb-3cm.yaml on bodies/grounds/homologation-<ground>.yaml with the speed
profile hold 0.5 s, ramp at 1 m/s² to the speed. From timeseries.csv, per wheel: in flight while its
tyre load is below 1 N; "slip" is the largest |wheel slip| while loaded, "landing" the largest from
0.1 s to 1 s after a landing. A run passes with status complete, no pitch-limit shutdown, slip below
0.5 m/s and landing below 0.3 m/s. Standard library only (the machine has no numpy).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GROUNDS = ["kerb-3cm-90deg", "kerb-3cm-45deg", "pothole-5cm", "step-2cm-down", "step-2cm-up",
           "one-side-drop-10cm"]
FLIGHT_LOAD_N = 1.0
LANDING_SETTLE_S, LANDING_WINDOW_S = 0.1, 1.0
SLIP_LIMIT, LANDING_SLIP_LIMIT = 0.5, 0.3


def slip_figures(timeseries):
    """(largest loaded slip, largest slip 0.1-1 s after a landing, flight time) over both wheels."""
    with open(timeseries) as f:
        rows = list(csv.DictReader(f))
    slip = landing = flight = 0.0
    for side in ("left", "right"):
        landed_at, airborne = [], False
        for i, r in enumerate(rows):
            load, s, t = float(r[f"tire_load_{side}_N"]), abs(float(r[f"wheel_slip_{side}_m_s"])), float(r["time_s"])
            if load < FLIGHT_LOAD_N:
                airborne = True
                if i > 0:
                    flight += t - float(rows[i - 1]["time_s"])
                continue
            if airborne:
                landed_at.append(t)
                airborne = False
            slip = max(slip, s)
            if any(LANDING_SETTLE_S <= t - t0 <= LANDING_WINDOW_S for t0 in landed_at):
                landing = max(landing, s)
    return slip, landing, flight


def run(args, ground, mass, speed):
    out = os.path.join(args.outdir, f"{ground}-{mass:g}kg-{speed:g}")
    cmd = [args.ridersim, "run", os.path.join(ROOT, "scenarios/G-kerb-3cm.yaml"), "--out", out,
           "--set", f"ground=../bodies/grounds/homologation-{ground}.yaml",
           "--set", f"subject.mass_kg={mass:g}", "--set", f"controller.mode={args.mode}",
           "--set", f"setpoint.speed=[{{hold: {{duration_s: 0.5}}}}, {{ramp: {{to_m_per_s: {speed:g}, "
                    f"rate_m_per_s2: 1.0}}}}]",
           "--set", "outputs.snapshots={times_s: [], views: [side]}", "--set", "outputs.plots=false"]
    for s in args.set or []:
        cmd += ["--set", s]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    events = open(os.path.join(out, "events.csv")).read()
    slip, landing, flight = slip_figures(os.path.join(out, "timeseries.csv"))
    shutdown = "pitch_limit_shutdown" in events
    trigger = next((e for e in ("safety_trigger_platform_force_relative", "safety_trigger_platform_force",
                                "safety_trigger_platform_force_rate", "safety_trigger_pitch") if e in events), "")
    ok = summary["status"] == "complete" and not shutdown and slip < SLIP_LIMIT and landing < LANDING_SLIP_LIMIT
    peak_pitch = summary.get("peaks", {}).get("max_abs_pitch_deg", float("nan"))
    return ok, summary["status"], shutdown, trigger, slip, landing, flight, peak_pitch


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("ridersim")
    p.add_argument("outdir")
    p.add_argument("--mode", default="product")
    p.add_argument("--masses", default="70,100")
    p.add_argument("--speeds", default="1.7,2.2,2.8")
    p.add_argument("--grounds", default=",".join(GROUNDS))
    p.add_argument("--set", action="append")
    args = p.parse_args()
    print("| ground | rider | speed | result | status | trigger | slip | landing | flight s | peak pitch |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    failures = 0
    for ground in args.grounds.split(","):
        for mass in map(float, args.masses.split(",")):
            for speed in map(float, args.speeds.split(",")):
                ok, status, shutdown, trigger, slip, landing, flight, pitch = run(args, ground, mass, speed)
                failures += not ok
                print(f"| {ground} | {mass:g} kg | {speed:g} | {'pass' if ok else 'FAIL'} | {status}"
                      f"{' shutdown' if shutdown else ''} | {trigger.replace('safety_trigger_', '')} | {slip:.2f} | "
                      f"{landing:.2f} | {flight:.3f} | {pitch:.1f} |", flush=True)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
