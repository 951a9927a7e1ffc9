# SPDX-License-Identifier: BSD-3-Clause
"""Open boundaries (issue: the bead pack, item 2): the 2D channel with an inflow of prescribed
velocity and an outflow held at p = 0 (drivers/flows/OpenChannel.cpp), against steady Poiseuille.

usage: test_open.py ISPH DECK
  - the developed inflow at 10, 20 and 40 across, run to t = 8 (steady to the error's precision:
    20 across moves 3% from t = 8 to 30): spatial order >= 1.8 between each pair, error < 0.1% at
    40 across, pressure (mean removed) within 0.5% of the drop 12 rho nu U L / H^2 at 40 across
    and falling from 20 to 40
  - the Poisson system is regular: no null-space treatment is reported and no row pinned
  - 2 ranks give the one-rank error (1e-7 relative)
  - a plug inflow runs (no reference: it develops over an entrance length)
"""
import sys
from flowtest import check, finish, order, run, sweep

isph, deck = sys.argv[1], sys.argv[2]
quiet = ["progress.every=0", "time.end=8"]
drop = 12.0 * 2.0  # 12 rho nu U L / H^2 with the deck's rho = nu = U = H = 1, L = 2

reports = sweep(isph, deck, (10, 20, 40), quiet, "developed inflow,")
errs = {res: r["error"] for res, r in reports.items()}
for res, e in errs.items():
    print(f"  {res} across: pressure rms {e['pressure_rms']:.3e}")
if 20 in reports:
    ns = reports[20]["solver"]["poisson"]["null_space"]
    check(ns == "none", f"the Poisson system is regular: null_space {ns!r}")
if len(errs) == 3:
    v = {k: e["velocity_rms_relative"] for k, e in errs.items()}
    p1, p2 = order(v[10], v[20], 10, 20), order(v[20], v[40], 20, 40)
    check(p1 >= 1.8 and p2 >= 1.8, f"spatial order {p1:.2f} (10 -> 20), {p2:.2f} (20 -> 40) >= 1.8")
    check(v[40] < 1e-3, f"velocity error {v[40]:.3e} < 0.1% at 40 across")
    pr = {k: e["pressure_rms"] for k, e in errs.items()}
    check(pr[40] < 0.005 * drop and pr[40] < pr[20], f"pressure error {pr[40]:.3e} < 0.5% of the drop {drop:g} at 40 across, below 20 across's {pr[20]:.3e}")

ranks = {}
for np in (None, 2):
    code, r, _ = run(isph, deck, ["progress.every=0", "time.end=4", "resolution=20"], np=np)
    ranks[np] = r["error"]["velocity_rms_relative"] if code == 0 and r else float("nan")
diff = abs(ranks[2] - ranks[None]) / ranks[None]
check(diff < 1e-7, f"2 ranks: {ranks[2]:.10e} vs one rank {ranks[None]:.10e} (relative {diff:.1e} < 1e-7)")

code, r, err = run(isph, deck, ["progress.every=0", "time.end=2", "resolution=20", "inflow.profile=plug"])
check(code == 0 and r is not None and r["valid"], f"a plug inflow runs to the end (exit {code}) {err[-200:] if code else ''}")
finish("open boundaries")
