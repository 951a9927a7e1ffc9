#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Electrokinetic mixing (issue: electrokinetic flow, the showcase): drivers/scenes/mixing_channel_2d.yaml
at a list of field strengths E; for each run the mixing index 1 - sigma(c)/sigma(c_0) against time
(the report's species.history), the cells' speed (rms velocity), the Newton and species
iterations and the wall time. Writes mixing_study.csv and two PNGs into --out:
mixing_study.png (mixing index against time, one line per E; and at t_end against E) and
mixing_fields.png (the run at --show E, last step: the double layers' potential, the streamlines
of the velocity, the species).

  perf/mixing_study.py [--fields 0.25,0.5,1,2] [--show 1] [--end 4] [--np 1] [--set key=value ...]
"""
import argparse, csv, glob, math, os, subprocess, sys, tempfile
import yaml
from runs import write_csv

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--isph", default=os.path.join(root, "build/drivers/isph"))
ap.add_argument("--deck", default=os.path.join(root, "drivers/scenes/mixing_channel_2d.yaml"))
ap.add_argument("--out", default=os.path.join(root, "perf/results"))
ap.add_argument("--fields", default="0.25,0.5,1,2")
ap.add_argument("--show", type=float, default=1.0)
ap.add_argument("--end", type=float, default=4.0)
ap.add_argument("--np", type=int, default=1)
ap.add_argument("--set", action="append", default=[])
a = ap.parse_args()
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")
os.makedirs(a.out, exist_ok=True)


def run(E, out):
    sets = [f"electrokinetics.field.x={E}", f"time.end={a.end}", "progress.every=0"] + a.set
    if E == a.show:
        sets.append("output.every=100000")  # the last step only
    cmd = ([] if a.np == 1 else ["mpirun", "--oversubscribe", "-np", str(a.np)]) + [a.isph, a.deck, "--output", out]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    path = os.path.join(out, "report.yaml")
    rep = yaml.safe_load(open(path))["isph"] if os.path.exists(path) else None
    if p.returncode != 0 or rep is None:
        sys.exit(f"E = {E}: exit {p.returncode}\n{p.stderr[-1500:]}")
    return rep


rows, histories, fields_file = [], {}, None
keep = tempfile.mkdtemp()
for E in [float(e) for e in a.fields.split(",")]:
    out = os.path.join(keep, f"E{E:g}")
    r = run(E, out)
    sp, ek = r["species"], r["electrokinetics"]
    hist = sorted(((h["t"], h["mixing_index"]) for h in sp["history"].values()), key=lambda p: p[0])
    histories[E] = hist
    u_rms = math.sqrt(2.0 * r["energy"]["final"])
    rows.append({"field": E, "mixing_index": sp["mixing_index"], "t_end": r["time_end"], "u_rms": u_rms, "steps": r["steps"],
                 "newton_iterations_mean": ek["newton"]["iterations_mean"], "species_iterations_mean": sp["iterations"]["mean"],
                 "mass_relative_change": sp["mass_relative_change"], "particles": r["particles"], "wall_s": r["time"]["total_s"]})
    print(f"E = {E:g}: mixing index {sp['mixing_index']:.4f} at t = {r['time_end']:g} (history " + ", ".join(f"{t:g}: {m:.3f}" for t, m in hist) +
          f"), u_rms {u_rms:.4f}, {r['steps']} steps, {r['time']['total_s']:.1f} s", flush=True)
    if E == a.show:
        files = sorted(glob.glob(os.path.join(out, "particles_*.h5")), key=lambda f: int(f.split("_")[-1].split(".")[0]))
        fields_file = files[-1] if files else None

write_csv(os.path.join(a.out, "mixing_study.csv"), rows)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
for E, hist in histories.items():
    ax1.plot([t for t, _ in hist], [m for _, m in hist], "o-", label=f"E = {E:g}")
ax1.set_xlabel("t (H / U at E = 1)")
ax1.set_ylabel("mixing index 1 - sigma(c)/sigma(c0)")
ax1.legend()
ax1.grid(alpha=0.3)
ax2.plot([r["field"] for r in rows], [r["mixing_index"] for r in rows], "s-")
ax2.set_xscale("log")
ax2.set_xlabel("field strength E")
ax2.set_ylabel(f"mixing index at t = {a.end:g}")
ax2.grid(alpha=0.3)
fig.suptitle("mixing_channel_2d: alternating zeta patches, opposite across the channel (Pe = 100 at E = 1)")
fig.tight_layout()
fig.savefig(os.path.join(a.out, "mixing_study.png"), dpi=120)

if fields_file:
    import h5py
    with h5py.File(fields_file, "r") as h:
        x, u, kind = h["positions"][:], h["velocity"][:], h["kind"][:]
        psi, c = h["potential"][:], h["species"][:]
    fluid = kind == 0
    xs, ys = np.unique(np.round(x[fluid, 0], 9)), np.unique(np.round(x[fluid, 1], 9))
    # fixed particles sit on the lattice: the fluid is a regular grid
    ix, iy = np.searchsorted(xs, np.round(x[fluid, 0], 9)), np.searchsorted(ys, np.round(x[fluid, 1], 9))
    grid = lambda v: (lambda g: (g.__setitem__((iy, ix), v[fluid]), g)[1])(np.full((len(ys), len(xs)), np.nan))
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for ax, (name, v, cmap) in zip(axes, (("potential psi (k_B T / z e)", psi, "RdBu_r"), ("speed |u|", np.hypot(u[:, 0], u[:, 1]), "viridis"),
                                         ("species c", c, "magma"))):
        im = ax.pcolormesh(xs, ys, grid(v), shading="auto", cmap=cmap)
        fig.colorbar(im, ax=ax, label=name)
        ax.set_aspect("equal")
        ax.set_ylabel("y")
    axes[1].streamplot(xs, ys, grid(u[:, 0]), grid(u[:, 1]), color="w", density=1.2, linewidth=0.6)
    axes[2].set_xlabel("x")
    fig.suptitle(f"mixing_channel_2d at E = {a.show:g}, t = {a.end:g}: potential, streamlines, species")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "mixing_fields.png"), dpi=110)
print(f"wrote {a.out}/mixing_study.csv, mixing_study.png" + (", mixing_fields.png" if fields_file else ""))
