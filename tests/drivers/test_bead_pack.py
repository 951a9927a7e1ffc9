# SPDX-License-Identifier: BSD-3-Clause
"""The bead pack (issue: the bead pack), CI-sized: the first 1 mm of beads of the published pack
(../shared/data/beadpack, GPL: read from there, never copied) at d/dx = 3 with 0.5 mm reservoirs,
about 53,000 particles, 30 steps (drivers/flows/BeadPack.cpp).

usage: test_bead_pack.py ISPH DECK BEADS     (exit 77, skipped, if the bead file is absent)
  - it runs valid; the particles' porosity between the measuring planes is within 2% of the sphere
    list's own there (exact sphere-slab volumes)
  - the report's Ergun, Carman-Kozeny and Eisfeld-Schnitzlein values equal this file's formulas at
    the measured porosity (1e-9), and those give the data README's 13.26 / 15.82 / 15.44 Pa at
    eps = 0.4267
  - the pressure falls along the flow (a positive pressure drop)
  - the mass flow is conserved: in equals out to 1% of the prescribed rate, and the superficial
    velocity between the measuring planes (inside the pack) is the prescribed one within 3%
  - 2 ranks give the one-rank pressure drop (1e-6 relative)
  - the same slab from a voxel image of it (voxels of dx/8, written here from the bead file; its
    solid by the distance transform, src/VoxelImage.cpp; the walls' depths by the distance to its
    zero level set, src/Geometry.hpp) gives the same particles (porosity to 0.1%) and the spheres'
    pressure drop within 3%;
    a 2D dataset and a float one exit 2 naming the key
"""
import math, os, sys, tempfile
import numpy
import h5py
from flowtest import check, finish, run

isph, deck, beads = sys.argv[1], sys.argv[2], sys.argv[3]
if not os.path.exists(beads):
    print(f"SKIP: the bead file {beads} is absent (set ISPH_BEADPACK_FILE at configure time)")
    sys.exit(77)

rho, mu, mdot, d, D, L = 997.561, 8.887e-4, 2.771e-5, 5e-4, 8.8e-3, 12.8e-3
u0 = mdot / (rho * math.pi * D * D / 4)


def correlations(eps, mu=mu):
    s, e3 = 1 - eps, eps**3
    ergun = L * (150 * mu * u0 * s * s / (e3 * d * d) + 1.75 * rho * u0 * u0 * s / (e3 * d))
    ck = L * 180 * mu * u0 * s * s / (e3 * d * d)
    aw, bw, re = 1 + 2 / (3 * (D / d) * s), (1.15 * (d / D) ** 2 + 0.87) ** 2, rho * u0 * d / (mu * s)
    es = (154 * aw * aw / re + aw / bw) * L * rho * u0 * u0 * s / (d * e3)
    return ergun, ck, es


e, c, s = correlations(0.4267)
check(abs(e - 13.26) < 0.01 and abs(c - 15.82) < 0.01 and abs(s - 15.44) < 0.01,
      f"correlations at eps 0.4267: Ergun {e:.3f}, Carman-Kozeny {c:.3f}, Eisfeld-Schnitzlein {s:.3f} Pa (data README: 13.26, 15.82, 15.44)")

slab = ["progress.every=0", "resolution=3", f"beads.file={beads}", "column.from=-6.4e-3", "column.to=-5.4e-3", "column.reservoir=0.5e-3", "time.dt=0.02"]
code, r, err = run(isph, deck, slab + ["time.end=0.6"])
first = r
check(code == 0 and r is not None and r["valid"], f"the slab runs valid (exit {code}) {err[-300:] if code else ''}")
if r:
    b = r["error"]["bead_pack"]
    print(f"  {r['particles']} particles, porosity {b['porosity']:.4f} (geometry {b['porosity_geometry']:.4f}), pressure drop {b['pressure_drop']:.4f} Pa, "
          f"mass flow in {b['mass_flow_in']:.4e} out {b['mass_flow_out']:.4e} (prescribed {mdot:.4e})")
    rel = abs(b["porosity"] - b["porosity_geometry"]) / b["porosity_geometry"]
    check(rel < 0.02, f"particle porosity {b['porosity']:.4f} within 2% of the sphere list's {b['porosity_geometry']:.4f} ({rel:.2%})")
    mine = correlations(b["porosity"], mu=8.90872e-7 * rho)  # the deck's nu = mu / rho, rounded
    theirs = (b["correlations"]["ergun"], b["correlations"]["carman_kozeny"], b["correlations"]["eisfeld_schnitzlein"])
    worst = max(abs(a - t) / a for a, t in zip(mine, theirs))
    check(worst < 1e-9, f"the report's correlations are the formulas at its porosity (worst {worst:.1e})")
    check(b["pressure_drop"] > 0, f"the pressure falls along the flow: {b['pressure_drop']:.4f} Pa over L")
    # the flux is conserved past the beads (walls.continuity: wall_velocity; through the mirror the pores carried 2.6x)
    io = abs(b["mass_flow_out"] - b["mass_flow_in"]) / mdot
    check(io < 0.01, f"mass flow in {b['mass_flow_in']:.4e} equals out {b['mass_flow_out']:.4e} to 1% of the rate ({io:.2%})")
    us = b["superficial_velocity"] / b["superficial_velocity_prescribed"] - 1
    check(abs(us) < 0.03, f"superficial velocity inside the pack {b['superficial_velocity']:.4e} within 3% of the prescribed "
          f"{b['superficial_velocity_prescribed']:.4e} ({us:+.2%})")



