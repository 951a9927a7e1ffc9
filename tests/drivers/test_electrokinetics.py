# SPDX-License-Identifier: BSD-3-Clause
"""Electrokinetics (issue: electrokinetic flow). Scene pb_wall_1d: the electric double layer of a
charged wall, the nonlinear Poisson-Boltzmann equation by Newton's method, against Gouy-Chapman.
Scene eof_channel_2d: electro-osmotic flow in a slit, against the Debye-Hueckel profile.

usage: test_electrokinetics.py ISPH SCENES_DIR
pb_wall_1d:
  - zeta = 1 thermal voltage (near-linear) at 2, 4 and 8 particles per Debye length, and zeta = 4
    (nonlinear: the layer's steepest length is lambda_D / cosh(zeta/2) = lambda_D / 3.8) at 8, 16
    and 32, kappa H = 20: spatial order of the relative L2 error >= 1.8 between each pair, Newton
    converged in <= 8 iterations, its updates falling at least quadratically at the end
  - charged walls (Neumann): the surface charge of zeta = 4 by Grahame's relation gives that
    zeta's layer, order >= 1.8 from 8 to 16 per Debye length
  - the Debye-Hueckel model against its own exponential layer: order >= 1.8, one Newton step and
    corrections at the linear solver's tolerance
  - 2 and 4 ranks give the one-rank potential (error equal to 1e-8 relative)
  - a Newton that cannot converge in its iterations is a failure (exit 1, the report says why)
  - units: si: 1 mM of a 1:1 salt at 25 C has lambda_D = 9.62 nm; the zeta = 4 layer given in
    volts and metres has the thermal-unit run's error (1e-6)
  - zeta patches: one over the whole wall is the uniform wall (mean potential to 1e-12), half a
    wall runs alike on 2 ranks; a patch off the wall, or on no wall, exits 2 naming it
  - bad input exits 2 naming the key (a zero Debye length, a negative concentration, ...)
  - a scene without the pieces reports no electrokinetics or species section, their phases 0
eof_channel_2d (fixed particles, backward Euler at CFL 2 to the steady state, unless said):
  - kappa H = 10 at 20, 40, 80 across: order >= 1.8, relative L2 error < 1% at 40 across; the
    same with Lagrangian particles (the deck as shipped: the layer's potential solved every step)
  - electro-osmotic plus pressure-driven flow (body force): error < 1% at 40 across; the same
    slit in SI units (1 um, 0.01 mM, -25.7 mV, 100 V/cm): eps zeta E / mu and error < 1%
  - thin layers (kappa H = 50, 2 particles per Debye length): the core's mean velocity within
    0.1% of the Helmholtz-Smoluchowski velocity, the profile within 1%
  - 2 and 4 ranks give the one-rank error (1e-8 relative); Lagrangian on 2 ranks (1e-6: Newton
    starts afresh after each migration, its tolerance 1e-10)
eof_patterned_2d (zeta = -cos(pi x) on both walls, Stokes cells, as shipped: kappa H = 50):
  - the stream function within 3% of the thin-layer solution to first order in lambda (0.5%
    measured), on 1 and 2 ranks alike (1e-8); the leading order's error halves with lambda
    (kappa H = 25 -> 50: first order in lambda, the thin-layer limit)
  - a wavelength that does not tile the periodic length exits 2 naming the key
mixing_channel_2d (alternating patches, opposite across the channel; a passive species, to t = 2):
  - the species' mass is conserved (zero-flux walls: relative change < 1e-5), the mixing index
    grows monotonically in time and with the field (E = 0.5 < 1), on 1, 2 and 4 ranks alike (1e-8)
  - a species with moving particles, or a negative diffusivity, exits 2 naming the key
"""
import math, os, sys, tempfile
from flowtest import check, finish, order, run

isph, scenes = sys.argv[1], sys.argv[2]
deck = os.path.join(scenes, "pb_wall_1d.yaml")
eof = os.path.join(scenes, "eof_channel_2d.yaml")
resolutions = {1.0: (40, 80, 160), 4.0: (160, 320, 640)}  # lambda_D / dx = 2, 4, 8 and 8, 16, 32


def solve(sets, np=None):
    code, r, err = run(isph, deck, sets, np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"{' '.join(sets)}{f' on {np} ranks' if np else ''} runs, Newton converges {err[-300:] if not ok else ''}")
    return r if ok else None


