#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""3D decaying ABC flow through the isph driver: velocity error order >= 1.5 over three resolutions;
with MLS operators of order 4 on fixed particles (Eulerian form) at dt = 0.005, order >= 3.5."""
import sys
from flowtest import check, finish, order, sweep, velocity_errors

isph, deck = sys.argv[1], sys.argv[2]
errors = velocity_errors(sweep(isph, deck, (12, 16, 24), ["time.end=0.2", "progress.every=0"], "sph"))
if len(errors) == 3:
    o = order(errors[12], errors[24], 12, 24)
    check(o >= 1.5, f"velocity error order {o:.2f} >= 1.5 over 12 -> 24 (pairwise {order(errors[12], errors[16], 12, 16):.2f}, "
          f"{order(errors[16], errors[24], 16, 24):.2f})")
mls4_fixed = ["time.end=0.2", "time.dt=0.005", "particles.move=false", "discretization.operators=mls", "discretization.order=4", "progress.every=0"]
mls = velocity_errors(sweep(isph, deck, (12, 16), mls4_fixed, "mls4 fixed particles,", operators="mls4"))
if len(mls) == 2:
    o = order(mls[12], mls[16], 12, 16)
    check(o >= 3.5, f"mls4 (fixed particles) velocity error order {o:.2f} >= 3.5 over 12 -> 16")
finish("abc")
