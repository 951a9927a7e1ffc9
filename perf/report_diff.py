#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Behaviour check for refactorings: runs a set of small decks (every scene; 1 and 2 ranks; both
kernels; theta 0, 1/2, 1; fixed particles; shifting; both null-space treatments; CG; Holmes
distances; boundary-force walls; bench_3d quick; the operators scene) with two isph binaries and
prints every report field that differs, timings and provenance aside. Exit 1 if any differs.

  perf/report_diff.py OLD/build/drivers/isph NEW/build/drivers/isph [--scenes drivers/scenes] [--only tg32 cavity24]
"""
import argparse, math, os, subprocess, sys
import yaml

CASES = {
    "tg32": (1, "taylor_green_2d", ["resolution=32"]),
    "tg32_np2_shift": (2, "taylor_green_2d", ["resolution=32", "perturbation=0.2", "shifting.coefficient=0.05"]),
    "tg32_explicit": (1, "taylor_green_2d", ["resolution=32", "time.theta=0", "time.end=0.05"]),
    "tg32_fixed": (1, "taylor_green_2d", ["resolution=32", "particles.move=false", "time.end=0.1"]),
    "tg24_c4_be": (1, "taylor_green_2d", ["resolution=24", "kernel.name=wendland_c4", "time.theta=1", "neighbors.rebuild=every_step"]),
    "tg32_shiftns": (2, "taylor_green_2d", ["resolution=32", "solver.poisson.null_space=shift", "solver.helmholtz.preconditioner.reuse=rebuild",
                                            "solver.poisson.solver=CG"]),
    "abc12": (1, "abc_3d", ["resolution=12", "time.end=0.1"]),
    "bench": (2, "bench_3d", ["benchmark.quick=true", "benchmark.particles_per_rank=2000", "benchmark.quick_min_timed_seconds=0"]),
    "pois20": (1, "poiseuille_2d", ["resolution=20", "time.end=0.2"]),
    "pois20_np2": (2, "poiseuille_2d", ["resolution=20", "time.end=0.1", "walls.distance=holmes"]),
    "couette20": (1, "couette_2d", ["resolution=20", "time.end=0.2"]),
    "slip20": (1, "slip_channel_2d", ["resolution=20", "time.end=0.2"]),
    "slip20_bf": (1, "slip_channel_2d", ["resolution=20", "time.end=0.2", "walls.robin=boundary_force"]),
    "cavity24": (1, "cavity_2d", ["resolution=24", "time.end=0.5"]),
    "cyl20": (1, "cylinder_array_2d", ["resolution=20", "time.end=0.05"]),
    "duct8": (1, "duct_3d", ["resolution=8", "time.end=0.05", "duct.length=1.0"]),
    "ops2": (1, "operators_2d", ["resolution=32", "repeats=1"]),
    "ops3": (2, "operators_2d", ["resolution=12", "repeats=1", "dimension=3", "kernel.name=wendland_c4"]),
}
SKIP = {"time", "build", "fom", "total_s", "step_loop_s", "preconditioner_setup_s", "solve_s", "phases", "bandwidth", "memory", "throughput", "detail"}
ENV = dict(os.environ, OMP_PROC_BIND="false", OMP_WAIT_POLICY="passive", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def report(isph, scenes, np_, deck, sets):
    cmd = ["mpirun", "--oversubscribe", "-np", str(np_), isph, os.path.join(scenes, deck + ".yaml"), "--set", "progress.every=0"]
    p = subprocess.run(cmd + sum((["--set", s] for s in sets), []), capture_output=True, text=True, env=ENV, timeout=900)
    return p.returncode, yaml.safe_load(p.stdout) if p.stdout.strip() else None


def walk(x, y, path, out):
    if isinstance(x, dict) and isinstance(y, dict):
        for k in sorted(set(x) | set(y)):
            if k in SKIP:
                continue
            if k not in x or k not in y:
                out.append(f"{path}.{k}: only in {'new' if k in y else 'old'}")
            else:
                walk(x[k], y[k], f"{path}.{k}", out)
    elif isinstance(x, float) and isinstance(y, float):
        if not (x == y or (math.isnan(x) and math.isnan(y))):
            out.append(f"{path}: {x!r} -> {y!r} (relative {abs(x - y) / max(abs(x), 1e-300):.1e})")
    elif x != y:
        out.append(f"{path}: {x!r} -> {y!r}")


ap = argparse.ArgumentParser()
ap.add_argument("old")
ap.add_argument("new")
ap.add_argument("--scenes", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "drivers", "scenes"))
ap.add_argument("--only", nargs="*", default=[])
a = ap.parse_args()
differ = 0
for name, (np_, deck, sets) in CASES.items():
    if a.only and name not in a.only:
        continue
    out = []
    (code_old, old), (code_new, new) = report(a.old, a.scenes, np_, deck, sets), report(a.new, a.scenes, np_, deck, sets)
    if code_old != code_new:
        out.append(f"exit code {code_old} -> {code_new}")
    walk(old, new, name, out)
    print(f"{name}: {'identical' if not out else f'{len(out)} differences'}")
    for o in out[:15]:
        print("   ", o)
    differ += bool(out)
sys.exit(1 if differ else 0)