for zeta in (1.0, 4.0):
    errs = {}
    for res in resolutions[zeta]:
        r = solve([f"resolution={res}", f"electrokinetics.zeta.lower={zeta}"])
        if not r:
            continue
        e, n = r["error"]["potential_l2_relative"], r["newton"]
        errs[res] = e
        print(f"  zeta {zeta:g}, {res} across (lambda/dx {r['debye_length_over_dx']:g}): error {e:.4e} (max {r['error']['potential_max']:.3e}), "
              f"Newton {n['iterations']} iterations, {n['linear_iterations']} linear, updates {', '.join(f'{u:.1e}' for u in n['update_history'])}")
        check(n["iterations"] <= 8, f"zeta {zeta:g}, {res} across: Newton in {n['iterations']} <= 8 iterations")
        u = n["update_history"]
        check(len(u) >= 3 and u[-1] <= max(u[-2] ** 2, 1e-12) * 10, f"zeta {zeta:g}, {res} across: the last updates fall quadratically ({u[-2]:.1e} -> {u[-1]:.1e})")
    if len(errs) == 3:
        a, b, c = resolutions[zeta]
        p1, p2 = order(errs[a], errs[b], a, b), order(errs[b], errs[c], b, c)
        check(p1 >= 1.8 and p2 >= 1.8, f"zeta {zeta:g}: spatial order {p1:.2f} ({a} -> {b}), {p2:.2f} ({b} -> {c}) >= 1.8")

sigma = 2.0 * math.sinh(2.0)  # Grahame: the charge of a zeta = 4 layer
charged = {}
for res in (160, 320):
    r = solve([f"resolution={res}", "electrokinetics.walls=charge", f"electrokinetics.charge.lower={sigma!r}"])
    if r:
        charged[res] = r["error"]["potential_l2_relative"]
        print(f"  charge {sigma:.4f}, {res} across: zeta {r['zeta']:.6f}, error {charged[res]:.4e}, Newton {r['newton']['iterations']} iterations")
        check(abs(r["zeta"] - 4.0) < 1e-9, f"charged wall: Grahame's zeta {r['zeta']:.9f} = 4")
if len(charged) == 2:
    p = order(charged[160], charged[320], 160, 320)
    check(p >= 1.8, f"charged wall: spatial order {p:.2f} (160 -> 320) >= 1.8")

dh = {}
for res in (80, 160):
    r = solve([f"resolution={res}", "electrokinetics.model=debye_huckel"])
    if r:
        n = r["newton"]
        dh[res] = r["error"]["potential_l2_relative"]
        print(f"  Debye-Hueckel, {res} across: error {dh[res]:.4e}, Newton {n['iterations']} iterations")
        # a linear problem: one solve, then an update at the linear solver's tolerance (1e-10 relative), maybe one more
        check(n["iterations"] <= 3 and n["update_history"][1] < 1e-8,
              f"Debye-Hueckel: one Newton step and corrections below 1e-8 ({n['iterations']} iterations, second update {n['update_history'][1]:.1e})")
if len(dh) == 2:
    p = order(dh[80], dh[160], 80, 160)
    check(p >= 1.8, f"Debye-Hueckel: spatial order {p:.2f} (80 -> 160) >= 1.8")

base = {}
for np in (None, 2, 4):
    r = solve(["resolution=80", "electrokinetics.zeta.lower=4"], np=np)
    base[np] = r["error"]["potential_l2_relative"] if r else float("nan")
for np in (2, 4):
    diff = abs(base[np] - base[None]) / base[None]
    check(diff < 1e-8, f"{np} ranks: error {base[np]:.10e} vs one rank {base[None]:.10e} (relative {diff:.1e} < 1e-8)")

# SI units: 1 mM of a 1:1 salt in water at 25 C has lambda_D = 9.62 nm (0.304 nm / sqrt(I / M));
# the same layer in SI (zeta = 4 k_B T / e in volts, a strip of 20 lambda_D in metres) gives the
# thermal-unit run's error
kT_e = 1.380649e-23 * 298.15 / 1.602176634e-19
code, r, err = run(isph, deck, ["electrokinetics.units=si", "electrokinetics.electrolyte.concentration=1"])
check(code == 0 and r is not None and abs(r["debye_length"] - 9.62e-9) < 0.01 * 9.62e-9 and abs(r["thermal_voltage"] - kT_e) < 1e-12,
      f"units si, 1 mM: Debye length {r['debye_length'] if r else float('nan'):.4e} m (9.62e-9 within 1%), thermal voltage {r['thermal_voltage'] if r else 0:.6f} V")
