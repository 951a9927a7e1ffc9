#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Checkpoint and restart. A run killed with SIGKILL once mid-step and once in the middle of a
checkpoint write, restarted from its last complete checkpoint, ends bit for bit where the
uninterrupted run ends at the same rank count, and to solver tolerance at another rank count;
the kill during the write leaves the previous checkpoint intact."""
import os, shutil, signal, subprocess, sys, tempfile, threading, time
import h5py, numpy as np
from flowtest import ENV, check, finish

isph, deck = sys.argv[1], sys.argv[2]
sets = ["resolution=40", "time.end=0.6", "checkpoint.every=3"]
work = tempfile.mkdtemp()


def cmd(out, extra=(), np=None):
    c = (["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(np)] if np else []) + [isph, deck, "--output", out]
    for s in sets + list(extra):
        c += ["--set", s]
    return c


def state(path):
    with h5py.File(path, "r") as f:
        order = np.argsort(f["gid"][:])
        return {k: f[k][:][order] for k in ("x", "u", "p", "gid")}, int(f.attrs["dimension_step_ranks"][1])


def run_until(out, predicate, env=ENV, extra=("progress.every=1",), np=None):
    """Starts a run, SIGKILLs it as soon as predicate(stderr so far, out) holds (polled every
    10 ms, also while the run prints nothing); returns the stderr read and the exit code."""
    p = subprocess.Popen(cmd(out, extra, np), stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True, env=env, start_new_session=True)
    seen = []
    reader = threading.Thread(target=lambda: [seen.append(line) for line in p.stderr], daemon=True)
    reader.start()
    while p.poll() is None:
        if predicate("".join(seen), out):
            os.killpg(p.pid, signal.SIGKILL)  # mpirun and every rank
            break
        time.sleep(0.01)
    p.wait()
    return "".join(seen), p.returncode


def ckstep(out):
    path = os.path.join(out, "checkpoint.h5")
    try:
        return state(path)[1] if os.path.exists(path) else None
    except OSError:
        return None


# the uninterrupted run
full = os.path.join(work, "full")
r = subprocess.run(cmd(full, ["progress.every=0"]), capture_output=True, text=True, env=ENV, timeout=600)
check(r.returncode == 0, f"uninterrupted run {r.stderr[-300:]}")
ref, ref_step = state(os.path.join(full, "checkpoint.h5"))
print(f"  uninterrupted run ends at step {ref_step}")

# 1. killed mid-step (after the step-7 line: step 8 is running), restarted from the step-6 checkpoint
mid = os.path.join(work, "mid")
seen, code = run_until(mid, lambda s, out: "step 7/" in s)
check(code == -signal.SIGKILL, f"mid-step run killed (exit {code})")
_, step = state(os.path.join(mid, "checkpoint.h5"))
check(step == 6, f"last complete checkpoint is step {step}")
r = subprocess.run(cmd(mid, ["progress.every=0"]) + ["--restart", os.path.join(mid, "checkpoint.h5")], capture_output=True, text=True, env=ENV,
                   timeout=600)
check(r.returncode == 0, f"restart after the mid-step kill {r.stderr[-300:]}")
got, step = state(os.path.join(mid, "checkpoint.h5"))
check(step == ref_step, f"restarted run ends at step {step}")
same = all(np.array_equal(got[k], ref[k]) for k in ref)
check(same, "restart after a mid-step kill reproduces the uninterrupted run bit for bit" +
      ("" if same else f" (max |du| {np.abs(got['u'] - ref['u']).max():.3e})"))

# 2. killed while writing a checkpoint (held open by the test hook), restarted
ckw = os.path.join(work, "ckwrite")
env = dict(ENV, ISPH_TEST_CHECKPOINT_PAUSE_S="3")
# every write pauses 3 s after its first datasets: kill in the second one (step 6), step 3 complete
# (the step-3 checkpoint first, then the .tmp: the other order races the step-3 write's rename,
# whose .tmp can be seen just before it becomes checkpoint.h5; a loaded CI run caught that once)
seen, code = run_until(ckw, lambda s, out: ckstep(out) == 3 and os.path.exists(os.path.join(out, "checkpoint.h5.tmp")), env=env)
check(code == -signal.SIGKILL and os.path.exists(os.path.join(ckw, "checkpoint.h5.tmp")), f"killed during a checkpoint write (exit {code})")
_, step = state(os.path.join(ckw, "checkpoint.h5"))
check(step == 3, f"the previous checkpoint (step {step}) is intact and readable")
r = subprocess.run(cmd(ckw, ["progress.every=0"]) + ["--restart", os.path.join(ckw, "checkpoint.h5")], capture_output=True, text=True, env=ENV,
                   timeout=600)
check(r.returncode == 0, f"restart after the kill during a write {r.stderr[-300:]}")
got, step = state(os.path.join(ckw, "checkpoint.h5"))
same = step == ref_step and all(np.array_equal(got[k], ref[k]) for k in ref)
check(same, "restart after a kill during a checkpoint write reproduces the uninterrupted run bit for bit")

# 3. another rank count: the step-6 checkpoint of a 1-rank run restarted on 2 ranks
two = os.path.join(work, "two")
os.makedirs(two)
mid6 = os.path.join(work, "mid6.h5")
seen, code = run_until(os.path.join(work, "again"), lambda s, out: "step 7/" in s)
shutil.copy(os.path.join(work, "again", "checkpoint.h5"), mid6)
r = subprocess.run(cmd(two, ["progress.every=0"], np=2) + ["--restart", mid6], capture_output=True, text=True, env=ENV, timeout=600)
check(r.returncode == 0, f"restart on 2 ranks {r.stderr[-300:]}")
got, step = state(os.path.join(two, "checkpoint.h5"))
du = np.abs(got["u"] - ref["u"]).max() / np.abs(ref["u"]).max()
check(step == ref_step and np.array_equal(got["gid"], ref["gid"]) and du < 1e-7, f"2-rank restart agrees to {du:.2e} relative (< 1e-7)")

# 4. the same at 2 ranks: killed mid-step, restarted on 2 ranks, bit for bit against 2 ranks
full2 = os.path.join(work, "full2")
r = subprocess.run(cmd(full2, ["progress.every=0"], np=2), capture_output=True, text=True, env=ENV, timeout=600)
ref2, _ = state(os.path.join(full2, "checkpoint.h5"))
mid2 = os.path.join(work, "mid2")
seen, code = run_until(mid2, lambda s, out: "step 7/" in s, np=2)
_, step = state(os.path.join(mid2, "checkpoint.h5"))
r = subprocess.run(cmd(mid2, ["progress.every=0"], np=2) + ["--restart", os.path.join(mid2, "checkpoint.h5")], capture_output=True, text=True,
                   env=ENV, timeout=600)
got, step2 = state(os.path.join(mid2, "checkpoint.h5"))
same = r.returncode == 0 and step == 6 and all(np.array_equal(got[k], ref2[k]) for k in ref2)
check(same, f"2 ranks: killed at step 7, restarted from step {step} on 2 ranks, bit for bit" +
      ("" if same else f" (max |du| {np.abs(got['u'] - ref2['u']).max():.3e}) {r.stderr[-200:]}"))

# 5. a checkpoint that does not fit the deck is a clear error
r = subprocess.run(cmd(os.path.join(work, "bad"), ["time.cfl=0.2"]) + ["--restart", mid6], capture_output=True, text=True, env=ENV, timeout=120)
check(r.returncode == 2 and "time step" in r.stderr, f"mismatched deck: exit {r.returncode}: {r.stderr.strip()[-160:]}")
r = subprocess.run(cmd(os.path.join(work, "bad2")) + ["--restart", os.path.join(work, "nothing.h5")], capture_output=True, text=True, env=ENV, timeout=120)
check(r.returncode == 2 and "cannot read checkpoint" in r.stderr, f"missing checkpoint: exit {r.returncode}")
shutil.rmtree(work)
finish("restart")
