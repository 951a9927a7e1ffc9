#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Cost against error of the operators (issue: MLS operators): the 2D Taylor-Green deck with the
corrected SPH operators and with MLS of order 2, 3 and 4, at a list of resolutions and one small
time step for all (default dt = 0.002 to t = 0.5: the time error stays below the spatial one, so
the orders show), one rank. Writes mls_study.csv and mls_study.png (relative RMS velocity error
against wall time and against resolution) into --out, and prints for each operator its error at
each resolution, its observed orders and the time it needs to reach the errors the others reach
(log-log interpolation along its own curve). Uses Debian's python3 (/usr/bin/python3).

  perf/mls_study.py [--isph build/drivers/isph] [--out perf/results] [--resolutions 24,32,48,64,96]
                    [--operators sph_corrected,mls2,mls3,mls4] [--dt 0.002] [--set key=value ...]
"""
import argparse, csv, math, os, sys
from runs import run_deck

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--resolutions", default="24,32,48,64,96")
ap.add_argument("--operators", default="sph_corrected,mls2,mls3,mls4")
ap.add_argument("--dt", type=float, default=0.002)
ap.add_argument("--set", action="append", default=[], help="extra --set for every run")
args = ap.parse_args()
deck = os.path.join(root, "drivers/scenes/taylor_green_2d.yaml")
env = dict(os.environ, OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")


def keys(op):
    return ["discretization.operators=sph_corrected"] if op == "sph_corrected" else ["discretization.operators=mls", f"discretization.order={op[3:]}"]


rows = []
for op in args.operators.split(","):
    for r in [int(x) for x in args.resolutions.split(",")]:
        sets = [f"resolution={r}", f"time.dt={args.dt}", "progress.every=0"] + keys(op) + args.set
        code, rep, stderr = run_deck(args.isph, deck, sets, env)
        if code != 0 or not rep:
            print(f"{op} {r}: failed (exit {code}) {stderr.strip()[-300:]}", file=sys.stderr)
            continue
        row = dict(operators=op, resolution=r, particles=rep["particles"], steps=rep["steps"], error=rep["error"]["velocity_rms_relative"],
                   wall_s=rep["time"]["total_s"], loop_s=rep["time"]["step_loop_s"], poisson_iterations=rep["solver"]["poisson"]["iterations"]["mean"],
                   helmholtz_iterations=rep["solver"]["helmholtz"]["iterations"]["mean"], bytes_per_particle=rep["memory"]["bytes_per_particle_marginal"])
        rows.append(row)
        print(f"{op:14s} {r:4d}^2  error {row['error']:.3e}  {row['loop_s']:7.2f} s  Poisson its {row['poisson_iterations']:.1f}  "
              f"{row['bytes_per_particle']:.0f} B/p", flush=True)

os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "mls_study.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)

by = {}
for row in rows:
    by.setdefault(row["operators"], []).append(row)


def time_to(op, e):
    """Step-loop seconds op needs for error e, interpolated log-log along its curve (None outside it)."""
    c = sorted(by[op], key=lambda x: -x["error"])
    for a, b in zip(c, c[1:]):
        if b["error"] <= e <= a["error"]:
            t = math.log(e / a["error"]) / math.log(b["error"] / a["error"])
            return math.exp(math.log(a["loop_s"]) + t * (math.log(b["loop_s"]) - math.log(a["loop_s"])))
    return None


print("\nobserved orders (resolution pairs):")
for op, c in by.items():
    c.sort(key=lambda x: x["resolution"])
    o = [math.log(a["error"] / b["error"]) / math.log(b["resolution"] / a["resolution"]) for a, b in zip(c, c[1:])]
    print(f"  {op:14s} " + "  ".join(f"{x:.2f}" for x in o))
print("\nseconds to reach an error (rows: operator; columns: the error of sph_corrected at each resolution):")
if "sph_corrected" in by:
    targets = [x["error"] for x in sorted(by["sph_corrected"], key=lambda x: x["resolution"])]
    print("  " + " " * 14 + "".join(f"{e:>11.2e}" for e in targets))
    for op in by:
        print(f"  {op:14s}" + "".join(f"{(time_to(op, e) or float('nan')):>11.2f}" for e in targets))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for op, c in by.items():
        ax[0].loglog([x["loop_s"] for x in c], [x["error"] for x in c], "o-", label=op)
        ax[1].loglog([x["resolution"] for x in c], [x["error"] for x in c], "o-", label=op)
    ax[0].set_xlabel("step loop wall time, s (one rank)")
    ax[1].set_xlabel("particles per side")
    for a in ax:
        a.set_ylabel("relative RMS velocity error at t = 0.5")
        a.grid(True, which="both", alpha=0.3)
        a.legend()
    fig.suptitle(f"Taylor-Green 2D (Re = 1), dt = {args.dt}: error against cost and resolution")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "mls_study.png"), dpi=110)
except ImportError:
    print("matplotlib not found: no PNG", file=sys.stderr)
