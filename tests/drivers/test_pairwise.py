# SPDX-License-Identifier: BSD-3-Clause
"""The pairwise surface force (multiphase.surface_tension.model: pairwise; kernels/PairwiseForce.hpp).

usage: test_pairwise.py ISPH SCENES_DIR
  - static droplet (droplet_2d, dt half the capillary limit) to t = 0.5: valid at 32 and 64 across,
    the pressure jump within 3% of Laplace's sigma / R at 64 across (measured +1.8%), the spurious
    currents (capillary number) smaller at 64 than at 32 (measured 2.5e-3 -> 1.0e-3)
  - 2 ranks give the one-rank jump and capillary number (1e-8 relative), 32 across to t = 0.1
  - stiffness, 32 across to t = 0.5: at 10x the explicit capillary limit stable with the jump within
    5% (measured -1.4%; CSF goes unstable at 4x), at 20x unstable and reported (step, phase, cause)
  - walls (sessile_droplet_2d, Young's law through the walls' energy at the interface): a 120-degree
    wall draws a 90-degree cap to within 3 degrees of 120 by t = 1.5 (measured 117.41), the cap's
    radius within 3%; 2 ranks give the one-rank angle (32 per unit, t = 0.2). Wetting walls (60
    degrees) and neutral ones go unstable (README "Two fluids"): not asserted
  - bad input: multiphase.surface_tension.smoothing outside 0 to 6 exits 2 naming the key
"""
import math, os, sys
from flowtest import check, droplet_stiffness, finish, run

isph, scenes = sys.argv[1], sys.argv[2]
deck = os.path.join(scenes, "droplet_2d.yaml")
PF = "multiphase.surface_tension.model=pairwise"


def droplet(n, end, np=None):
    dt = 0.5 * math.sqrt((1.0 / n) ** 3 / (2.0 * math.pi))
    code, r, err = run(isph, deck, [PF, f"resolution={n}", f"time.dt={dt!r}", f"time.end={end}"], np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"pairwise droplet {n} across to t = {end}{f' on {np} ranks' if np else ''} runs and is valid {err[-300:] if not ok else ''}")
    if not ok:
        return None
    e = r["error"]
    print(f"  {n} across, t = {end}: jump {e['laplace']['pressure_jump']:.5f} ({100 * e['laplace']['relative_error']:+.2f}%), "
          f"capillary number {e['capillary_number']:.3e}, Poisson {r['solver']['poisson']['iterations']['mean']:.2f} iterations, "
          f"lambda {r['multiphase']['pairwise']['lambda']:.4f}, s {r['multiphase']['pairwise']['strength']:.5f}")
    return e


runs = {n: droplet(n, 0.5) for n in (32, 64)}
if all(runs.values()):
    e64 = runs[64]["laplace"]["relative_error"]
    check(abs(e64) < 0.03, f"64 across: the jump within 3% of sigma / R ({100 * e64:+.2f}%)")
    ca = {n: e["capillary_number"] for n, e in runs.items()}
    check(ca[64] < ca[32], f"spurious currents shrink from 32 to 64 across ({ca[32]:.3e} -> {ca[64]:.3e})")

one, two = droplet(32, 0.1), droplet(32, 0.1, np=2)
if one and two:
    dj = abs(two["laplace"]["pressure_jump"] / one["laplace"]["pressure_jump"] - 1.0)
    dc = abs(two["capillary_number"] / one["capillary_number"] - 1.0)
    check(dj < 1e-8 and dc < 1e-8, f"2 ranks: the one-rank jump ({dj:.1e}) and capillary number ({dc:.1e}) to 1e-8")

# stiffness: the smoothed stress lifts the explicit capillary limit (CSF: stable at 3x, unstable at 4x)
limit = math.sqrt((1.0 / 32) ** 3 / (2.0 * math.pi))
droplet_stiffness(isph, deck, [PF, "resolution=32", "time.end=0.5"], ("10x", 10.0 * limit), ("20x", 20.0 * limit))

sessile = os.path.join(scenes, "sessile_droplet_2d.yaml")
code, r, err = run(isph, sessile, [PF, "walls.contact_angle=120", "droplet.initial_angle=90"])
ok = code == 0 and r is not None and r["valid"]
check(ok, f"sessile, pairwise, 120-degree walls from 90 to t = 1.5: runs and is valid {err[-300:] if not ok else ''}")
if ok:
    a = r["error"]["contact_angle"]
    print(f"  sessile 120 from 90, t = 1.5: {a['measured_degrees']:.2f} degrees, cap radius {100 * a['cap_radius_relative_error']:+.2f}%, "
          f"wall strength {r['multiphase']['pairwise']['wall_strength']:.5f}")
    check(abs(a["measured_degrees"] - 120.0) < 3.0, f"the angle within 3 degrees of 120 ({a['measured_degrees']:.2f})")
    check(abs(a["cap_radius_relative_error"]) < 0.03, f"the cap's radius within 3% ({100 * a['cap_radius_relative_error']:+.2f}%)")
short = [PF, "walls.contact_angle=120", "droplet.initial_angle=90", "resolution=32", "time.dt=0.0016", "time.end=0.2"]
one, two = (run(isph, sessile, short, np=np) for np in (None, 2))
if all(x[0] == 0 and x[1] for x in (one, two)):
    m1, m2 = (x[1]["error"]["contact_angle"]["measured_degrees"] for x in (one, two))
    check(abs(m2 / m1 - 1.0) < 1e-8, f"sessile, pairwise, 2 ranks: the one-rank angle ({m1:.9f} / {m2:.9f})")
else:
    check(False, f"sessile, pairwise, 32 per unit on 1 and 2 ranks run ({one[2][-200:]} {two[2][-200:]})")

for value in ("-1", "7"):
    code, r, err = run(isph, deck, [PF, "resolution=32", f"multiphase.surface_tension.smoothing={value}"])
    says = "multiphase.surface_tension.smoothing must be 0 to 6"
    check(code == 2 and says in err, f"smoothing={value}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")

finish("test_pairwise")
