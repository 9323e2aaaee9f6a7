#!/usr/bin/python3
"""check_output.py MCSPH WORKDIR: runs a short plate_impact with HDF5 output and checks what ParaView and the plot
scripts rely on: the frames and their attributes, every field with the right shape, the 'complete' flag of a clean
run, an XDMF index that parses and names only frames present in the file, and the metrics file's name/value lines.
Then checks that a run that diverges leaves a file without 'complete' (it must not look whole)."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import h5py
except ImportError as e:  # Debian's python3-h5py is missing
    print(f"SKIP: {e}")
    sys.exit(77)

exe, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
os.chdir(work)
fail = []


def check(what, ok):
    print(f"{what}: {'yes' if ok else 'no'}")
    if not ok:
        fail.append(what)


env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
run = subprocess.run([exe, "-mcsph_case", "plate_impact", "-mcsph_dx", "0.2e-3", "-ts_max_time", "0.3e-6", "-mcsph_view_swarm", "hdf5:out.h5",
                      "-mcsph_view_interval", "10", "-mcsph_metrics_view", "ascii:metrics.txt", "-mcsph_strict"], env=env, capture_output=True, text=True)
check("clean run exits 0", run.returncode == 0)
with h5py.File("out.h5", "r") as f:
    check("complete flag set", int(f.attrs.get("complete", 0)) == 1)
    frames = sorted(f["frames"].keys())
    check("several frames", len(frames) >= 3)
    for name in (frames[0], frames[-1]):
        g = f["frames"][name]
        n = g["rho"].shape[0]
        check(f"{name}: time and step attributes", "time" in g.attrs and "step" in g.attrs)
        check(f"{name}: x, v and v_prev are (N, 2)", all(g[k].shape == (n, 2) for k in ("x", "v", "v_prev")))
        check(f"{name}: S is (N, 4)", g["S"].shape == (n, 4))
        check(f"{name}: scalar fields are (N,)", all(g[k].shape == (n,) for k in ("e", "p", "h", "m", "body", "pid", "sigma_xx", "S_xx", "S_yy", "S_xy", "S_zz", "von_mises")))
        S = g["S"][()]
        check(f"{name}: S_xx S_xy S_yy S_zz are the columns of S", all((g[k][()] == S[:, c]).all() for c, k in enumerate(("S_xx", "S_xy", "S_yy", "S_zz"))))
        check(f"{name}: particle ids unique", len(set(g["pid"][()].astype(int))) == n)
    xdmf = ET.parse("out.xmf").getroot()
    grids = xdmf.findall(".//Grid[@GridType='Uniform']")
    check("XDMF lists every frame", sorted(gr.get("Name") for gr in grids) == frames)
    items = [d.text.split(":")[1] for d in xdmf.iter("DataItem") if d.get("Format") == "HDF"]
    check("every XDMF dataset exists in the file", all(i in f for i in items))
metrics = dict(line.split() for line in open("metrics.txt"))
check("metrics file has the always-on names", all(k in metrics for k in ("particles", "steps", "wall_s", "particle_steps_per_s", "momentum_error_rel", "energy_error_rel")))
check("metrics file has the plate_impact names", all(k in metrics for k in ("elastic_speed_m_s", "elastic_sigma_xx_GPa", "plastic_speed_m_s", "plastic_sigma_xx_GPa")))
# A step far beyond the stable one makes the run diverge: the file written so far must not claim to be complete.
run = subprocess.run([exe, "-mcsph_case", "plate_impact", "-mcsph_dx", "0.2e-3", "-ts_max_time", "2e-6", "-ts_dt", "2e-7", "-mcsph_view_swarm", "hdf5:bad.h5",
                      "-mcsph_view_interval", "1"], env=env, capture_output=True, text=True)
check("diverged run exits non-zero", run.returncode != 0)
check("diverged reason names field, particle id, position and time", "TS diverged" in run.stdout and "particle id" in run.stdout and "(x, y)" in run.stdout and "t =" in run.stdout)
with h5py.File("bad.h5", "r") as f:
    check("diverged run's file has no complete flag", "complete" not in f.attrs)
    check("diverged run's file keeps the frames written before", len(f["frames"].keys()) >= 1)
sys.exit(1 if fail else 0)
