#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Memory preflight: the estimate of a run's peak memory per rank is within 30% of the measured
peak at three sizes (2D) and in 3D; a run the node cannot hold stops before allocating, with
exit 2 and a message saying what it needs, what there is and what to change; the override runs."""
import subprocess, sys
import yaml
from flowtest import ENV, check, finish

isph, scenes = sys.argv[1], sys.argv[2]


def run(deck, sets):
    p = subprocess.run([isph, f"{scenes}/{deck}.yaml"] + sum((["--set", s] for s in sets + ["progress.every=0"]), []), capture_output=True, text=True,
                       env=ENV, timeout=600)
    return p.returncode, (yaml.safe_load(p.stdout) or {}).get("isph") if p.returncode != 2 else None, p.stderr


for deck, res in (("taylor_green_2d", 128), ("taylor_green_2d", 256), ("taylor_green_2d", 384), ("abc_3d", 24)):
    code, rep, err = run(deck, [f"resolution={res}", "time.end=0.01"])
    m = rep["memory"] if rep else {}
    ratio = m.get("estimated_peak_bytes_per_rank", 0) / max(m.get("peak_bytes_max_rank", 1), 1)
    check(code == 0 and abs(ratio - 1.0) < 0.3,
          f"{deck} at {res}: estimate {m.get('estimated_peak_bytes_per_rank', 0) / 2**20:.0f} MiB, measured {m.get('peak_bytes_max_rank', 0) / 2**20:.0f} MiB "
          f"(ratio {ratio:.2f}, within 30%)")
code, _, err = run("taylor_green_2d", ["resolution=100000000"])
check(code == 2 and "memory: the run needs about" in err and "available per rank" in err and "memory.check=false" in err,
      f"resolution=100000000: exit {code}, {err.strip()[-200:]!r}")
code, _, err = run("taylor_green_2d", ["resolution=256", "memory.available_gib=0.05"])
check(code == 2 and "memory:" in err, f"0.05 GiB available: exit {code}")
code, rep, err = run("taylor_green_2d", ["resolution=256", "memory.available_gib=0.05", "memory.check=false", "time.end=0.01"])
check(code == 0 and rep is not None, f"memory.check=false runs anyway: exit {code}")
finish("memory")
