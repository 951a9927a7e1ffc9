#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Blow-up detection: each provoked failure stops the run with exit 1, a report that is not
valid, and a message naming the step, the phase and the cause."""
import sys
import flowtest
from flowtest import check, finish, run

isph, deck = sys.argv[1], sys.argv[2]
base = ["resolution=32", "progress.every=0"]
cases = [
    (["time.dt=2.0", "fluid.viscosity=0.001", "time.end=20"], "phase diagnostics: kinetic energy grew"),
    (["time.dt=4.0", "time.end=8"], "phase neighbors: particles move"),
    (["solver.poisson.Belos.Maximum Iterations=2"], "phase Poisson: Poisson solve did not converge"),
    (["solver.helmholtz.Belos.Maximum Iterations=1", "time.dt=0.5"], "phase Helmholtz: Helmholtz solve did not converge"),
    (["checks.neighbor_factor=1.001"], "phase neighbors: a particle has"),
]
for sets, message in cases:
    code, rep, err = run(isph, deck, base + sets)
    failure = (rep or {}).get("failure", "")
    check(code == 1 and rep is not None and rep["valid"] is False and message in failure and failure.startswith("step "),
          f"{' '.join(sets)}: exit {code}, failure {failure!r}")
    check(message in err, f"{' '.join(sets)}: stderr says it")
    failed_step = int(failure.split(",")[0].split()[1]) if failure.startswith("step ") else -1
    good = flowtest.last_files.get("last_good.h5")
    check(good == failed_step - 1, f"{' '.join(sets)}: last_good.h5 holds step {good} (the step before the failure, {failed_step - 1})")
finish("detection")
