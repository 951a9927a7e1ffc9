#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Resolution study of the bead pack (issue: the bead pack): drivers/scenes/bead_pack_3d.yaml at a
list of d/dx, one rank, the same time step for all (the pressure's approach to steady state goes
per step, at a rate set by dt nu / d^2: measured best near dt = 0.02 s). For each run: particles,
porosity (particles and sphere list), pressure drop over L, its change over the run's last fifth,
mass flow in and out, Poisson and Helmholtz iterations, wall time, core-hours, bytes per particle;
the Richardson extrapolation of the two or three finest (with the observed order, its
uncertainty the difference from the finest); the correlations at the finest run's porosity; and a
prediction of the published resolutions' (40 and 20 um) particles, memory and core-hours from the
measured per-particle figures. Writes bead_pack_study.csv and bead_pack_study.png (pressure drop
against d/dx with the published values and Eisfeld-Schnitzlein as lines) into --out, and
bead_pack_section.png: the axial velocity over the superficial one on the cross-section through
the slab's middle (one layer of particles), from the finest run's last step. The bead file stays
in ../shared (GPL): --beads names it.

  perf/bead_pack_study.py [--resolutions 3,4,5] [--dt 0.02] [--steps 100] [--slab -6.4e-3,-5.4e-3]
                          [--reservoir 0.5e-3] [--beads ../shared/data/beadpack/bead-centroids-3d.dat]
                          [--np 1] [--set key=value ...]
"""
import argparse, csv, math, os, sys
from runs import run_deck

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--resolutions", default="3,4,5")
ap.add_argument("--dt", type=float, default=0.02)
ap.add_argument("--steps", type=int, default=100)
ap.add_argument("--slab", default="-6.4e-3,-5.4e-3", help="column.from,column.to (m); 'full' for the whole pack")
ap.add_argument("--reservoir", default="0.5e-3")
ap.add_argument("--beads", default=os.path.join(os.path.dirname(root), "shared/data/beadpack/bead-centroids-3d.dat"))
ap.add_argument("--np", type=int, default=1)
ap.add_argument("--set", action="append", default=[])
args = ap.parse_args()
deck = os.path.join(root, "drivers/scenes/bead_pack_3d.yaml")
env = dict(os.environ, OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
slab = [] if args.slab == "full" else ["column.from=" + args.slab.split(",")[0], "column.to=" + args.slab.split(",")[1]]



def plot_section(out, d_over_dx):
    """The axial velocity u_y / U on the particles within half a spacing of the slab's middle plane."""
    try:
        import glob, h5py, numpy as np, matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("h5py or matplotlib missing: no section PNG", file=sys.stderr)
        return
    last = max(glob.glob(os.path.join(out, "particles_*.h5")), key=lambda f: int(f.rsplit("_", 1)[1].split(".")[0]))
    parts = [h5py.File(last)]
    x = np.concatenate([f["positions"][:] for f in parts]); u = np.concatenate([f["velocity"][:] for f in parts])
    kind = np.concatenate([f["kind"][:] for f in parts])
    y0 = 0.5 * (x[kind == 0, 1].min() + x[kind == 0, 1].max())  # the scene's frame: the column's middle
    dx = 5e-4 / d_over_dx
    y0 = x[np.argmin(np.abs(x[:, 1] - y0)), 1]  # the particle layer nearest the middle
    m = np.abs(x[:, 1] - y0) <= 0.25 * dx
    fluid, solid = m & (kind == 0), m & (kind == 1)
    U = np.mean(u[fluid, 1]) * fluid.sum() / max(1, m.sum())  # superficial: the fluid's mean times the section's fluid share
    fig, ax = plt.subplots(figsize=(6, 5.4))
    size = (3.4 * 0.5 / d_over_dx * 72 / 10.5 * 4.3) ** 2 / 4  # a square about one spacing wide (axes ~4.3 in over ~10.5 mm)
    ax.scatter(x[solid, 0] * 1e3, x[solid, 2] * 1e3, s=size, c="0.8", marker="s", linewidths=0)
    sc = ax.scatter(x[fluid, 0] * 1e3, x[fluid, 2] * 1e3, s=size, c=u[fluid, 1] / U, cmap="viridis", marker="s", linewidths=0)
    fig.colorbar(sc, ax=ax, label="u_y / U (U: superficial velocity of the section)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(f"axial velocity at y = {y0 * 1e3:.2f} mm, d/dx = {d_over_dx} (grey: beads and wall)", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "bead_pack_section.png"), dpi=130)
    print(f"section at y = {y0 * 1e3:.2f} mm: {fluid.sum()} fluid / {solid.sum()} solid particles, max u_y/U {np.max(u[fluid, 1]) / U:.1f}")


rows = []
finest = max(int(x) for x in args.resolutions.split(","))
os.makedirs(args.out, exist_ok=True)
for r in [int(x) for x in args.resolutions.split(",")]:
    sets = [f"resolution={r}", f"time.dt={args.dt}", f"time.end={args.dt * args.steps}", "progress.every=0", f"beads.file={args.beads}",
            f"column.reservoir={args.reservoir}"] + slab + args.set
    section = (lambda out, r=r: plot_section(out, r)) if r == finest else None
    code, rep, stderr = run_deck(args.isph, deck, sets + ([f"output.every={args.steps}"] if section else []), env, args.np, section)
    if code != 0 or not rep:
        print(f"d/dx {r}: failed (exit {code}) {stderr.strip()[-300:]}", file=sys.stderr)
        continue
    b = rep["error"]["bead_pack"]
    row = dict(d_over_dx=r, particles=rep["particles"], fluid=rep["fluid_particles"], steps=rep["steps"], porosity=b["porosity"],
               porosity_geometry=b["porosity_geometry"], pressure_drop=b["pressure_drop"], change_last_fifth=b["pressure_drop_change_last_fifth"],
               mass_in=b["mass_flow_in"], mass_out=b["mass_flow_out"], eisfeld=b["correlations"]["eisfeld_schnitzlein"],
               ergun=b["correlations"]["ergun"], poisson_its=rep["solver"]["poisson"]["iterations"]["mean"],
               helmholtz_its=rep["solver"]["helmholtz"]["iterations"]["mean"], wall_s=rep["time"]["total_s"],
               core_hours=rep["time"]["total_s"] * args.np / 3600.0, bytes_per_particle=rep["memory"]["bytes_per_particle_marginal"],
               peak_bytes=rep["memory"]["peak_bytes_max_rank"] * args.np)
    rows.append(row)
    print(f"d/dx {r}: {row['particles']} particles, porosity {row['porosity']:.4f} (geometry {row['porosity_geometry']:.4f}), dP {row['pressure_drop']:.3f} Pa "
          f"(last fifth {row['change_last_fifth']:.2%}), mass in/out {row['mass_in']:.4e}/{row['mass_out']:.4e}, ES {row['eisfeld']:.2f} Pa, "
          f"its {row['poisson_its']:.1f}/{row['helmholtz_its']:.1f}, {row['wall_s']:.0f} s, {row['bytes_per_particle']:.0f} B/p", flush=True)

if not rows:
    sys.exit(1)
os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "bead_pack_study.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)

# Richardson extrapolation of the finest three (observed order) or two (order 2 assumed)
h = [1.0 / row["d_over_dx"] for row in rows]
dp = [row["pressure_drop"] for row in rows]
if len(rows) >= 3:
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip(h, dp))[:3]
    ratio = (f3 - f2) / (f2 - f1) if f2 != f1 else float("nan")
    order = math.log(ratio) / math.log(h2 / h1) if ratio > 0 else float("nan")
    extrap = f1 + (f1 - f2) / ((h2 / h1) ** order - 1) if order == order and order > 0 else float("nan")
    print(f"Richardson (three finest): order {order:.2f}, extrapolated {extrap:.3f} Pa +- {abs(extrap - f1):.3f} (difference from the finest)")
