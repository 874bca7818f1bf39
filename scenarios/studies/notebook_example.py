"""The paper's 150 N platform-force detector against rider mass, for N riders of the US adult
population: scenario D's panic crouch, as detector-population.yaml, from Python (src/python/README.md).

    /usr/bin/python3 scenarios/studies/notebook_example.py [N [PLOT]]   # 200 riders, detector-vs-mass.png

About 4 s of one core per rider, on every core. Each point is a rider: the peak rise of the platform
force above standing during the run, against body mass; the line is the threshold the detector used.
"""
import sys

import matplotlib
matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import ridersim

n = int(sys.argv[1]) if len(sys.argv) > 1 else 200
plot = sys.argv[2] if len(sys.argv) > 2 else "detector-vs-mass.png"
threshold_N = 150  # the paper's absolute detector, set on every run
riders = ridersim.sweep(ridersim.data_path("scenarios/D-panic-crouch-safety.yaml"), name="notebook-example",
                        set={"safety.force_rise_threshold_N": threshold_N},
                        population={"model": ridersim.data_path("bodies/population/us-adults-nhanes.yaml"),
                                    "sexes": ["female", "male"], "count_per_sex": n // 2, "seed": 2026})
for outcome, group in riders.groupby("outcome"):
    plt.scatter(group["subject.mass_kg"], group["peak_platform_force_rise_N"], s=12, label=f"{outcome} ({len(group)})")
plt.axhline(threshold_N, color="k", linestyle="--", label=f"threshold {threshold_N} N")
plt.xlabel("rider mass [kg]"), plt.ylabel("peak platform force rise [N]"), plt.legend()
plt.title(f"Scenario D's panic crouch, {len(riders)} riders"), plt.savefig(plot, dpi=120)
print(f"{plot}: {(riders['outcome'] == 'triggered').sum()} of {len(riders)} crouches caught")
