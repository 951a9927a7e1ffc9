#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Stiff and extreme Taylor-Green cases: each stays bounded and accurate within the stated bound,
or stops with a clear diagnosis. All on [0, 2 pi]^2 (or its SI rescaling) at resolution 32."""
import math, sys
from flowtest import check, finish, run

isph, deck = sys.argv[1], sys.argv[2]
base = ["resolution=32", "progress.every=0"]


def case(name, sets):
    code, rep, err = run(isph, deck, base + sets)
    ok = code == 0 and rep is not None and rep["valid"]
    check(ok, f"{name}: runs and is valid {err[-200:] if not ok else ''}")
    return rep if ok else None


# 1. Re = 0.01 at dt = 101x the explicit viscous limit, Crank-Nicolson: z = 2 nu k^2 dt = 2.2 gives
#    the smooth mode the amplification (1 - z/2) / (1 + z/2) = -0.048 per step (exact e^-z = 0.11):
#    bounded, monotone, and equal to what the time discretisation predicts
rep = case("Re 0.01, 101x explicit limit", ["flow.amplitude=0.01", "time.dt=1.1", "time.end=2.2"])
if rep:
    z = 2.2
    predicted = abs(((1 - z / 2) / (1 + z / 2)) ** 2 - math.exp(-2 * z)) / math.exp(-2 * z)
    e = rep["error"]["velocity_rms_relative"]
    check(rep["dt_over_explicit_viscous_limit"] >= 100 and rep["energy"]["monotone_decay"], "dt >= 100x, kinetic energy monotone")
    check(abs(e - predicted) < 0.1, f"error {e:.3f} is Crank-Nicolson's own {predicted:.3f} (within 0.1): the space and splitting errors are small")
# 2. advective CFL 1.5
rep = case("CFL 1.5", ["time.cfl=1.5"])
if rep:
    check(rep["cfl"] >= 1.0 and rep["error"]["velocity_rms_relative"] < 0.15, f"CFL {rep['cfl']:.2f}: relative error {rep['error']['velocity_rms_relative']:.3e} < 0.15")
# 3. disordered start, 0.5 spacings, without shifting and with the deck's (0.05)
unshifted = ["shifting.coefficient=0"]
rep = case("perturbation 0.5", ["perturbation=0.5"] + unshifted)
rep_s = case("perturbation 0.5 with shifting", ["perturbation=0.5", "shifting.coefficient=0.05"])
if rep and rep_s:
    e, es = rep["error"]["velocity_rms_relative"], rep_s["error"]["velocity_rms_relative"]
    check(e < 0.03 and es < 0.03, f"disordered start: relative error {e:.3e} without, {es:.3e} with shifting (< 0.03)")
# 4. Re = 1000 to t = 10: without shifting the particles cluster and the run stops with a
#    diagnosis; with shifting (the deck's) it stays bounded and accurate
code, rep, err = run(isph, deck, base + ["fluid.viscosity=0.001", "time.end=10"] + unshifted)
check(code == 0 or (code == 1 and rep is not None and rep.get("failure", "").startswith("step ")),
      f"Re 1000 without shifting: runs or stops with a diagnosis ({(rep or {}).get('failure', 'ran')})")
rep = case("Re 1000 to t = 10 with shifting", ["fluid.viscosity=0.001", "time.end=10", "shifting.coefficient=0.05"])
if rep:
    e = rep["error"]["velocity_rms_relative"]
    check(e < 0.05 and rep["energy"]["final"] <= 1.01 * rep["energy"]["initial"], f"Re 1000, t = 10: relative error {e:.3e} < 0.05, energy bounded")
#    the same shift as ALE particles: within 1.5x of the Lagrangian particles' error (2.2x while
#    the pressure did not follow the shift)
ale = case("Re 1000 to t = 10, ALE", ["fluid.viscosity=0.001", "time.end=10", "shifting.coefficient=0.05", "particles.move=ale"])
if rep and ale:
    e, ea = rep["error"]["velocity_rms_relative"], ale["error"]["velocity_rms_relative"]
    check(ea <= 1.5 * e, f"Re 1000, t = 10: ALE's error {ea:.3e} within 1.5x of the Lagrangian particles' {e:.3e} ({ea / e:.2f}x)")
# 5. SI magnitudes of the bead pack (nu = 9e-7 m^2/s, dx = 4e-5 m, rho = 997 kg/m^3) at Re = 1:
#    the same problem as the nondimensional one, so the same relative error
L, nu = 32 * 4e-5, 9e-7
k = 2 * math.pi / L
nd = case("nondimensional reference", [])
si = case("SI magnitudes", [f"domain.length={L!r}", f"fluid.viscosity={nu!r}", "fluid.density=997", f"flow.amplitude={nu * k!r}",
                            f"time.end={0.5 / (nu * k * k)!r}"])
if nd and si:
    a, b = nd["error"]["velocity_rms_relative"], si["error"]["velocity_rms_relative"]
    check(si["steps"] == nd["steps"] and abs(a - b) <= 1e-6 * a, f"SI run: relative error {b:.10e} equals the nondimensional {a:.10e} to 1e-6")
finish("extreme")
