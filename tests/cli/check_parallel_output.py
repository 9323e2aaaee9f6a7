#!/usr/bin/python3
"""check_parallel_output.py MPIEXEC MCSPH WORKDIR: one HDF5 file written collectively by 3 ranks must hold what a
1-rank run writes, frame by frame and field by field, exactly, once both are read in particle-id order through
share/scripts/mcsph_h5.py (a run on N ranks writes each frame rank by rank). Also checks the complete flag and that
the XDMF index of the parallel run names the same particle counts. Guards the collective output and the rank-count
independence of the whole step (a halo or ordering bug changes the particle state)."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import h5py  # noqa: F401
    import numpy as np
except ImportError as e:  # Debian's python3-h5py is missing
    print(f"SKIP: {e}")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "share", "scripts"))
import mcsph_h5  # noqa: E402

mpiexec, exe, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
os.chdir(work)
fail = []


def check(what, ok):
    print(f"{what}: {'yes' if ok else 'no'}")
    if not ok:
        fail.append(what)


args = ["-mcsph_case", "plate_impact", "-mcsph_dx", "0.4e-3", "-ts_max_time", "0.3e-6", "-mcsph_view_interval", "20", "-mcsph_strict"]
for n in (1, 3):
    run = subprocess.run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", str(n), exe, "-mcsph_view_swarm", f"hdf5:out{n}.h5"] + args, capture_output=True, text=True)
    check(f"{n}-rank run exits 0", run.returncode == 0)
    if run.returncode:
        print(run.stdout, run.stderr)
        sys.exit(1)
check("parallel file complete", mcsph_h5.is_complete("out3.h5"))
one, three = mcsph_h5.read_frames("out1.h5"), mcsph_h5.read_frames("out3.h5")
check("same frames", [f["step"] for f in one] == [f["step"] for f in three] and len(one) >= 3)
same = True
for a, b in zip(one, three):
    if a["time"] != b["time"] or a["N"] != b["N"]:
        same = False
    for k in a._datasets:
        if not np.array_equal(a[k], b[k]):
            print(f"{a['name']}/{k} differs")
            same = False
check("every field of every frame identical in particle-id order", same)
grids = [g for g in ET.parse("out3.xmf").getroot().iter("Grid") if g.get("GridType") == "Uniform"]
counts = [int(g.find("Topology").get("NumberOfElements")) for g in grids]
check("XDMF index counts match the frames", counts == [f["N"] for f in three])
sys.exit(1 if fail else 0)
