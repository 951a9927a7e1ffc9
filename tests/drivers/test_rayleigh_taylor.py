# SPDX-License-Identifier: BSD-3-Clause
"""Two fluids, the heavy one on top. Scene rayleigh_taylor_2d: rho 3 over rho 1 (Atwood 0.5) in
[0, 1] x [0, 2] (free-slip sides, no-slip floor and lid), g = 1, nu = 0.002 both, no surface
tension, the flat interface moving in the inviscid linear mode at 0.005 cos(2 pi x) at t = 0.

usage: test_rayleigh_taylor.py ISPH SCENES_DIR
  - 48 across to t = 2.5: the run is healthy, the growth rate fitted while 0.01 < a and k a < 0.5
    within 10% of linear theory's sqrt(A g k + nu^2 k^4) - nu k^2 = 1.6953 (measured 1.6104, -5.0%;
    64 across -6.4%: README "Two fluids"), the spike below and the bubble above the interface's
    level
  - 2 ranks give the one-rank growth (32 across, t = 0.5: 1e-8 relative)
  - bad input exits 2 naming the key: the upper fluid lighter than the lower, no gravity, a zero
    perturbation
"""
import os, sys
from flowtest import check, finish, run

isph, scenes = sys.argv[1], sys.argv[2]
deck = os.path.join(scenes, "rayleigh_taylor_2d.yaml")


def rt(sets, np=None, label=""):
    code, r, err = run(isph, deck, list(sets), np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"Rayleigh-Taylor {label} runs and is valid {err[-300:] if not ok else ''}")
    if not ok:
        return None
    g = r["error"]["rayleigh_taylor"]
    print(f"  {label}: growth rate {g.get('growth_rate', float('nan')):.4f} (theory {g['growth_rate_theory']:.4f}) over "
          f"[{g.get('fit_from', 0):.3f}, {g.get('fit_until', 0):.3f}], {int(g['fit_samples'])} samples; at t = {g['at_end']['time']:.2f}: "
          f"amplitude {g['at_end']['amplitude']:.4f}, spike tip {g['at_end']['spike_tip_y']:.4f}, bubble tip {g['at_end']['bubble_tip_y']:.4f}; "
          f"{r['steps']} steps, {r['time']['total_s']:.1f} s")
    return r


r = rt(["resolution=48"], label="48 across to t = 2.5")
if r:
    g = r["error"]["rayleigh_taylor"]
    check("growth_rate" in g and abs(g["growth_rate_relative_error"]) < 0.10,
          f"growth rate within 10% of linear theory ({100 * g.get('growth_rate_relative_error', float('nan')):+.2f}%)")
    check(g["at_end"]["spike_tip_y"] < 0.97 and g["at_end"]["bubble_tip_y"] > 1.03, "the heavy fluid falls in a spike, the light one rises in a bubble")

short = ["resolution=32", "time.end=0.5"]
one, two = rt(short, label="32 across, t = 0.5, 1 rank"), rt(short, np=2, label="32 across, t = 0.5, 2 ranks")
if one and two:
    a, b = (x["error"]["rayleigh_taylor"]["at_end"]["amplitude"] for x in (one, two))
    check(abs(a - b) <= 1e-8 * abs(a), f"2 ranks give the one-rank amplitude ({a!r} vs {b!r})")

for sets, says in [(["multiphase.second.density=0.5"], "must exceed fluid.density"), (["multiphase.gravity=0"], "multiphase.gravity must be > 0"),
                   (["perturbation.velocity=0"], "perturbation.velocity must be > 0")]:
    code, _, err = run(isph, deck, sets)
    check(code == 2 and says in err, f"{sets[0]}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")

finish("rayleigh_taylor")
