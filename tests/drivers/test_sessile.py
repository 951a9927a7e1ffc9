# SPDX-License-Identifier: BSD-3-Clause
"""Two fluids at a wall: the contact angle. Scene sessile_droplet_2d: a droplet with the area of a
half disc of R = 0.25 on the floor of a 1.5 x 0.625 box periodic along x, rho 1 and nu 0.2 both,
sigma 1, no gravity, 64 per unit length; it relaxes to the circular cap of the prescribed angle.

usage: test_sessile.py ISPH SCENES_DIR
  - 120 degrees from the half disc (90) to t = 1.5: the angle of the circle fitted to the interface
    within 3 degrees of 120 (120.63), the cap's radius within 3% of the 120-degree cap's, the
    droplet's area within 2%
  - 60 degrees from a 45-degree cap to t = 1.5: within 3 degrees of 60 (59.64)
  - 2 ranks give the one-rank angle (32 per unit length, t = 0.1: 1e-8 relative)
  - bad input exits 2 naming the key: contact angles 0 and 180, an initial angle of -5, a droplet
    whose cap would not fit, no surface tension
Spreading from 90 to 60 stops short (63.4 at t = 1.5, 63.2 at t = 6): not asserted (README "Two fluids").
"""
import os, sys
from flowtest import check, finish, run

isph, scenes = sys.argv[1], sys.argv[2]
deck = os.path.join(scenes, "sessile_droplet_2d.yaml")


def sessile(sets, np=None, label=""):
    code, r, err = run(isph, deck, list(sets), np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"sessile droplet {label} runs and is valid {err[-300:] if not ok else ''}")
    if not ok:
        return None
    a = r["error"]["contact_angle"]
    print(f"  {label}: angle {a['measured_degrees']:.3f} (prescribed {a['prescribed_degrees']}), cap radius {a['cap_radius']:.4f} "
          f"({100 * a['cap_radius_relative_error']:+.2f}%), fit deviation {a['fit_max_deviation_over_dx']:.2f} dx, "
          f"area {100 * r['multiphase']['second_fluid']['volume_relative_change']:+.2f}%, max speed {r['error']['max_speed']:.3e}, "
          f"{r['steps']} steps, {r['time']['total_s']:.1f} s")
    return r


r = sessile(["walls.contact_angle=120"], label="120 from 90")
if r:
    a = r["error"]["contact_angle"]
    check(abs(a["error_degrees"]) < 3.0, f"120 degrees: measured {a['measured_degrees']:.3f} within 3 degrees")
    check(abs(a["cap_radius_relative_error"]) < 0.03, f"the cap's radius within 3% of the 120-degree cap's ({100 * a['cap_radius_relative_error']:+.2f}%)")
    check(abs(r["multiphase"]["second_fluid"]["volume_relative_change"]) < 0.02, "the droplet's area within 2%")

r = sessile(["droplet.initial_angle=45"], label="60 from 45")
if r:
    a = r["error"]["contact_angle"]
    check(abs(a["error_degrees"]) < 3.0, f"60 degrees: measured {a['measured_degrees']:.3f} within 3 degrees")

short = ["resolution=32", "time.dt=0.002", "time.end=0.1", "walls.contact_angle=120"]
one, two = sessile(short, label="32, t = 0.1, 1 rank"), sessile(short, np=2, label="32, t = 0.1, 2 ranks")
if one and two:
    a, b = (x["error"]["contact_angle"]["measured_degrees"] for x in (one, two))
    check(abs(a - b) <= 1e-8 * abs(a), f"2 ranks give the one-rank angle ({a!r} vs {b!r})")

for sets, says in [(["walls.contact_angle=0"], "walls.contact_angle must be in (0, 180)"), (["walls.contact_angle=180"], "walls.contact_angle must be in (0, 180)"),
                   (["droplet.initial_angle=-5"], "droplet.initial_angle must be in (0, 180)"), (["droplet.radius=0.6"], "droplet.radius must leave"),
                   (["multiphase.surface_tension.coefficient=0"], "multiphase.surface_tension.coefficient must be > 0")]:
    code, _, err = run(isph, deck, sets)
    check(code == 2 and says in err, f"{sets[0]}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")

finish("sessile")