if r:
    lam = r["debye_length"]
    code, r2, err = run(isph, deck, ["electrokinetics.units=si", "electrokinetics.electrolyte.concentration=1", f"strip.height={20 * lam!r}",
                                     f"electrokinetics.zeta.lower={4 * kT_e!r}"])
    ok = code == 0 and r2 is not None and r2["valid"]
    d = abs(r2["error"]["potential_l2_relative"] - base[None]) / base[None] if ok else float("nan")
    check(ok and d < 1e-6, f"units si: the zeta = 4 layer in metres and volts has the thermal-unit error ({d:.1e} relative) {err[-200:] if not ok else ''}")
code, _, err = run(isph, deck, ["electrokinetics.units=si", "electrokinetics.electrolyte.concentration=-1"])
check(code == 2 and "electrokinetics.electrolyte.concentration must be > 0" in err, f"a negative concentration: exit {code} (2) {err[-200:]}")

# zeta patches (electrokinetics.zeta.patches, maps: a deck file): one over the whole wall is the
# uniform wall; half a wall runs, on 2 ranks alike; a patch off the wall exits 2 naming it
tmp = tempfile.mkdtemp()


def patch_deck(name, frm, to, wall="lower"):
    path = os.path.join(tmp, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"isph:\n  scene: pb_wall_1d\n  resolution: 80\n  electrokinetics:\n    zeta:\n      lower: 1.0\n      patches:\n"
                f"        a:\n          wall: {wall}\n          from: {frm}\n          to: {to}\n          zeta: 4.0\n")
    return path


means = {}
for name, frm, to, np in (("whole", 0.0, 0.25, None), ("half", 0.0, 0.125, None), ("half", 0.0, 0.125, 2)):
    code, r, err = run(isph, patch_deck(name, frm, to), [], np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"a zeta patch on [{frm}, {to}){f' on {np} ranks' if np else ''} runs {err[-200:] if not ok else ''}")
    means[(name, np)] = r["error"]["potential_mean"] if ok else float("nan")
code, r, _ = run(isph, deck, ["resolution=80", "electrokinetics.zeta.lower=4"])
uniform4 = r["error"]["potential_mean"] if r else float("nan")
check(abs(means[("whole", None)] - uniform4) < 1e-12 * uniform4, f"a patch of 4 over the whole wall is the uniform wall of 4: mean {means[('whole', None)]:.12f} vs {uniform4:.12f}")
check(uniform4 > means[("half", None)] > means[("whole", None)] * 0.3, f"half a wall at 4: mean {means[('half', None)]:.6f} between")
check(abs(means[("half", 2)] - means[("half", None)]) < 1e-10 * means[("half", None)], "half a wall at 4: 2 ranks as one")
for name, frm, to, says in (("outside", -0.1, 0.125, "lies outside the wall"), ("past", 0.1, 0.3, "lies outside the wall")):
    code, _, err = run(isph, patch_deck(name, frm, to), [])
    check(code == 2 and "electrokinetics.zeta.patches.a" in err and says in err, f"a patch on [{frm}, {to}): exit {code} (2), names it {err[-200:]}")
code, _, err = run(isph, patch_deck("middle", 0.0, 0.1, wall="middle"), [])
check(code == 2 and "electrokinetics.zeta.patches.a.wall' must be lower or upper" in err, f"a patch on no wall: exit {code} (2) {err[-200:]}")

code, r, err = run(isph, deck, ["resolution=40", "electrokinetics.zeta.lower=8", "electrokinetics.newton.max_iterations=2"])
check(code == 1 and r is not None and not r["valid"] and "did not converge" in r["newton"].get("failure", ""),
      f"a Newton short of iterations fails (exit {code}): {r['newton'].get('failure', '') if r else err[-200:]}")

for sets, says in ((["electrokinetics.debye_length=0"], "electrokinetics.debye_length must be > 0"),
                   (["electrokinetics.model=linear"], "electrokinetics.model must be"),
                   (["electrokinetics.zeta.lower=100"], "electrokinetics.zeta.lower must be finite"),
                   (["electrokinetics.newton.tolerance=-1"], "electrokinetics.newton.tolerance must be > 0")):
    code, _, err = run(isph, deck, sets)
    check(code == 2 and says in err, f"{sets[0]}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")
steady = ["progress.every=0", "particles.move=fixed", "time.cfl=2", "time.theta=1"]


def flow(sets, np=None, label=""):
    code, r, err = run(isph, eof, sets, np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"eof_channel_2d {label or ' '.join(sets)}{f' on {np} ranks' if np else ''} runs {err[-300:] if not ok else ''}")
    if not ok:
        return None
    e = r["error"]
    print(f"  eof {label or ' '.join(sets)}: error {e['velocity_rms_relative']:.4e}, core {e.get('core_velocity', float('nan')):.6f} "
          f"(slip {e.get('slip_velocity', float('nan')):g}), {r['steps']} steps, Newton {r['electrokinetics']['newton']['iterations_mean']:.2f} per solve, "
          f"{r['time']['total_s']:.2f} s")
    return e


