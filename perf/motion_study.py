#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Particle motion against step size (issue: MLS and ALE): Taylor-Green with Lagrangian, ALE and
fixed particles at a list of CFL numbers, at Re 100 (the issue's case: unit box, U = 1, t = 2)
and Re 1000 (the deck's box, t = 10), one rank, shifting 0.05 (the deck's default) unless
--shifting. Writes motion_study.csv and motion_study.png (relative RMS velocity error against CFL,
one panel per case) into --out and prints each run's error, its ratio to the same motion's error
at the smallest CFL, and failures with their step and cause. Uses Debian's python3.

  perf/motion_study.py [--isph build/drivers/isph] [--out perf/results] [--resolution 64]
                       [--cfl 0.25,1,2] [--motions lagrangian,ale,fixed] [--shifting 0.05]
                       [--cases re100,re1000]
"""
import argparse, os, sys
from runs import run_deck, write_csv

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--resolution", type=int, default=64)
ap.add_argument("--cfl", default="0.25,1,2")
ap.add_argument("--motions", default="lagrangian,ale,fixed")
ap.add_argument("--shifting", type=float, default=0.05)
ap.add_argument("--cases", default="re100,re1000")
args = ap.parse_args()
deck = os.path.join(root, "drivers/scenes/taylor_green_2d.yaml")
env = dict(os.environ, OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")
cases = {"re100": ["domain.length=1", "fluid.viscosity=0.01", "time.end=2"], "re1000": ["fluid.viscosity=0.001", "time.end=10"]}

rows = []
for case in args.cases.split(","):
    for motion in args.motions.split(","):
        first = None
        for cfl in [float(c) for c in args.cfl.split(",")]:
            sets = cases[case] + [f"resolution={args.resolution}", f"time.cfl={cfl}", f"particles.move={motion}", f"shifting.coefficient={args.shifting}",
                                  "progress.every=0"]
            code, rep, stderr = run_deck(args.isph, deck, sets, env)
            failure = (rep or {}).get("failure", "") if code else ""
            error = rep["error"]["velocity_rms_relative"] if rep and not code else float("nan")
            first = error if first is None else first
            rows.append(dict(case=case, motion=motion, cfl=cfl, resolution=args.resolution, error=error, steps=(rep or {}).get("steps", 0),
                             rebuilds=(rep or {}).get("neighbors", {}).get("rebuilds", 0), loop_s=(rep or {}).get("time", {}).get("step_loop_s", 0.0),
                             failure=failure or (stderr.strip()[-200:] if code and not rep else "")))
            note = f"failed: {rows[-1]['failure']}" if code else f"{error / first:.2f}x the first CFL's"
            print(f"{case:7s} {motion:10s} cfl {cfl:5.2f}: error {error:.3e}  {rows[-1]['loop_s']:7.2f} s  {note}", flush=True)

os.makedirs(args.out, exist_ok=True)
write_csv(os.path.join(args.out, "motion_study.csv"), rows)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("matplotlib missing: CSV written, no PNG")
names = args.cases.split(",")
fig, axes = plt.subplots(1, len(names), figsize=(5.5 * len(names), 4.2), squeeze=False)
for ax, case in zip(axes[0], names):
    for motion in args.motions.split(","):
        pts = [(r["cfl"], r["error"]) for r in rows if r["case"] == case and r["motion"] == motion and r["error"] == r["error"]]
        if pts:
            ax.loglog(*zip(*pts), "o-", label=motion)
    ax.set_title(f"Taylor-Green {case}, {args.resolution}^2, shifting {args.shifting}")
    ax.set_xlabel("CFL")
    ax.set_ylabel("relative RMS velocity error")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(args.out, "motion_study.png"), dpi=110)
print(f"wrote {os.path.join(args.out, 'motion_study.csv')} and motion_study.png")