def voxelize(path, y_from, y_to, reservoir, h, name="solid", dtype=numpy.uint8, flat=False):
    """The beads reaching into [y_from, y_to] as a voxel image [z][y][x] of spacing h over the
    column's square cross-section and the reservoirs (data coordinates), in an HDF5 file."""
    c, r = numpy.loadtxt(beads), d / 2
    lo = numpy.array([-D / 2, y_from - reservoir, -D / 2])
    n = numpy.ceil((numpy.array([D / 2, y_to + reservoir, D / 2]) - lo) / h).astype(int) + 1
    img = numpy.zeros((n[2], n[1], n[0]), dtype=numpy.uint8)
    axes = [lo[a] + h * numpy.arange(n[a]) for a in range(3)]
    for b in c[(c[:, 1] + r > y_from) & (c[:, 1] - r < y_to)]:  # as the scene keeps them
        i0 = [max(0, int((b[a] - r - lo[a]) // h)) for a in range(3)]
        i1 = [min(n[a], int(-(-(b[a] + r - lo[a]) // h)) + 1) for a in range(3)]
        x, y, z = axes[0][i0[0]:i1[0]][None, None, :], axes[1][i0[1]:i1[1]][None, :, None], axes[2][i0[2]:i1[2]][:, None, None]
        img[i0[2]:i1[2], i0[1]:i1[1], i0[0]:i1[0]] |= ((x - b[0]) ** 2 + (y - b[1]) ** 2 + (z - b[2]) ** 2 < r * r).astype(numpy.uint8)
    with h5py.File(path, "w") as f:
        ds = f.create_dataset(name, data=img[:, :, 0] if flat else img.astype(dtype))
        ds.attrs["voxel_size"] = h
        ds.attrs["origin"] = lo
    return img


tmp = tempfile.mkdtemp()
image = os.path.join(tmp, "slab.h5")
voxelize(image, -6.4e-3, -5.4e-3, 0.5e-3, d / 3 / 8)
spheres = first["error"]["bead_pack"] if first else None
code, r, err = run(isph, deck, slab + ["beads.geometry=voxels", f"voxels.file={image}", "time.end=0.6"])
check(code == 0 and r is not None and r["valid"], f"the slab from its voxel image runs valid (exit {code}) {err[-300:] if code else ''}")
if spheres and r:
    s_, v_ = spheres, r["error"]["bead_pack"]
    rel = (v_["pressure_drop"] - s_["pressure_drop"]) / s_["pressure_drop"]
    check(abs(rel) < 0.03, f"voxel image: pressure drop {v_['pressure_drop']:.4f} Pa within 3% of the spheres' {s_['pressure_drop']:.4f} ({rel:+.2%}; "
          "with the voxel field's own distance, short where the surface is oblique to the voxels: -5.75%)")
    relp = abs(v_["porosity"] - s_["porosity"]) / s_["porosity"]
    check(relp < 1e-3, f"voxel image: the same particles, porosity {v_['porosity']:.4f} against the spheres' {s_['porosity']:.4f} ({relp:.2%} < 0.1%); "
          f"the image's own {v_['porosity_geometry']:.4f}")
for what, kw, expect in (("2D", dict(flat=True), "is 2-dimensional"), ("float", dict(dtype=numpy.float32), "is not of an integer type")):
    bad = os.path.join(tmp, f"bad_{what}.h5")
    voxelize(bad, -6.4e-3, -6.2e-3, 0.1e-3, 1e-4, **kw)
    code, r, err = run(isph, deck, slab + ["beads.geometry=voxels", f"voxels.file={bad}"])
    check(code == 2 and expect in err and "voxels.file" in err, f"a {what} voxel image: exit {code}, '{err.strip()[-160:]}'")

drops = {}
for np in (None, 2):
    code, r, _ = run(isph, deck, slab + ["time.end=0.1"], np=np)
    drops[np] = r["error"]["bead_pack"]["pressure_drop"] if code == 0 and r else float("nan")
diff = abs(drops[2] - drops[None]) / abs(drops[None])
check(diff < 1e-6, f"2 ranks: pressure drop {drops[2]:.10e} vs one rank {drops[None]:.10e} (relative {diff:.1e} < 1e-6)")
finish("bead pack")