eo = {}
for res in (20, 40, 80):
    e = flow(steady + [f"resolution={res}"], label=f"{res} across")
    eo[res] = e["velocity_rms_relative"] if e else float("nan")
p1, p2 = order(eo[20], eo[40], 20, 40), order(eo[40], eo[80], 40, 80)
check(p1 >= 1.8 and p2 >= 1.8, f"eof kappa H = 10: order {p1:.2f} (20 -> 40), {p2:.2f} (40 -> 80) >= 1.8")
check(eo[40] < 0.01, f"eof kappa H = 10, 40 across: error {eo[40]:.3e} < 1%")
e = flow(["progress.every=0"], label="Lagrangian, 40 across")
check(e is not None and e["velocity_rms_relative"] < 0.01, f"eof Lagrangian 40 across: error < 1%")
e = flow(steady + ["flow.body_force=8"], label="with a pressure gradient")
check(e is not None and e["velocity_rms_relative"] < 0.01, f"eof + Poiseuille 40 across: error < 1%")
e = flow(steady + ["resolution=100", "channel.length=0.1", "electrokinetics.debye_length=0.02"], label="kappa H = 50")
if e:
    core = e["core_velocity"] / e["slip_velocity"]
    check(abs(core - 1.0) < 1e-3 and e["velocity_rms_relative"] < 0.01,
          f"thin layers: core velocity {core:.6f} of Helmholtz-Smoluchowski's (within 0.1%), profile error {e['velocity_rms_relative']:.3e} < 1%")
# SI: 0.01 mM of a 1:1 salt in water (lambda_D = 96 nm) in a 1 um slit (kappa H = 10.4), zeta = -25.69 mV, E = 100 V/cm
si = ["electrokinetics.units=si", "electrokinetics.electrolyte.concentration=0.01", "channel.width=1e-6", "fluid.viscosity=8.93e-7", "fluid.density=997",
      "electrokinetics.zeta.lower=-0.025693", "electrokinetics.zeta.upper=-0.025693", "electrokinetics.field.x=1e4", "time.end=1.5e-6", "time.dt=5e-8"]
e = flow(steady[:2] + ["time.theta=1"] + si, label="SI, 1 um slit")
hs = 78.5 * 8.8541878128e-12 * 0.025693 * 1e4 / (8.93e-7 * 997)
check(e is not None and abs(e["slip_velocity"] - hs) < 1e-6 * hs and e["velocity_rms_relative"] < 0.01,
      f"SI slit: Helmholtz-Smoluchowski {e['slip_velocity'] if e else 0:.6e} m/s = eps zeta E / mu {hs:.6e}, profile error < 1%")
for np in (2, 4):
    e = flow(steady, np=np, label="40 across")
    diff = abs(e["velocity_rms_relative"] - eo[40]) / eo[40] if e else float("nan")
    check(diff < 1e-8, f"eof {np} ranks: error {e['velocity_rms_relative'] if e else float('nan'):.10e} vs one rank {eo[40]:.10e} ({diff:.1e} < 1e-8)")
lag = {np: flow(["progress.every=0", "resolution=20"], np=np, label="Lagrangian, 20 across") for np in (None, 2)}
if all(lag.values()):
    diff = abs(lag[2]["velocity_rms_relative"] - lag[None]["velocity_rms_relative"]) / lag[None]["velocity_rms_relative"]
    check(diff < 1e-6, f"eof Lagrangian 2 ranks: relative difference {diff:.1e} < 1e-6")
for sets, says in ((["electrokinetics.permittivity=0"], "electrokinetics.permittivity must be > 0"),
                   (["electrokinetics.field.x=0", "electrokinetics.zeta.lower=0", "electrokinetics.zeta.upper=0"], "nothing drives the flow")):
    code, _, err = run(isph, eof, sets)
    check(code == 2 and says in err, f"eof {sets[0]}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")
