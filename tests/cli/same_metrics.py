#!/usr/bin/env python3
"""Runs mcsph twice (argument lists separated by '--') and checks that the listed metrics are identical.
usage: same_metrics.py EXE key1,key2,... ARGS_A... -- ARGS_B...
Exit 0 when every key has the same value (to the 10 digits -mcsph_metrics_view prints), 1 otherwise."""
import os, subprocess, sys, tempfile

exe, keys, rest = sys.argv[1], sys.argv[2].split(","), sys.argv[3:]
sep = rest.index("--")
runs, vals = [rest[:sep], rest[sep + 1:]], []
with tempfile.TemporaryDirectory() as d:
    for k, args in enumerate(runs):
        out = os.path.join(d, f"m{k}.txt")
        r = subprocess.run([exe] + args + ["-mcsph_metrics_view", f"ascii:{out}"], capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stdout[-2000:], r.stderr[-2000:])
            sys.exit(f"run {k} failed with exit {r.returncode}")
        vals.append(dict(line.split() for line in open(out) if line.strip()))
ok = True
for key in keys:
    a, b = vals[0].get(key), vals[1].get(key)
    same = a is not None and a == b
    ok &= same
    print(f"{key}: {a} vs {b}: {'same' if same else 'DIFFERENT'}")
sys.exit(0 if ok else 1)
