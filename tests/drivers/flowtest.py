# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers for the flow-scene regression tests: run isph as a user does, read report.yaml."""
import math, os, subprocess, sys, tempfile
import yaml

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []
last_files = {}  # name -> checkpoint step (or None) of the files the last run() left in its output


def _step(path):
    try:
        import h5py
        with h5py.File(path, "r") as f:
            return int(f.attrs["dimension_step_ranks"][1])
    except Exception:
        return None


def run(isph, deck, sets, np=None, timeout=900):
    """Runs isph (under mpirun with np ranks, or as a singleton); returns (exit code, report or None, stderr)."""
    with tempfile.TemporaryDirectory() as out:
        cmd = (["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(np)] if np else []) + [isph, deck, "--output", out]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True, env=ENV, timeout=timeout)
        last_files.clear()
        for f in os.listdir(out):
            last_files[f] = _step(os.path.join(out, f)) if f.endswith(".h5") else None
        path = os.path.join(out, "report.yaml")
        report = yaml.safe_load(open(path))["isph"] if os.path.exists(path) else None
        return p.returncode, report, p.stderr


def sweep(isph, deck, resolutions, sets, label, operators=None):
    """Runs the deck at each resolution (with `sets`), checks that each run ends valid (and with
    `operators`, if given), prints its error, steps, time and Poisson iterations; returns
    {resolution: report} of the runs that reported."""
    reports = {}
    for r in resolutions:
        code, rep, err = run(isph, deck, sets + [f"resolution={r}"])
        ok = code == 0 and rep is not None and rep["valid"] and (operators is None or rep["operators"] == operators)
        check(ok, f"{label} resolution {r} runs and is valid {err[-300:] if code else ''}")
        if rep:
            reports[r] = rep
            print(f"  {label} resolution {r}: velocity_rms_relative {rep['error']['velocity_rms_relative']:.4e}, {rep['steps']} steps, "
                  f"{rep['time']['total_s']:.2f} s, poisson iterations mean {rep['solver']['poisson']['iterations']['mean']:.1f}")
    return reports


def velocity_errors(reports):
    return {r: rep["error"]["velocity_rms_relative"] for r, rep in reports.items()}


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def order(e_coarse, e_fine, r_coarse, r_fine):
    return math.log(e_coarse / e_fine) / math.log(r_fine / r_coarse)


def droplet_stiffness(isph, deck, sets, stable, unstable):
    """The static droplet at two steps (label, dt): at the first it holds (valid, the jump within 5%
    of Laplace's), at the second it goes unstable and the run says so (exit 1, step and phase)."""
    for (label, dt), holds in ((stable, True), (unstable, False)):
        code, r, err = run(isph, deck, list(sets) + [f"time.dt={dt!r}"])
        if holds:
            e = r["error"]["laplace"]["relative_error"] if r else float("nan")
            check(code == 0 and r["valid"] and abs(e) < 0.05, f"dt at {label} the capillary limit: stable, the jump within 5% ({100 * e:+.2f}%)")
        else:
            says = "isph droplet_2d: FAILED: step "
            check(code == 1 and r is not None and not r["valid"] and says in err and "phase" in err,
                  f"dt at {label} the capillary limit: unstable, reported (exit {code}, '{err[err.find(says):][:120] if says in err else err[-200:]}')")


def finish(name):
    print(f"{name}: {len(failures)} failed")
    sys.exit(1 if failures else 0)
