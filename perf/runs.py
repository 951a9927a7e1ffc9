# SPDX-License-Identifier: BSD-3-Clause
"""One isph run of a deck with --set keys in a temporary output directory, for the perf/ studies:
run_deck(isph, deck, sets, env, np=1, on_output=None) -> (exit code, the report's isph map or None,
stderr), on_output(directory) called before the directory goes;
write_csv(path, rows): a list of dicts with the same keys as CSV."""
import csv, os, subprocess, tempfile
import yaml


def run_deck(isph, deck, sets, env, np=1, on_output=None):
    with tempfile.TemporaryDirectory() as out:
        cmd = ([] if np == 1 else ["mpirun", "--oversubscribe", "-np", str(np)]) + [isph, deck, "--output", out]
        for k in sets:
            cmd += ["--set", k]
        p = subprocess.run(cmd, capture_output=True, text=True, env=env)
        path = os.path.join(out, "report.yaml")
        rep = yaml.safe_load(open(path))["isph"] if os.path.exists(path) else None
        if on_output and p.returncode == 0:
            on_output(out)
    return p.returncode, rep, p.stderr


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
