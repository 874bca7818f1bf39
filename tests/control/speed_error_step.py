#!/usr/bin/env python3
"""How far a step of the speed error leans the chassis under the designed gains: the hand model behind
controller.product.max_speed_error_m_per_s (src/control/README.md, "Saturating the speed error").

    python3 tests/control/speed_error_step.py SUMMARY_JSON [--steps 0.25,0.5,1.0]

SUMMARY_JSON is a run's summary.json (its planar_model and gains.used: the rider as one rigid body on
the chassis, as the controller is designed); the motors' peak torque, the rotor's inertia and the gear
come from bodies/vehicle.yaml. The nonlinear planar model (wheel angle phi, pitch theta; the rotor
turning at N·(phi' - theta') relative to the chassis) starts upright at rest under the sampled-and-held
law C = -G·(z - z_ref) (1 kHz), its reference speed stepped to the given value at t = 0 and its
position reference the integral of it; C within both motors' peak torque through the gear. Integrated
with RK4 at 0.1 ms for 4 s. Prints the largest |pitch| per step; "falls" past 60°. Standard library only.
"""
import argparse
import json
import math
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def vehicle_number(key):
    """A scalar of bodies/vehicle.yaml by its key (the first occurrence)."""
    with open(os.path.join(ROOT, "bodies", "vehicle.yaml")) as f:
        match = re.search(r"^\s*" + key + r":\s*([-+0-9.eE]+)", f.read(), re.MULTILINE)
    return float(match.group(1))


def peak_pitch(p, step, dt=1e-4, period=1e-3, duration=4.0):
    M, m, R, l, J, Jw, Jrot, G, Cmax, g = (p[k] for k in ("M", "m", "R", "l", "J", "Jw", "Jrot", "G", "Cmax", "g"))

    def rate(s, C):
        th, phi, dth, dphi = s
        a11, a12 = (M + 2 * m) * R * R + 2 * Jw + Jrot, M * R * l * math.cos(th) - Jrot
        a22 = J + M * l * l + Jrot
        b1 = C + M * R * l * math.sin(th) * dth * dth
        b2 = -C + M * g * l * math.sin(th)
        det = a11 * a22 - a12 * a12
        return [dth, dphi, (a11 * b2 - a12 * b1) / det, (b1 * a22 - a12 * b2) / det]

    s, t, peak, C = [0.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0
    per_sample = round(period / dt)
    for k in range(round(duration / dt)):
        if k % per_sample == 0:  # the controller's sample, held
            ref = [0.0, step * t / R, 0.0, step / R]
            C = max(-Cmax, min(Cmax, -sum(G[i] * (s[i] - ref[i]) for i in range(4))))
        k1 = rate(s, C)
        k2 = rate([s[i] + dt / 2 * k1[i] for i in range(4)], C)
        k3 = rate([s[i] + dt / 2 * k2[i] for i in range(4)], C)
        k4 = rate([s[i] + dt * k3[i] for i in range(4)], C)
        s = [s[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(4)]
        t += dt
        peak = max(peak, abs(s[0]))
        if peak > math.radians(60):
            return None
    return peak


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("summary")
    parser.add_argument("--steps", default="0.25,0.5,1.0", help="speed-error steps [m/s]")
    args = parser.parse_args()
    with open(args.summary) as f:
        summary = json.load(f)
    planar = summary["planar_model"]
    N = vehicle_number("gearbox_ratio") * vehicle_number("belt_ratio")
    p = {"M": planar["M_kg"], "m": planar["m_kg"], "R": planar["R_m"], "l": planar["l_m"], "J": planar["J_kgm2"],
         "Jw": planar["J_r_kgm2"], "Jrot": N * N * vehicle_number("rotor_inertia_kgm2"), "G": summary["gains"]["used"],
         "Cmax": 2 * N * vehicle_number("peak_torque_Nm"), "g": vehicle_number("gravity_m_per_s2")}
    for step in (float(x) for x in args.steps.split(",")):
        peak = peak_pitch(p, step)
        print(f"speed-error step {step:.2f} m/s: " + ("falls" if peak is None else f"peak pitch {math.degrees(peak):.1f}°"))


if __name__ == "__main__":
    main()
