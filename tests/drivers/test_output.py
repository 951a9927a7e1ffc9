#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Particle output of a 2-rank run: one collective HDF5 file per output step holding every
particle once (gids complete), fields that match the run, and XDMF files that point at them.
With pvpython (Debian's paraview) given as the third argument, ParaView's XDMF reader opens the
temporal collection and finds every particle at every step."""
import os, subprocess, sys, tempfile, xml.etree.ElementTree as ET
import h5py, numpy as np
from flowtest import ENV, check, finish

isph, deck = sys.argv[1], sys.argv[2]
pvpython = sys.argv[3] if len(sys.argv) > 3 else None
with tempfile.TemporaryDirectory() as out:
    p = subprocess.run(["mpirun", "--oversubscribe", "--bind-to", "none", "-np", "2", isph, deck, "--output", out, "--set", "resolution=24",
                        "--set", "time.end=0.2", "--set", "output.every=3", "--set", "progress.every=0"],
                       capture_output=True, text=True, env=ENV, timeout=300)
    check(p.returncode == 0, f"run with output exits 0 {p.stderr[-300:]}")
    steps = sorted(int(f[10:-3]) for f in os.listdir(out) if f.startswith("particles_") and f.endswith(".h5"))
    check(len(steps) >= 2 and steps[0] == 0, f"output steps {steps}")
    check(not any(f.endswith(".tmp") for f in os.listdir(out)), "no temporary files left")
    for s in steps:
        with h5py.File(os.path.join(out, f"particles_{s}.h5"), "r") as f:
            n = f["gid"].shape[0]
            check(n == 24 * 24 and np.array_equal(np.sort(f["gid"][:]), np.arange(n)), f"step {s}: every particle once")
            check(f["positions"].shape == (n, 3) and f["velocity"].shape == (n, 3) and f["pressure"].shape == (n,), f"step {s}: dataset shapes")
            check(set(np.unique(f["rank"][:])) == {0, 1}, f"step {s}: both ranks wrote")
            x, u, t = f["positions"][:], f["velocity"][:], float(f.attrs["Time"])
            ue = np.exp(-2.0 * t) * np.sin(x[:, 0]) * np.cos(x[:, 1])
            check(np.abs(u[:, 0] - ue).max() < 0.05, f"step {s}: velocity is the Taylor-Green field at t = {t:.3g}")
    root = ET.parse(os.path.join(out, "particles.xmf")).getroot()
    grids = root.findall("./Domain/Grid/Grid")
    check(len(grids) == len(steps), f"temporal collection lists {len(grids)} steps")
    for item in root.iter("DataItem"):
        fname, path = item.text.strip().split(":")
        with h5py.File(os.path.join(out, fname), "r") as f:
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            check(f[path].shape == dims, f"{item.text.strip()} has the dimensions the XDMF gives")
    if pvpython:
        script = (f"from paraview.simple import *\nr = XDMFReader(FileNames=['{out}/particles.xmf'])\n"
                  "for t in r.TimestepValues:\n  r.UpdatePipeline(t)\n  d = servermanager.Fetch(r)\n"
                  "  print('points', d.GetNumberOfPoints(), 'velocity' if d.GetPointData().GetArray('velocity') else 'no-velocity')\n")
        q = subprocess.run([pvpython, "-c", script], capture_output=True, text=True, timeout=300, env=dict(ENV, QT_QPA_PLATFORM="offscreen"))
        lines = [l for l in q.stdout.splitlines() if l.startswith("points")]
        check(q.returncode == 0 and len(lines) == len(steps) and all(l == f"points {24 * 24} velocity" for l in lines),
              f"ParaView reads {len(lines)} steps of {24 * 24} points with velocity: {lines[:2]} {q.stderr[-300:]}")
finish("output")
