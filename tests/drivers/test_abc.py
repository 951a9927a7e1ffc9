#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""3D decaying ABC flow through the isph driver: velocity error order >= 1.5 over three resolutions;
with MLS operators of order 4 on fixed particles (Eulerian form) at dt = 0.005, order >= 3.5."""
import sys
from flowtest import check, finish, order, run

isph, deck = sys.argv[1], sys.argv[2]
errors = {}
for r in (12, 16, 24):
    code, rep, err = run(isph, deck, [f"resolution={r}", "time.end=0.2", "progress.every=0"])
    check(code == 0 and rep and rep["valid"], f"resolution {r} runs and is valid {err[-300:] if code else ''}")
    if rep:
        errors[r] = rep["error"]["velocity_rms_relative"]
        print(f"  resolution {r}: velocity_rms_relative {errors[r]:.4e}, {rep['steps']} steps, {rep['time']['total_s']:.2f} s")
if len(errors) == 3:
    o = order(errors[12], errors[24], 12, 24)
    check(o >= 1.5, f"velocity error order {o:.2f} >= 1.5 over 12 -> 24 (pairwise {order(errors[12], errors[16], 12, 16):.2f}, "
          f"{order(errors[16], errors[24], 16, 24):.2f})")
mls = {}
for r in (12, 16):
    code, rep, err = run(isph, deck, [f"resolution={r}", "time.end=0.2", "time.dt=0.005", "particles.move=false", "discretization.operators=mls",
                                      "discretization.order=4", "progress.every=0"])
    check(code == 0 and rep and rep["valid"] and rep["operators"] == "mls4", f"mls4 fixed particles, resolution {r} runs and is valid {err[-300:] if code else ''}")
    if rep:
        mls[r] = rep["error"]["velocity_rms_relative"]
        print(f"  mls4 fixed, resolution {r}: velocity_rms_relative {mls[r]:.4e}, {rep['time']['total_s']:.2f} s")
if len(mls) == 2:
    o = order(mls[12], mls[16], 12, 16)
    check(o >= 3.5, f"mls4 (fixed particles) velocity error order {o:.2f} >= 3.5 over 12 -> 16")
finish("abc")