patterned = os.path.join(scenes, "eof_patterned_2d.yaml")
cells = {}
for lam, res, np in ((0.04, 50, None), (0.02, 100, None), (0.02, 100, 2)):
    code, r, err = run(isph, patterned, ["progress.every=0", f"resolution={res}", f"electrokinetics.debye_length={lam}"], np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"eof_patterned_2d lambda {lam}, {res} across{f' on {np} ranks' if np else ''} runs {err[-300:] if not ok else ''}")
    if ok:
        e = r["error"]
        cells[(lam, np)] = e
        print(f"  cells, lambda {lam} ({res} across{f', {np} ranks' if np else ''}): stream function {e['stream_function_relative']:.4e} (leading order "
              f"{e['stream_function_relative_leading_order']:.4e}), core velocity {e['core_velocity_relative']:.4e}, {r['time']['total_s']:.1f} s")
if (0.02, None) in cells:
    e = cells[(0.02, None)]
    check(e["stream_function_relative"] < 0.03, f"Ajdari's cells, kappa H = 50: stream function {e['stream_function_relative']:.3e} within 3%")
if (0.04, None) in cells and (0.02, None) in cells:
    p = order(cells[(0.04, None)]["stream_function_relative_leading_order"], cells[(0.02, None)]["stream_function_relative_leading_order"], 25, 50)
    check(p >= 0.8, f"the leading-order thin-layer error falls as lambda^{p:.2f} (>= 0.8: the thin-layer limit)")
if (0.02, 2) in cells and (0.02, None) in cells:
    a, b = cells[(0.02, 2)]["stream_function_relative"], cells[(0.02, None)]["stream_function_relative"]
    check(abs(a - b) / b < 1e-8, f"cells on 2 ranks: {a:.10e} vs {b:.10e}")
code, _, err = run(isph, patterned, ["electrokinetics.zeta.wavelength=0.7"])
check(code == 2 and "electrokinetics.zeta.wavelength" in err, f"a wavelength that does not tile the length: exit {code} (2) {err[-200:]}")
mixing = os.path.join(scenes, "mixing_channel_2d.yaml")
mix = {}
for E, np in ((1.0, None), (0.5, None), (1.0, 2), (1.0, 4)):
    code, r, err = run(isph, mixing, ["progress.every=0", "time.end=2", f"electrokinetics.field.x={E}"], np=np)
    ok = code == 0 and r is not None and r["valid"]
    check(ok, f"mixing_channel_2d E = {E}{f' on {np} ranks' if np else ''} runs {err[-300:] if not ok else ''}")
    if not ok:
        continue
    sp = r["species"]
    mix[(E, np)] = sp["mixing_index"]
    hist = [sp["history"][k]["mixing_index"] for k in sorted(sp["history"], key=int)]
    print(f"  mixing E = {E}{f', {np} ranks' if np else ''}: index {sp['mixing_index']:.6f} (history {', '.join(f'{m:.3f}' for m in hist)}), "
          f"mass change {sp['mass_relative_change']:.1e}, species iterations {sp['iterations']['mean']:.1f}, {r['time']['total_s']:.1f} s")
    if np is None:
        check(abs(sp["mass_relative_change"]) < 1e-5, f"mixing E = {E}: the species' mass is conserved ({sp['mass_relative_change']:.1e})")
        check(all(b > a for a, b in zip(hist, hist[1:])), f"mixing E = {E}: the index grows in time")
if (1.0, None) in mix and (0.5, None) in mix:
    check(mix[(1.0, None)] > mix[(0.5, None)], f"a stronger field mixes more: {mix[(1.0, None)]:.3f} (E = 1) > {mix[(0.5, None)]:.3f} (E = 0.5)")
for np in (2, 4):
    if (1.0, np) in mix and (1.0, None) in mix:
        d = abs(mix[(1.0, np)] - mix[(1.0, None)]) / mix[(1.0, None)]
        check(d < 1e-8, f"mixing on {np} ranks: {mix[(1.0, np)]:.12f} vs {mix[(1.0, None)]:.12f} ({d:.1e} < 1e-8)")
for sets, says in ((["particles.move=lagrangian"], "species: a passive species needs particles.move: fixed"),
                   (["species.diffusivity=-1"], "species.diffusivity must be > 0")):
    code, _, err = run(isph, mixing, sets)
    check(code == 2 and says in err, f"mixing {sets[0]}: exit {code} (2), says '{says}' {'' if says in err else err[-200:]}")
code, r, err = run(isph, os.path.join(scenes, "poiseuille_2d.yaml"), ["progress.every=0", "time.end=0.05", "resolution=20"])
ph = r["time"]["phases"] if r else {}
check(code == 0 and "electrokinetics" not in r and "species" not in r and ph["electrokinetics"]["max"] == 0.0 and ph["species"]["max"] == 0.0,
      "a scene without the pieces: no electrokinetics or species section, their phases 0")
finish("electrokinetics")
