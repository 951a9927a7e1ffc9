#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Weak-scaling projection of the 3D step to 10^3..10^5 ranks, on paper, from the per-phase costs
perf/step_cost.py measured on one node. Writes weak_projection.csv and weak_projection.png.

Model of one step at n particles per rank on P ranks (every assumption is a flag):
  local(n)      the one-rank phases (us per particle-step, measured, interpolated in n) x n, with
                the solver phases scaled by the iteration growth below;
  halo(n, P)    h updates per step, each 26 messages of latency --latency plus the ghost layer's
                bytes over --bandwidth: 6 (n^(1/3) + 2w)^2 w - ... ~ 6 n^(2/3) w particles of
                8 B x (1..3) values, w = (support + skin) in spacings;
  reduce(P)     allreductions per step x --allreduce-latency x log2 P: GMRES with classical
                Gram-Schmidt takes about (k + 3) per iteration k (dots, norm) summed over a
                solve's iterations, plus --fixed-reductions per step (maximum speed, weighted means,
                checks, null-space removal);
  iterations(P) Poisson iterations grow as 1 + g log2 P, g fitted to the measured 1, 2, 4 ranks
                (flat since the coarsest level went onto one rank: README, fifth round);
  coarse(P)     the coarsest level lives on one rank (MueLu repartitioning, Amesos2 KLU2, at most
                coarse: max size rows): --coarse-latency x log2 P per V-cycle for its gather and
                scatter; the intermediate levels' shrinking rank counts are not modelled.
The published reference point: 134 M particles on 32,768 cores, about 4,100 particles per core
(Trask et al.); the source gives the count, not a time per step, so the table states the
projected efficiency there and nothing is fitted to it.

  perf/weak_projection.py [--csv perf/results/step_cost.csv] [--out perf/results] [--per-rank 4100,64000]
"""
import argparse, csv, math, os

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--csv", default=os.path.join(root, "perf/results/step_cost.csv"))
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--per-rank", default="4100,64000")
ap.add_argument("--latency", type=float, default=2e-6, help="point-to-point message latency, s")
ap.add_argument("--bandwidth", type=float, default=10e9, help="per-rank network bandwidth, B/s")
ap.add_argument("--allreduce-latency", type=float, default=1.5e-6, help="allreduce latency per tree level (log2 P), s")
ap.add_argument("--coarse-latency", type=float, default=3e-6, help="coarse gather/scatter latency per tree level per V-cycle, s")
ap.add_argument("--fixed-reductions", type=int, default=20)
ap.add_argument("--halo-updates", type=int, default=12, help="halo updates per step (positions, velocities, pressure, ...)")
ap.add_argument("--width", type=float, default=4.5, help="ghost layer width, spacings (support 3 + skin 1.5)")
args = ap.parse_args()

rows = list(csv.DictReader(open(args.csv)))
if rows and "study" in rows[0]:
    sizes, ranks = [r for r in rows if r["study"] == "size"], [r for r in rows if r["study"] == "ranks"]
else:  # the rank study is the rows from the last one-rank row on
    last = max(i for i, r in enumerate(rows) if r["ranks"] == "1")
    sizes, ranks = rows[:last], rows[last:]
one = sorted({float(r["particles"]): r for r in sizes}.items())
multi = sorted({int(r["ranks"]): r for r in ranks}.items())
PH = ("neighbors", "correction", "helmholtz", "poisson", "projection", "advection")


def interp(n, key):
    xs = [x for x, _ in one]
    if n <= xs[0]:
        return float(one[0][1][key])
    if n >= xs[-1]:
        return float(one[-1][1][key])
    for (x0, r0), (x1, r1) in zip(one, one[1:]):
        if x0 <= n <= x1:
            t = (math.log(n) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return float(r0[key]) * (1 - t) + float(r1[key]) * t


# iteration growth g from the rank study (its(P) = its(1) (1 + g log2 P)), least squares through P = 2, 4
its = {p: float(r["poisson_iterations"]) for p, r in multi}
g = 0.0
if 1 in its and len(its) > 1:
    num = sum(math.log2(p) * (its[p] / its[1] - 1) for p in its if p > 1)
    den = sum(math.log2(p) ** 2 for p in its if p > 1)
    g = num / den if den else 0.0


def step(n, P):
    local = {p: interp(n, p + "_us") * 1e-6 * n for p in PH}
    it1 = interp(n, "poisson_iterations")
    growth = 1 + g * math.log2(P) if P > 1 else 1.0
    local["poisson"] *= growth
    itP, itH = it1 * growth, interp(n, "helmholtz_iterations")
    layer = 6 * n ** (2 / 3) * args.width
    halo = 0.0 if P == 1 else args.halo_updates * (26 * args.latency + layer * 16 / args.bandwidth)
    reductions = sum(k + 3 for k in range(1, int(round(itP)) + 1)) + sum(k + 3 for k in range(1, int(round(itH)) + 1)) + args.fixed_reductions
    reduce = 0.0 if P == 1 else reductions * args.allreduce_latency * math.log2(P)
    coarse = 0.0 if P == 1 else itP * 2 * args.coarse_latency * math.log2(P)
    t = sum(local.values()) + halo + reduce + coarse
    return t, {"local_s": sum(local.values()), "halo_s": halo, "allreduce_s": reduce, "coarse_s": coarse, "poisson_iterations": itP}


out = []
for n in [int(x) for x in args.per_rank.split(",")]:
    t1, _ = step(n, 1)
    for P in (1, 8, 64, 512, 1000, 4096, 10000, 32768, 100000):
        t, parts = step(n, P)
        out.append({"particles_per_rank": n, "ranks": P, "particles": n * P, "step_s": t, "efficiency": t1 / t, "fom_per_rank": n / t, **parts})
os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "weak_projection.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
    w.writeheader()
    w.writerows(out)
print(f"iteration growth fitted to the rank study: its(P) = its(1) (1 + {g:.3f} log2 P)  (measured: {its})")
print(f"{'n/rank':>7} {'ranks':>7} {'particles':>11} {'step s':>8} {'E(P)':>6} {'local':>7} {'halo':>7} {'allred':>7} {'coarse':>7} {'Pois it':>7}")
for r in out:
    print(f"{r['particles_per_rank']:7d} {r['ranks']:7d} {r['particles']:11.3g} {r['step_s']:8.4f} {r['efficiency']:6.2f} {r['local_s']:7.4f} {r['halo_s']:7.4f}"
          f" {r['allreduce_s']:7.4f} {r['coarse_s']:7.4f} {r['poisson_iterations']:7.1f}")
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(6, 4))
for n in sorted({r["particles_per_rank"] for r in out}):
    rs = [r for r in out if r["particles_per_rank"] == n]
    ax.semilogx([r["ranks"] for r in rs], [r["efficiency"] for r in rs], "o-", label=f"{n} particles/rank")
ax.axvline(32768, color="k", ls=":", lw=0.8)
ax.text(32768, 0.05, " published: 134 M on 32,768 cores", fontsize=7)
ax.set(xlabel="ranks", ylabel="projected weak-scaling efficiency", ylim=(0, 1.05), title="bench_3d step, model from one-node measurements")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "weak_projection.png"), dpi=110)
print(f"wrote {args.out}/weak_projection.csv and weak_projection.png")
