#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Refinement study: error against run time and against resolution, with observed orders.

Runs the isph driver on the periodic decks (Taylor-Green 2D, ABC 3D) and the walled validation
decks at lists of resolutions and writes refinement.csv and refinement.png (matplotlib) into
--out. Each scene's error is the one its report defines: the relative RMS velocity error at
t_end (periodic, slip channel), its worst value over the sampled times t_end/2^k (Poiseuille,
Couette, duct start-up), the largest deviation from Ghia et al. (cavity), the relative
drag error against Sangani & Acrivos (cylinder array). Uses Debian's python3 (/usr/bin/python3).

  perf/refinement_study.py [--isph build/drivers/isph] [--np 1] [--out perf/results]
                           [--tg 32,64,128,256] [--abc 16,24,32,48] [--poiseuille 20,40,80]
                           [--couette 20,40,80] [--slip 20,40,80] [--cavity 32,64,128]
                           [--cylinders 20,40,80] [--duct 8,12,16] [--set key=value ...]
A list '' skips that scene.
"""
import argparse, csv, math, os, subprocess, sys, tempfile
import yaml
from runs import write_csv

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--tg", default="32,64,128,256", help="Taylor-Green resolutions ('' to skip)")
ap.add_argument("--abc", default="16,24,32,48", help="ABC resolutions ('' to skip)")
ap.add_argument("--poiseuille", default="20,40,80")
ap.add_argument("--couette", default="20,40,80")
ap.add_argument("--slip", default="20,40,80")
ap.add_argument("--cavity", default="", help="lid-driven cavity resolutions (e.g. 32,64,128: minutes each)")
ap.add_argument("--cylinders", default="20,40,80")
ap.add_argument("--duct", default="8,12,16")
ap.add_argument("--set", action="append", default=[], help="extra --set for every run")
args = ap.parse_args()

env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")
scenes = [("taylor_green_2d", args.tg), ("abc_3d", args.abc), ("poiseuille_2d", args.poiseuille), ("couette_2d", args.couette),
          ("slip_channel_2d", args.slip), ("cavity_2d", args.cavity), ("cylinder_array_2d", args.cylinders), ("duct_3d", args.duct)]
extra = {"duct_3d": ["duct.length=1.0"]}  # 8 spacings along the periodic direction at 8 across


def error_of(scene, e):
    """The scene's figure of error (see the docstring)."""
    if scene == "cavity_2d":
        return e["ghia"]["max_abs_deviation"]
    if scene == "cylinder_array_2d":
        return abs(e["drag"]["relative_error"])
    return e.get("history_max_velocity_rms_relative", e["velocity_rms_relative"])  # transient references: the worst sampled time


ylabels = {"cavity_2d": "max |u - u_Ghia| / U", "cylinder_array_2d": "|drag error| / drag"}
rows = []
for scene, res in scenes:
    for r in [int(x) for x in res.split(",") if x]:
        with tempfile.TemporaryDirectory() as out:
            cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(args.np), args.isph,
                   os.path.join(root, "drivers/scenes", scene + ".yaml"), "--output", out, "--set", f"resolution={r}", "--set", "progress.every=0"]
            for s in args.set + extra.get(scene, []):
                cmd += ["--set", s]
            p = subprocess.run(cmd, capture_output=True, text=True, env=env)
            if p.returncode != 0 or not os.path.exists(os.path.join(out, "report.yaml")):
                sys.exit(f"{scene} resolution {r} failed:\n{p.stderr[-2000:]}")
            rep = yaml.safe_load(open(os.path.join(out, "report.yaml")))["isph"]
        row = {"scene": scene, "resolution": r, "particles": rep["particles"], "ranks": rep["ranks"], "steps": rep["steps"], "dt": rep["dt"],
               "error": error_of(scene, rep["error"]), "pressure_rms": rep["error"]["pressure_rms"],
               "total_s": rep["time"]["total_s"], "step_loop_s": rep["time"]["step_loop_s"],
               "poisson_iterations_mean": rep["solver"]["poisson"]["iterations"]["mean"], "valid": rep["valid"]}
        rows.append(row)
        print(f"{scene:18s} {r:4d}  error {row['error']:.4e}  {row['total_s']:8.2f} s  {row['steps']} steps", flush=True)

os.makedirs(args.out, exist_ok=True)
write_csv(os.path.join(args.out, "refinement.csv"), rows)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
for scene, _ in scenes:
    pts = [r for r in rows if r["scene"] == scene]
    if len(pts) < 2:
        continue
    res = [r["resolution"] for r in pts]
    err = [r["error"] for r in pts]
    t = [r["total_s"] for r in pts]
    orders = [math.log(err[k] / err[k + 1]) / math.log(res[k + 1] / res[k]) for k in range(len(pts) - 1)]
    label = f"{scene}: orders " + ", ".join(f"{o:.2f}" for o in orders)
    a1.loglog(t, err, "o-", label=label)
    a2.loglog(res, err, "o-", label=label)
    for x, y, r in zip(t, err, res):
        a1.annotate(str(r), (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
for a, xl in ((a1, "wall time per run [s]"), (a2, "resolution (particles per side)")):
    a.set_xlabel(xl)
    a.set_ylabel("error (relative RMS velocity; " + "; ".join(f"{k}: {v}" for k, v in ylabels.items()) + ")", fontsize=7)
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=8)
a1.set_title("error against run time")
a2.set_title("error against resolution")
fig.suptitle(f"isph refinement study ({args.np} rank(s))")
fig.tight_layout()
fig.savefig(os.path.join(args.out, "refinement.png"), dpi=120)
print(f"wrote {args.out}/refinement.csv and refinement.png")
