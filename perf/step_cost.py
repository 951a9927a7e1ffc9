#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Cost of the 3D step (bench_3d): figure of merit, microseconds per particle-step of each phase,
bytes moved per the report's bandwidth model and their fraction of STREAM, memory per particle,
solver iterations and setup share, against particles per rank (one rank) and against ranks (at a
fixed size per rank). Writes step_cost.csv and step_cost.png into --out. Debian's python3.

Memory per particle, two ways: the report's memory.bytes_per_particle_marginal (a run's peak
resident memory above its peak before the particles existed, per particle) and the growth of
peak resident memory between consecutive sizes (the issue's definition; column
bytes_per_particle_growth). STREAM runs after the peak is read, so it is not in either.

  perf/step_cost.py [--sizes 8000,32768,64000,125000,216000] [--ranks 1,2,4] [--per-rank 64000]
                    [--timed 6] [--out perf/results] [--isph build/drivers/isph] [--set k=v ...]
"""
import argparse, csv, os, sys
import isph_bench

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--sizes", default="8000,32768,64000,125000,216000", help="one-rank sizes ('' to skip)")
ap.add_argument("--ranks", default="1,2,4", help="rank counts at --per-rank ('' to skip)")
ap.add_argument("--per-rank", type=int, default=64000)
ap.add_argument("--timed", type=int, default=6, help="timed steps (after 3 warm-up steps)")
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--set", action="append", default=[])
args = ap.parse_args()
PHASES = ("neighbors", "correction", "helmholtz", "poisson", "projection", "advection", "halo", "migrate", "repartition")


def bench(np, per_rank):
    return isph_bench.bench(args.isph, np, per_rank, ["benchmark.warmup_steps=3", f"benchmark.timed_steps={args.timed}", "benchmark.min_timed_seconds=0"] + args.set)


def row(np, r):
    b = r["benchmark"]
    n = b["problem"]["particles_per_rank_mean"]
    steps = b["problem"]["timed_steps"]
    out = {"ranks": np, "particles": b["problem"]["particles_global"], "particles_per_rank": n, "fom": b["fom"]["particle_steps_per_s"],
           "fom_per_rank": b["fom"]["per_rank"], "us_per_particle_step": 1e6 * b["time"]["timed_s"] / (n * steps),
           "poisson_iterations": b["solver"]["poisson_iterations_mean"], "helmholtz_iterations": b["solver"]["helmholtz_iterations_mean"],
           "rebuilds": r["neighbors"]["rebuilds"], "steps": r["steps"], "velocity_rms_relative": r["error"]["velocity_rms_relative"],
           "peak_bytes": r["memory"]["peak_bytes_max_rank"], "bytes_per_particle_marginal": r["memory"]["bytes_per_particle_marginal"],
           "stream_bytes_per_s": b["bandwidth"]["stream_triad_bytes_per_s"], "result": b["result"]}
    for name in PHASES:  # the timed steps' phases (max over ranks), per particle-step
        ph = b["phases"].get(name)
        out[f"{name}_us"] = 1e6 * ph["max_s"] / (n * steps) if ph else 0.0
    for sysname in ("helmholtz", "poisson"):  # over all steps of the run (warm-up included)
        sv = r["solver"][sysname]
        out[f"{sysname}_setup_over_solve"] = sv["preconditioner_setup_s"] / sv["solve_s"] if sv["solve_s"] > 0 else 0.0
    for name, bw in b["bandwidth"]["phases"].items():
        out[f"{name}_bytes_per_particle_step"] = bw["bytes_per_particle_step"]
        out[f"{name}_fraction_of_stream"] = bw["fraction_of_stream"]
    solvers = out["helmholtz_us"] + out["poisson_us"]
    out["non_solver_fraction"] = 1.0 - solvers / out["us_per_particle_step"]
    return out


rows = []
for n in [int(x) for x in args.sizes.split(",") if x]:
    rows.append({"study": "size", **row(1, bench(1, n))})
prev = None
for r in rows:  # the marginal memory: peak growth between consecutive sizes
    r["bytes_per_particle_growth"] = (r["peak_bytes"] - prev["peak_bytes"]) / (r["particles"] - prev["particles"]) if prev else float("nan")
    prev = r
for np in [int(x) for x in args.ranks.split(",") if x]:
    r = {"study": "ranks", **row(np, bench(np, args.per_rank))}
    r["bytes_per_particle_growth"] = float("nan")
    rows.append(r)
if not rows:
    sys.exit("nothing to run")
os.makedirs(args.out, exist_ok=True)
keys = list(dict.fromkeys(k for r in rows for k in r))
with open(os.path.join(args.out, "step_cost.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys, restval="")
    w.writeheader()
    w.writerows(rows)
print(f"{'ranks':>5} {'per rank':>9} {'FOM':>9} {'us/p-step':>9} " + " ".join(f"{p[:6]:>6}" for p in PHASES[:6]) +
      f" {'non-solv':>8} {'B/p marg':>8} {'B/p grow':>8} {'Pois it':>7} {'P set/sol':>9} {'H set/sol':>9} {'rebuilds':>8} {'error':>9}")
for r in rows:
    print(f"{r['ranks']:5d} {r['particles_per_rank']:9.0f} {r['fom']:9.4g} {r['us_per_particle_step']:9.2f} " +
          " ".join(f"{r[p + '_us']:6.2f}" for p in PHASES[:6]) +
          f" {r['non_solver_fraction']:8.2f} {r['bytes_per_particle_marginal']:8.0f} {r['bytes_per_particle_growth']:8.0f} {r['poisson_iterations']:7.1f}"
          f" {r['poisson_setup_over_solve']:9.2f} {r['helmholtz_setup_over_solve']:9.2f} {r['rebuilds']:4d}/{r['steps']:<3d} {r['velocity_rms_relative']:9.3e}")

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

one = [r for r in rows if r["study"] == "size"]
multi = [r for r in rows if r["study"] == "ranks"]
fig, ax = plt.subplots(2, 2, figsize=(12, 8))
if one:
    N = [r["particles"] for r in one]
    ax[0][0].semilogx(N, [r["fom"] for r in one], "o-")
    ax[0][0].set(xlabel="particles (one rank)", ylabel="particle-steps / s", title="figure of merit")
    bottom = [0.0] * len(one)
    for p in PHASES[:6]:
        v = [r[p + "_us"] for r in one]
        ax[0][1].bar(range(len(one)), v, bottom=bottom, label=p)
        bottom = [b + x for b, x in zip(bottom, v)]
    ax[0][1].set_xticks(range(len(one)), [f"{n // 1000}k" for n in N])
    ax[0][1].set(xlabel="particles (one rank)", ylabel="us per particle-step", title="phases")
    ax[0][1].legend(fontsize=7)
    ax[1][0].semilogx(N, [r["bytes_per_particle_marginal"] for r in one], "o-", label="above the pre-particle peak")
    ax[1][0].semilogx(N[1:], [r["bytes_per_particle_growth"] for r in one[1:]], "s-", label="peak growth between sizes")
    ax[1][0].axhline(4096, color="k", ls="--", lw=0.8, label="4 kB target")
    ax[1][0].set(xlabel="particles (one rank)", ylabel="bytes per particle", title="memory")
    ax[1][0].legend(fontsize=7)
    ax[1][1].semilogx(N, [r["poisson_iterations"] for r in one], "o-", label="Poisson, one rank (x: particles)")
if multi:
    ax2 = ax[1][1].twiny()
    ax2.plot([r["ranks"] for r in multi], [r["poisson_iterations"] for r in multi], "s--", color="C1", label=f"Poisson, ranks (top x), {args.per_rank}/rank")
    ax2.set_xlabel("ranks")
    ax2.legend(loc="lower right", fontsize=7)
ax[1][1].set(ylabel="mean iterations per solve", title="iterations")
ax[1][1].legend(loc="upper left", fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "step_cost.png"), dpi=110)
print(f"wrote {args.out}/step_cost.csv and step_cost.png")
