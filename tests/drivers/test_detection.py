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
    # below round-off: Belos flags a loss of accuracy and reports its own estimate (~6e-17) as achieved; the
    # report gives the true residual (~6e-15), measured on that path, and the solve is not accepted
    (["solver.poisson.Belos.Convergence Tolerance=1e-16"], "Belos: loss of accuracy, the true residual |b - A x| / |b| is"),
    (["solver.helmholtz.Belos.Maximum Iterations=1", "time.dt=0.5"], "phase Helmholtz: Helmholtz solve did not converge"),
    (["checks.neighbor_factor=1.001"], "phase neighbors: a particle has"),
    # a MueLu value of the wrong type, rejected at MueLu's first setup: the failure keeps MueLu's
    # sentence (its text ends with Teuchos' "Throw number" line, which was all the report said)
    (["solver.poisson.MueLu.aggregation: drop tol=0"], 'Poisson solve failed: Error, the parameter {name="aggregation: drop tol",type="int"'),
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
# a failed run reports the same state (the last good step) with and without --output
import subprocess, yaml
sets = base + ["time.dt=1.0", "fluid.viscosity=0.001", "time.end=20"]  # fails in step 2
_, with_output, _ = run(isph, deck, sets)
p = subprocess.run([isph, deck] + sum((["--set", s] for s in sets), []), capture_output=True, text=True, env=flowtest.ENV, timeout=600)
without = yaml.safe_load(p.stdout)["isph"]
same = all(with_output[k] == without[k] for k in ("error", "steps", "time_end", "energy", "failure"))
check(p.returncode == 1 and same and with_output["steps"] > 0, f"failed run: the same report with and without --output (error {with_output['error']['velocity_rms']:.6e} "
      f"vs {without['error']['velocity_rms']:.6e}, steps {with_output['steps']} vs {without['steps']})")
check("last good step" in with_output.get("failure_state", ""), "the report says which state it describes")
finish("detection")