elif len(rows) == 2:
    (h1, f1), (h2, f2) = sorted(zip(h, dp))
    extrap = f1 + (f1 - f2) / ((h2 / h1) ** 2 - 1)
    print(f"Richardson (two finest, order 2 assumed): {extrap:.3f} Pa +- {abs(extrap - f1):.3f}")

# prediction of the published resolutions from the finest run's per-particle figures
fin = max(rows, key=lambda r: r["d_over_dx"])
per_step_us = fin["wall_s"] * args.np / (fin["particles"] * fin["steps"]) * 1e6  # core-microseconds (wall time x ranks)
for dx_um in (40.0, 20.0):
    n = fin["particles"] * (fin["d_over_dx"] * dx_um * 1e-6 / 5e-4) ** -3
    if args.slab != "full":
        n *= 14.8 / ((float(args.slab.split(",")[1]) - float(args.slab.split(",")[0])) * 1e3 + 2 * float(args.reservoir) * 1e3)
    print(f"predicted at {dx_um:.0f} um (whole pack, 1 mm reservoirs): {n / 1e6:.0f} M particles, {n * fin['bytes_per_particle'] / 2**30:.0f} GiB, "
          f"{n * per_step_us * 1e-6 * fin['steps'] / 3600:.0f} core-hours for {fin['steps']} steps at {per_step_us:.0f} core-us/particle-step "
          f"(wall time x {args.np} ranks; published ISPH: 0.17 h x 960 cores at 40 um = 163 core-hours, 0.21 h x 7680 at 20 um = 1613)")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([r["d_over_dx"] for r in rows], dp, "o-", label="isph (this slab)" if args.slab != "full" else "isph")
    ax.plot([r["d_over_dx"] for r in rows], [r["eisfeld"] for r in rows], "k--", label="Eisfeld-Schnitzlein at the measured porosity")
    for code, v in (("reference", 14.29), ("StarCCM+", 13.61), ("ISPH (published)", 13.26), ("TETHYS 20um", 13.19), ("LBM", 15.20)):
        ax.axhline(v, lw=0.6, color="grey")
        ax.text(ax.get_xlim()[0], v, code, fontsize=6, va="bottom")
    ax.set_xlabel("d / dx (particles per bead diameter)")
    ax.set_ylabel("pressure drop over L = 12.8 mm (Pa)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "bead_pack_study.png"), dpi=130)
except ImportError:
    print("matplotlib missing: no PNG", file=sys.stderr)
