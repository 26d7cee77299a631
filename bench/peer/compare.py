#!/usr/bin/env python3
"""liftsim against its Python/numba peer on the thesis-ss5 lowering, 300 s.

    .venv-peer/bin/python bench/peer/compare.py [--liftsim PATH] [--runs 5]

Runs `liftsim run thesis-ss5 --quiet --set simulation.duration_s=300 --out
<tmp>` and `bench/peer/lowering_numba.py` (with this Python, which needs
numba and numpy: bench/peer/requirements.txt) --runs times each,
alternating, and prints for each the best wall clock of the whole process
(and its CPU time, user + system), the peer's best compile and run-only
times, liftsim's step loop (summary.json `wall_seconds`), the ratios, the tension statistics of both (a sanity check, not
equality: the peer is 1-D and has its own random phases), the load
average before and after, and the CPU model.

The liftsim binary: --liftsim, else $LIFTSIM, else target/release/liftsim
(relative to the repository root).
"""

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))


def timed(cmd, cwd):
    """Wall clock and CPU (user + sys) of one child process."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return wall, cpu, p.stdout


def cpu_model():
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, text=True).stdout
    except OSError:
        return "unknown"
    fields = dict(l.split(":", 1) for l in out.splitlines() if ":" in l)
    name = fields.get("Model name", "unknown").strip()
    cpus = fields.get("CPU(s)", "?").strip()
    return f"{name}, {cpus} CPUs"


def kn(x):
    return f"{x / 1e3:.1f} kN"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--liftsim", default=os.environ.get("LIFTSIM", "target/release/liftsim"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--duration", type=float, default=300.0)
    a = ap.parse_args()
    liftsim = a.liftsim if os.path.isabs(a.liftsim) else os.path.join(REPO, a.liftsim)
    if not os.access(liftsim, os.X_OK):
        sys.exit(f"no liftsim binary at {liftsim} (--liftsim or $LIFTSIM)")
    peer = [sys.executable, os.path.join(HERE, "lowering_numba.py"), "--json",
            "--duration", str(a.duration)]

    load0 = os.getloadavg()
    tmp = tempfile.mkdtemp(prefix="liftsim-peer-")
    ls, py = [], []
    try:
        for i in range(a.runs):
            out = os.path.join(tmp, f"run{i}")
            wall, cpu, _ = timed([liftsim, "run", "thesis-ss5", "--quiet", "--set",
                                  f"simulation.duration_s={a.duration:g}", "--out", out], REPO)
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            ls.append((wall, cpu, summary))
            wall, cpu, stdout = timed(peer, REPO)
            py.append((wall, cpu, json.loads(stdout.strip().splitlines()[-1])))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    load1 = os.getloadavg()

    ls_wall = min(r[0] for r in ls)
    ls_cpu = min(r[1] for r in ls)
    ls_loop = min(r[2]["wall_seconds"] for r in ls)
    py_wall = min(r[0] for r in py)
    py_cpu = min(r[1] for r in py)
    py_run = min(r[2]["run_s"] for r in py)
    py_run_cpu = min(r[2]["run_cpu_s"] for r in py)
    py_comp = min(r[2]["compile_s"] for r in py)
    py_comp_cpu = min(r[2]["compile_cpu_s"] for r in py)
    py_start = min(r[0] - r[2]["setup_s"] - r[2]["compile_s"] - r[2]["run_s"] for r in py)
    s, p = ls[0][2], py[0][2]

    print(f"thesis-ss5, {a.duration:g} s simulated, best of {a.runs} (wall clock; CPU = user + sys)")
    print(f"  liftsim whole process  {ls_wall:7.3f} s wall  {ls_cpu:7.3f} s CPU   ({liftsim})")
    print(f"  liftsim step loop      {ls_loop:7.3f} s wall                 (summary.json wall_seconds)")
    print(f"  numba   whole process  {py_wall:7.3f} s wall  {py_cpu:7.3f} s CPU")
    print(f"  numba   interpreter start and imports {py_start:.3f} s wall")
    print(f"  numba   compile        {py_comp:7.3f} s wall  {py_comp_cpu:7.3f} s CPU")
    print(f"  numba   run only       {py_run:7.3f} s wall  {py_run_cpu:7.3f} s CPU")
    print(f"  ratio numba / liftsim: whole process {py_wall / ls_wall:.1f}x wall "
          f"({py_cpu / ls_cpu:.1f}x CPU); numba run only / liftsim whole process "
          f"{py_run / ls_wall:.1f}x wall ({py_run_cpu / ls_cpu:.1f}x CPU); numba run only / "
          f"liftsim step loop {py_run / ls_loop:.1f}x wall")
    print("  tension (max / min / mean / std):")
    print(f"    liftsim {kn(s['max_wire_tension_n'])} / {kn(s['min_wire_tension_n'])} / "
          f"{kn(s['mean_wire_tension_n'])} / {kn(s['std_wire_tension_n'])}")
    print(f"    numba   {kn(p['max_wire_tension_n'])} / {kn(p['min_wire_tension_n'])} / "
          f"{kn(p['mean_wire_tension_n'])} / {kn(p['std_wire_tension_n'])}")
    print(f"  load average (1, 5, 15 min): before {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, "
          f"after {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}")
    print(f"  CPU: {cpu_model()}")


if __name__ == "__main__":
    main()
