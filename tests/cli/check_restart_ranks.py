#!/usr/bin/python3
"""check_restart_ranks.py MPIEXEC MCSPH WORKDIR [OPTION...]: a run checkpointed on 3 ranks and restarted on 1, 3 and 4
ranks (4 in a row, so that most particles go beyond a neighbouring rank when they are distributed) must end with the
metrics of the uninterrupted 3-rank run, to the last digit. Guards the restart of the pair list and halo (same rank
count) and the redistribution of the particles on another rank count (a particle lost, a halo missing, or the last
step's per-particle arrays that limit the next step not following their particles changes the metrics). The options
after WORKDIR are added to every run (-mcsph_scheme conventional: the conventional scheme's restart)."""
import os
import subprocess
import sys

mpiexec, exe, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
os.chdir(work)
args = ["-mcsph_case", "plate_impact", "-mcsph_plate_impact_flyer_length", "2e-3", "-mcsph_plate_impact_target_length", "2e-3", "-mcsph_dx", "0.2e-3", "-mcsph_strict"] + sys.argv[4:]
fail = []


def run(n, extra):
    r = subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", str(n), exe] + args + extra, capture_output=True, text=True)
    if r.returncode:
        print(r.stdout[-3000:], r.stderr[-3000:])
    return r.returncode


def metrics(path):
    with open(path) as f:
        return [line for line in f if not line.startswith(("wall_s", "cpu_s", "setup_s", "monitor_s", "particle_steps_per_s", "pair_evaluations_per_s"))]


def check(what, ok):
    print(f"{what}: {'yes' if ok else 'no'}")
    if not ok:
        fail.append(what)


check("uninterrupted 3-rank run", run(3, ["-ts_max_steps", "120", "-mcsph_metrics_view", "ascii:full.txt"]) == 0)
check("3-rank run checkpointed at step 50", run(3, ["-ts_max_steps", "50", "-mcsph_checkpoint_interval", "50", "-mcsph_checkpoint", "ck.h5"]) == 0)
for n, extra in ((3, []), (1, []), (4, ["-da_processors_x", "4", "-da_processors_y", "1"])):
    ok = run(n, ["-ts_max_steps", "120", "-mcsph_restart", "ck.h5", "-mcsph_metrics_view", f"ascii:rest{n}.txt"] + extra) == 0
    check(f"restart on {n} rank(s) ends with the uninterrupted run's metrics", ok and metrics(f"rest{n}.txt") == metrics("full.txt"))
sys.exit(1 if fail else 0)
