#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Weak scaling and solver scaling of the isph benchmark (bench_3d).

  weak:   the benchmark at each rank count (default 1,2,4) at fixed particles per rank; prints
          and plots weak-scaling efficiency E(P) = FOM_per_rank(P) / FOM_per_rank(1), solver
          iterations and per-phase times.
  solver: one rank, problem sizes over at least 8x (default 4000..32000 particles): iterations
          against degrees of freedom.
Writes weak_scaling.csv/png and solver_scaling.csv/png into --out. Debian's python3.

  perf/weak_scaling.py [--ranks 1,2,4] [--per-rank 30000] [--sizes 4000,8000,16000,32000]
                       [--quick] [--out perf/results] [--isph build/drivers/isph] [--set k=v ...]
"""
import argparse, csv, os, sys
import isph_bench

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--ranks", default="1,2,4")
ap.add_argument("--per-rank", type=int, default=30000)
ap.add_argument("--sizes", default="4000,8000,16000,32000", help="one-rank solver study sizes ('' to skip)")
ap.add_argument("--quick", action="store_true", help="benchmark.quick=true (short runs)")
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--set", action="append", default=[])
args = ap.parse_args()


def bench(np, per_rank):
    return isph_bench.bench(args.isph, np, per_rank, (["benchmark.quick=true"] if args.quick else []) + args.set)


os.makedirs(args.out, exist_ok=True)
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = []
for np in [int(x) for x in args.ranks.split(",") if x]:
    r = bench(np, args.per_rank)
    b = r["benchmark"]
    row = {"ranks": np, "particles": b["problem"]["particles_global"], "fom": b["fom"]["particle_steps_per_s"], "fom_per_rank": b["fom"]["per_rank"],
           "helmholtz_iterations": b["solver"]["helmholtz_iterations_mean"], "poisson_iterations": b["solver"]["poisson_iterations_mean"],
           "result": b["result"]}
    for name, ph in b["phases"].items():
        row[f"{name}_s"] = ph["max_s"]
    rows.append(row)
base = rows[0]["fom_per_rank"] if rows else 1.0
print(f"{'ranks':>5} {'particles':>10} {'FOM':>12} {'per rank':>12} {'E(P)':>6} {'poisson it':>10} {'result':>8}")
for row in rows:
    row["efficiency"] = row["fom_per_rank"] / base
    print(f"{row['ranks']:5d} {row['particles']:10d} {row['fom']:12.4g} {row['fom_per_rank']:12.4g} {row['efficiency']:6.2f} {row['poisson_iterations']:10.1f} {row['result']:>8}")
if rows:
    with open(os.path.join(args.out, "weak_scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    P = [r["ranks"] for r in rows]
    ax[0].plot(P, [r["efficiency"] for r in rows], "o-")
    ax[0].set(xlabel="ranks", ylabel="E(P)", title=f"weak-scaling efficiency ({args.per_rank} particles/rank)", ylim=(0, 1.2))
    ax[1].plot(P, [r["poisson_iterations"] for r in rows], "o-", label="Poisson")
    ax[1].plot(P, [r["helmholtz_iterations"] for r in rows], "s-", label="Helmholtz")
    ax[1].set(xlabel="ranks", ylabel="mean iterations per solve", title="iteration growth")
    ax[1].legend()
    for name in ("neighbors", "correction", "helmholtz", "poisson", "projection", "halo", "migrate"):
        ax[2].plot(P, [r[f"{name}_s"] for r in rows], "o-", label=name)
    ax[2].set(xlabel="ranks", ylabel="seconds over the timed steps (max over ranks)", title="phases")
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "weak_scaling.png"), dpi=110)

srows = []
for n in [int(x) for x in args.sizes.split(",") if x]:
    b = bench(1, n)["benchmark"]
    srows.append({"particles": b["problem"]["particles_global"], "poisson_iterations": b["solver"]["poisson_iterations_mean"],
                  "helmholtz_iterations": b["solver"]["helmholtz_iterations_mean"], "fom": b["fom"]["particle_steps_per_s"]})
    print(f"one rank, {srows[-1]['particles']:8d} particles: Poisson {srows[-1]['poisson_iterations']:.1f}, Helmholtz "
          f"{srows[-1]['helmholtz_iterations']:.1f} iterations per solve, FOM {srows[-1]['fom']:.4g}")
if srows:
    with open(os.path.join(args.out, "solver_scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(srows[0].keys()))
        w.writeheader()
        w.writerows(srows)
    fig, a = plt.subplots(figsize=(5.5, 4))
    a.semilogx([r["particles"] for r in srows], [r["poisson_iterations"] for r in srows], "o-", label="Poisson")
    a.semilogx([r["particles"] for r in srows], [r["helmholtz_iterations"] for r in srows], "s-", label="Helmholtz")
    a.set(xlabel="degrees of freedom (particles)", ylabel="mean iterations per solve", title="GMRES + MueLu, one rank")
    a.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "solver_scaling.png"), dpi=110)
print(f"wrote {args.out}/weak_scaling.* and solver_scaling.*")
