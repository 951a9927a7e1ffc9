#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Stability map: velocity error (RMS, over the initial amplitude) against dt / dt_explicit (dt_explicit = 0.125 h^2 / nu) for the
implicit viscous treatment (Crank-Nicolson theta = 1/2, backward Euler theta = 1) and the explicit
one (theta = 0), on a low-Re Taylor-Green vortex. Runs that isph stops (blow-up detected) are
plotted as unstable. Writes stability_map.csv and stability_map.png into --out.

  perf/stability_map.py [--resolution 32] [--ratios 0.25,0.5,...] [--out perf/results]
"""
import argparse, csv, math, os, subprocess, tempfile
import yaml

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--resolution", type=int, default=32)
ap.add_argument("--ratios", default="0.25,0.5,1,2,4,8,16,32,64,128,256")
ap.add_argument("--end", type=float, default=4.0, help="final time (nu = 1, U = 0.01)")
ap.add_argument("--perturbation", type=float, default=0.1, help="initial lattice perturbation (seeds the high wavenumbers)")
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
args = ap.parse_args()
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
h = 1.5 * 2 * math.pi / args.resolution
dt_explicit = 0.125 * h * h  # nu = 1
rows = []
for theta in (0.0, 0.5, 1.0):
    for ratio in [float(r) for r in args.ratios.split(",")]:
        dt = ratio * dt_explicit
        end = max(args.end, 2 * dt)
        with tempfile.TemporaryDirectory() as out:
            p = subprocess.run([args.isph, os.path.join(root, "drivers/scenes/taylor_green_2d.yaml"), "--output", out, "--set", f"resolution={args.resolution}",
                                "--set", "flow.amplitude=0.01", "--set", "fluid.viscosity=1.0", "--set", f"perturbation={args.perturbation}", "--set", f"time.theta={theta}", "--set", f"time.dt={dt!r}",
                                "--set", f"time.end={end!r}", "--set", "progress.every=0"], capture_output=True, text=True, env=env)
            rep = yaml.safe_load(open(os.path.join(out, "report.yaml")))["isph"] if os.path.exists(os.path.join(out, "report.yaml")) else None
        stable = rep is not None and rep["valid"]
        err = rep["error"]["velocity_rms"] / 0.01 if stable else float("nan")  # RMS error over the initial amplitude U
        rows.append({"theta": theta, "dt_over_explicit": ratio, "dt": dt, "stable": stable, "velocity_rms_over_U": err,
                     "failure": (rep or {}).get("failure", "" if stable else p.stderr.strip()[-120:])})
        print(f"theta {theta:3.1f}  dt/dt_explicit {ratio:7.2f}  {'error %.3e' % err if stable else 'UNSTABLE: ' + rows[-1]['failure']}", flush=True)
os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "stability_map.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, a = plt.subplots(figsize=(7, 4.5))
for theta, label, m in ((0.0, "explicit (theta = 0)", "x-"), (0.5, "Crank-Nicolson (theta = 1/2)", "o-"), (1.0, "backward Euler (theta = 1)", "s-")):
    pts = [r for r in rows if r["theta"] == theta]
    ok = [r for r in pts if r["stable"]]
    a.loglog([r["dt_over_explicit"] for r in ok], [r["velocity_rms_over_U"] for r in ok], m, label=label)
    bad = [r for r in pts if not r["stable"]]
    if bad:
        a.scatter([r["dt_over_explicit"] for r in bad], [1.0] * len(bad), marker="v", s=60, label=f"{label}: stopped (unstable)")
a.axvline(1.0, color="gray", lw=0.8, ls=":")
a.set(xlabel="dt / (0.125 h^2 / nu)", ylabel=f"RMS velocity error / U at t = {args.end}", title=f"stability map, Taylor-Green Re = 0.01, {args.resolution}^2")
a.grid(True, which="both", alpha=0.3)
a.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "stability_map.png"), dpi=120)
print(f"wrote {args.out}/stability_map.csv and stability_map.png")
