#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""2D Taylor-Green (Re = 1) through the isph driver. Modes:
  convergence  velocity error order >= 1.8 over resolutions 32, 64, 128 at fixed CFL (the deck's
               Lagrangian particles, shifting 0.05)
  ranks        the same run at np = 1, 2, 4 gives the same error to 1e-6 relative
  stiff        Re = 0.01 at dt >= 50x the explicit viscous limit: stable, kinetic energy decays
               monotonically; halving dt (time error dominating) cuts the error >= 3x
  mls          MLS operators of order 4: velocity error order >= 3.5 over 24, 32, 48 at dt = 0.002,
               10x below the corrected SPH operators' error at 48, the same at np = 1 and 2
  ale          ALE particles: order >= 1.8 over 32 -> 128 with shifting 0.3; Re 100 (unit box, t = 2,
               64 per side, shifting 0.05): error at cfl 1 within 2x and at cfl 2 within 4x of
               cfl 0.25's, below the Lagrangian particles' at cfl 1; np = 2 and 4 equal np = 1; the
               deck's default particle motion runs Re 100 to t = 2 at 25 and 50 per side (order
               >= 1.5 between them), where Lagrangian particles without shifting stop with a diagnosis"""
import sys
from flowtest import check, finish, order, run, sweep, velocity_errors

isph, deck, mode = sys.argv[1], sys.argv[2], sys.argv[3]

if mode == "convergence":
    errors = velocity_errors(sweep(isph, deck, (32, 64, 128), ["progress.every=0"], "sph"))  # the deck: cfl 0.25, t = 0.5
    if len(errors) == 3:
        o1, o2, o = order(errors[32], errors[64], 32, 64), order(errors[64], errors[128], 64, 128), order(errors[32], errors[128], 32, 128)
        check(o >= 1.8, f"velocity error order {o:.2f} >= 1.8 over 32 -> 128 (pairwise {o1:.2f}, {o2:.2f})")
elif mode == "ranks":
    reports = {}
    for np in (1, 2, 4):
        code, rep, err = run(isph, deck, ["resolution=40", "time.end=0.2", "progress.every=0"], np=np)
        check(code == 0 and rep and rep["valid"] and rep["ranks"] == np, f"np={np} runs and is valid {err[-300:] if code else ''}")
        if rep:
            reports[np] = rep
    if 1 in reports:
        base = reports[1]["error"]["velocity_rms_relative"]
        for np in (2, 4):
            if np in reports:
                e = reports[np]["error"]["velocity_rms_relative"]
                check(abs(e - base) <= 1e-6 * base, f"np={np} error {e:.10e} equals np=1 {base:.10e} to 1e-6")
        check(reports[1]["neighbors"]["repartitions"] == 0, "one rank never repartitions")
        check(reports[1]["time"]["phases"]["migrate"]["max"] == 0 and reports[1]["time"]["phases"]["repartition"]["max"] == 0,
              "one rank spends no time in migrate or repartition")
elif mode == "stiff":
    # nu = 1, U = 0.01 (Re = 0.01), resolution 32: dt_explicit = 0.125 h^2 / nu = 0.0108
    base = ["resolution=32", "flow.amplitude=0.01", "fluid.viscosity=1.0", "progress.every=0"]
    code, big, err = run(isph, deck, base + ["time.dt=0.55", "time.end=1.1"])
    code2, half, err2 = run(isph, deck, base + ["time.dt=0.275", "time.end=1.1"])
    check(code == 0 and big and big["valid"], f"dt = 0.55 runs and is valid {err[-300:]}")
    check(code2 == 0 and half and half["valid"], f"dt = 0.275 runs and is valid {err2[-300:]}")
    if big and half:
        ratio = big["dt_over_explicit_viscous_limit"]
        check(ratio >= 50, f"dt is {ratio:.1f}x the explicit viscous limit (>= 50)")
        check(big["energy"]["monotone_decay"] and half["energy"]["monotone_decay"], "kinetic energy decays monotonically")
        e1, e2 = big["error"]["velocity_rms_relative"], half["error"]["velocity_rms_relative"]
        check(e1 < 0.5, f"bounded: relative velocity error {e1:.3e} < 0.5 at {ratio:.0f}x the explicit limit")
        check(e1 >= 3 * e2, f"halving dt cuts the error {e1 / e2:.2f}x (>= 3): {e1:.3e} -> {e2:.3e}")
elif mode == "mls":
    # MLS operators of order 4: spatial order >= 3.5 at a time step small enough for the time
    # error not to show (dt = 0.002 at every resolution: 0.004 already brings 32 -> 48 down to 3.4)
    # without shifting (2D Taylor-Green is stable at every order without it): its first-order field update would set the order
    mls4 = ["discretization.operators=mls", "discretization.order=4", "time.dt=0.002", "shifting.coefficient=0", "progress.every=0"]
    errors = velocity_errors(sweep(isph, deck, (24, 32, 48), mls4, "mls4", operators="mls4"))
    if len(errors) == 3:
        o = order(errors[24], errors[48], 24, 48)
        check(o >= 3.5, f"mls4 velocity error order {o:.2f} >= 3.5 over 24 -> 48 (pairwise {order(errors[24], errors[32], 24, 32):.2f}, "
              f"{order(errors[32], errors[48], 32, 48):.2f})")
    code, sph, err = run(isph, deck, ["time.dt=0.002", "shifting.coefficient=0", "progress.every=0", "resolution=48"])
    if sph and 48 in errors:
        e = sph["error"]["velocity_rms_relative"]
        check(errors[48] * 10 <= e, f"at 48 per side mls4's error {errors[48]:.3e} is at least 10x below sph_corrected's {e:.3e}")
    reports = {}
    for np in (1, 2):
        code, rep, err = run(isph, deck, mls4 + ["resolution=32", "time.end=0.1"], np=np)
        check(code == 0 and rep and rep["valid"], f"mls4 np={np} runs and is valid {err[-300:] if code else ''}")
        if rep:
            reports[np] = rep["error"]["velocity_rms_relative"]
    if len(reports) == 2:
        check(abs(reports[2] - reports[1]) <= 1e-6 * reports[1], f"mls4 np=2 error {reports[2]:.10e} equals np=1 {reports[1]:.10e} to 1e-6")
elif mode == "ale":
    # strong shifting (0.3): ALE particles keep the order, their fields moved by the velocity rows' relative advection
    errors = velocity_errors(sweep(isph, deck, (32, 64, 128), ["particles.move=ale", "shifting.coefficient=0.3", "progress.every=0"], "ale, shifting 0.3,"))
    if len(errors) == 3:
        o = order(errors[32], errors[128], 32, 128)
        check(o >= 1.8, f"ale velocity error order {o:.2f} >= 1.8 over 32 -> 128 with shifting 0.3")
    # large steps (the MLS/ALE issue's case at 64 per side): Re 100 in the unit box to t = 2, shifting 0.05
    re100 = ["domain.length=1", "fluid.viscosity=0.01", "time.end=2", "resolution=64", "shifting.coefficient=0.05", "progress.every=0"]
    ale = {}
    for cfl in (0.25, 1, 2):
        code, rep, err = run(isph, deck, re100 + ["particles.move=ale", f"time.cfl={cfl}"])
        check(code == 0 and rep and rep["valid"], f"ale Re 100 cfl {cfl} runs and is valid {err[-300:] if code else ''}")
        if rep:
            ale[cfl] = rep["error"]["velocity_rms_relative"]
            print(f"  ale, Re 100, cfl {cfl}: velocity_rms_relative {ale[cfl]:.4e}, {rep['steps']} steps")
    code, lag, err = run(isph, deck, re100 + ["particles.move=lagrangian", "time.cfl=1"])
    if len(ale) == 3:
        check(ale[1] <= 2 * ale[0.25], f"ale at cfl 1: error {ale[1]:.3e} within 2x of cfl 0.25's {ale[0.25]:.3e} ({ale[1] / ale[0.25]:.2f}x)")
        check(ale[2] <= 4 * ale[0.25], f"ale at cfl 2: error {ale[2]:.3e} within 4x of cfl 0.25's ({ale[2] / ale[0.25]:.2f}x)")
        if lag:
            e = lag["error"]["velocity_rms_relative"]
            check(ale[1] < e, f"at cfl 1 ale's error {ale[1]:.3e} is below the Lagrangian particles' {e:.3e} (their shifting's Taylor update)")
    reports = {}
    for np in (1, 2, 4):
        code, rep, err = run(isph, deck, ["resolution=40", "time.end=0.2", "particles.move=ale", "shifting.coefficient=0.1", "progress.every=0"], np=np)
        check(code == 0 and rep and rep["valid"], f"ale np={np} runs and is valid {err[-300:] if code else ''}")
        if rep:
            reports[np] = rep["error"]["velocity_rms_relative"]
    for np in (2, 4):
        if 1 in reports and np in reports:
            check(abs(reports[np] - reports[1]) <= 1e-6 * reports[1], f"ale np={np} error {reports[np]:.10e} equals np=1 {reports[1]:.10e} to 1e-6")
    # the default particle motion (the deck's: Lagrangian, shifting 0.05) on the Re 100 case, only its keys set
    case = ["domain.length=1", "fluid.viscosity=0.01", "time.end=2", "progress.every=0"]
    defaults = {}
    for n in (25, 50):
        code, rep, err = run(isph, deck, case + [f"resolution={n}"])
        check(code == 0 and rep and rep["valid"], f"defaults, Re 100, {n} per side: runs to t = 2 {err[-300:] if code else ''}")
        if rep:
            defaults[n] = rep["error"]["velocity_rms_relative"]
            print(f"  defaults, Re 100, {n} per side: velocity_rms_relative {defaults[n]:.4e}, {rep['steps']} steps")
        code, rep, err = run(isph, deck, case + [f"resolution={n}", "shifting.coefficient=0"])
        check(code == 1 and rep and rep.get("failure", "").startswith("step "),
              f"Lagrangian without shifting, {n} per side, stops with a diagnosis ({(rep or {}).get('failure', 'ran to the end')})")
    if len(defaults) == 2:
        o = order(defaults[25], defaults[50], 25, 50)
        check(o >= 1.5, f"defaults, Re 100: error order {o:.2f} >= 1.5 from 25 to 50 per side")
else:
    sys.exit(f"unknown mode {mode}")
finish(f"taylor_green {mode}")
