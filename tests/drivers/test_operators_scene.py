#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The isph driver's operators scene, run as a user runs it: its YAML summary is valid, its
errors do not depend on the rank count, the corrected Laplacian beats the uncorrected one on a
disordered set, and bad input stops with exit code 2 and a message naming the key."""
import os, subprocess, sys, tempfile
import yaml

ISPH, DECK = sys.argv[1], sys.argv[2]
MPIRUN = ["mpirun", "--oversubscribe", "--bind-to", "none"]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def run(args, np=None):
    """Under mpirun with np ranks, or as a singleton MPI process (np=None)."""
    cmd = (MPIRUN + ["-np", str(np)] if np else []) + [ISPH] + args
    return subprocess.run(cmd, capture_output=True, text=True, env=ENV, timeout=300)


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


# rank-count independence and the summary's content
reports = {}
for np in (1, 2, 4):
    p = run([DECK, "--set", "resolution=64", "--set", "repeats=1"], np)
    check(p.returncode == 0, f"np={np} runs (exit {p.returncode}) {p.stderr[-300:]}")
    if p.returncode == 0:
        reports[np] = yaml.safe_load(p.stdout)["isph"]
if 1 in reports:
    r = reports[1]
    for key in ("particles", "ranks", "threads", "error", "time", "build"):
        check(key in r, f"summary has '{key}'")
    check(r["particles"] == 64 * 64, "particle count")
    e = r["error"]
    check(e["laplacian"] < 0.1 * e["uncorrected_laplacian"], f"corrected Laplacian {e['laplacian']:.3g} << uncorrected {e['uncorrected_laplacian']:.3g}")
    check(e["gradient"] < 2e-2 and e["laplacian"] < 2e-2, f"errors at resolution 64: gradient {e['gradient']:.3g}, laplacian {e['laplacian']:.3g}")
    for np in (2, 4):
        if np in reports:
            check(reports[np]["ranks"] == np, f"np={np} reports its ranks")
            for k in ("gradient", "laplacian", "divergence", "uncorrected_laplacian"):
                a, b = reports[np]["error"][k], e[k]
                check(abs(a - b) <= 1e-9 * abs(b), f"np={np} {k} error {a:.12g} equals np=1 {b:.12g}")

# bad input: exit 2, a message naming the key and what it expects
with tempfile.TemporaryDirectory() as tmp:
    def deck(text):
        path = os.path.join(tmp, f"deck{len(os.listdir(tmp))}.yaml")
        with open(path, "w") as f:
            f.write(text)
        return path

    bad = [
        ([deck("isph:\n  scene: operators\n  resolutoin: 32\n")], "did you mean 'resolution'"),
        ([deck("isph:\n  scene: operators\n  resolution: many\n")], "'resolution' expects an integer"),
        ([deck("isph:\n  scene: operators\n  kernel: 3\n")], "'kernel' expects a map"),
        ([deck("isph:\n  scene: opertors\n")], "did you mean 'operators'"),
        ([deck("isph:\n  dimension: 2\n")], "no `scene: NAME` key"),
        ([deck("isph: [unclosed\n")], "not a valid YAML deck"),
        ([deck("")], "is empty"),
        ([os.path.join(tmp, "missing.yaml")], "cannot read deck"),
        ([DECK, "--set", "resolution=-5"], "resolution must be at least 4"),
        ([DECK, "--set", "perturbation=0.9"], "perturbation must be in [0, 0.5]"),
        ([DECK, "--set", "kernel.name=cubic"], "kernel.name must be wendland_c2 or wendland_c4"),
        ([DECK, "--set", "resolution=5"], "must not exceed half the periodic box"),
        ([DECK, "--set", "kernel.h_over_dx=abc"], "kernel.h_over_dx expects a number"),
        ([DECK, "--set", "dimension"], "--set expects key=value"),
        ([DECK, "--set", "kernal.name=x"], "did you mean 'kernel'"),
        ([DECK, "--bogus"], "unknown option '--bogus'"),
    ]
    for args, message in bad:
        p = run(args)
        check(p.returncode == 2 and message in p.stderr, f"{' '.join(os.path.basename(a) for a in args)!r}: exit {p.returncode}, says {message!r}"
              + ("" if message in p.stderr else f" (stderr: {p.stderr.strip()[-200:]!r})"))

print(f"operators scene: {len(failures)} failed")
sys.exit(1 if failures else 0)
