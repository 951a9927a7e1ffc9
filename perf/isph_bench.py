# SPDX-License-Identifier: BSD-3-Clause
"""One bench_3d run under mpirun, its report as a dict (shared by the perf/ studies)."""
import os, subprocess, sys, tempfile
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive")


def bench(isph, np, per_rank, sets=()):
    """The `isph:` section of the report of bench_3d on `np` ranks with `per_rank` particles each."""
    with tempfile.TemporaryDirectory() as out:
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(np), isph, os.path.join(ROOT, "drivers/scenes/bench_3d.yaml"),
               "--output", out, "--set", f"benchmark.particles_per_rank={per_rank}", "--set", "progress.every=0"]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True, env=ENV)
        path = os.path.join(out, "report.yaml")
        if not os.path.exists(path):
            sys.exit(f"benchmark at np={np}, {per_rank} per rank failed:\n{p.stderr[-2000:]}")
        return yaml.safe_load(open(path))["isph"]
