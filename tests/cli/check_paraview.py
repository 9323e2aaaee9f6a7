"""check_paraview.py XVFB MPIEXEC MCSPH WORKDIR (run with ParaView's Python: pvpython --no-mpi check_paraview.py ...):
opens the XDMF index of three short runs with each of ParaView's XDMF readers (XDMFReader, Xdmf3ReaderS, the one
ParaView picks for .xmf, and Xdmf3ReaderT) and compares, for every time step, the points and every point and cell
array ParaView lists with the HDF5 file read with h5py, particles matched by id:
- high_velocity on 2 ranks (strength, plasticity and the energy equation: every attribute; the rows of a frame
  written rank by rank);
- the Sod scene (a fluid: no stress attributes);
- the rubber rings without the energy equation (no internal_energy).
The expected values come from the file's own datasets, with the stress components taken from S (N, 4), whose
columns are [S_xx S_xy S_yy S_zz], and the von Mises stress recomputed from them, so a component written under the
wrong name fails. Then renders the high_velocity run with share/scripts/render_paraview.py (the script of the
README's picture) to WORKDIR/paraview_high_velocity.png and checks that it shows the particles, not a blank plot.
The rendering gets a virtual X server of its own, XVFB (Xvfb), started with -displayfd: the server takes a free
display itself, where xvfb-run -a can pick the display of an xvfb-run started at the same moment and lose it."""
import atexit
import ctypes
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRCDIR = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(SRCDIR, "share", "scripts"))
xvfb, mpiexec, exe, work = sys.argv[1:5]


def die_with_this_process():  # the X server gets SIGTERM when the test ends, however it ends (PR_SET_PDEATHSIG)
    import ctypes
    import signal

    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)


rfd, wfd = os.pipe()
server = subprocess.Popen([xvfb, "-displayfd", str(wfd), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                          pass_fds=(wfd,), preexec_fn=die_with_this_process, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
os.close(wfd)
with os.fdopen(rfd) as pipe:
    display = pipe.readline().strip()
if not display.isdigit():
    print(f"check_paraview.py: {xvfb} did not start (exit code {server.wait()})")
    sys.exit(1)
atexit.register(server.terminate)
os.environ["DISPLAY"] = f":{display}"
try:
    import h5py  # Debian's serial HDF5; ParaView's readers load the Open MPI one beside it
    import numpy as np
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
except ImportError as e:
    print(f"check_paraview.py: {e}: run it with pvpython (Debian packages paraview python3-paraview, with "
          "python3-h5py and python3-numpy; share/bootstrap.sh test installs them)")
    sys.exit(1)

import render_paraview  # noqa: E402

os.makedirs(work, exist_ok=True)
os.chdir(work)
fail = []


def check(what, ok):
    print(f"{what}: {'yes' if ok else 'no'}")
    if not ok:
        fail.append(what)
    return ok


# The XDMF attributes: name -> the values they must hold, from a frame's datasets g (in the file's row order), or
# None when the pipeline does not have the field (then the attribute must not be listed).
def s_col(c):
    return lambda g: g["S"][()][:, c] if "S" in g else None


def von_mises(g):
    if "S" not in g:
        return None
    S = g["S"][()]
    return np.sqrt(1.5 * (S[:, 0] ** 2 + S[:, 2] ** 2 + S[:, 3] ** 2 + 2 * S[:, 1] ** 2))


EXPECTED = {
    "velocity": lambda g: g["v"][()],
    "density": lambda g: g["rho"][()],
    "pressure": lambda g: g["p"][()],
    "internal_energy": lambda g: g["e"][()] if "e" in g else None,
    "von_mises": von_mises,
    "sigma_xx": lambda g: (g["S"][()][:, 0] if "S" in g else 0.0) - g["p"][()],
    "S_xx": s_col(0),
    "S_xy": s_col(1),
    "S_yy": s_col(2),
    "S_zz": s_col(3),
    "smoothing_length": lambda g: g["h"][()],
    "mass": lambda g: g["m"][()],
    "body": lambda g: g["body"][()],
    "particle_id": lambda g: g["pid"][()],
}
RTOL = {"von_mises": 1e-12}  # recomputed here; everything else is read back bit for bit
READERS = (("XDMFReader", "FileNames"), ("Xdmf3ReaderS", "FileName"), ("Xdmf3ReaderT", "FileName"))


def run(name, args, nsize=1):
    cmd = ([mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", str(nsize)] if nsize > 1 else []) + [exe]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    r = subprocess.run(cmd + args + ["-mcsph_view_swarm", f"hdf5:{name}.h5", "-mcsph_monitor_progress", "0"], env=env,
                       capture_output=True, text=True)
    if not check(f"{name}: the run exits 0", r.returncode == 0):
        print(r.stdout[-3000:], r.stderr[-3000:])
        sys.exit(1)


def frames(path):
    """(time, group) of every frame, in step order."""
    f = h5py.File(path, "r")
    gs = sorted(f["frames"].values(), key=lambda g: int(g.attrs["step"][()].reshape(-1)[0]))
    return f, [(float(g.attrs["time"][()].reshape(-1)[0]), g) for g in gs]


def arrays(attrs):
    return {attrs.GetArrayName(i): vtk_to_numpy(attrs.GetArray(i)) for i in range(attrs.GetNumberOfArrays())}


def compare(name, reader_name, prop):
    f, fr = frames(f"{name}.h5")
    reader = getattr(simple, reader_name)(**{prop: [os.path.abspath(f"{name}.xmf")]})
    reader.UpdatePipelineInformation()
    tag = f"{name}, {reader_name}"
    times = render_paraview.times_of(reader)
    check(f"{tag}: the time steps are the frames' times ({len(fr)})",
          len(times) == len(fr) and np.allclose(times, [t for t, _ in fr], rtol=1e-9, atol=0))
    ok, order_kept, listed = True, True, set()
    for (t, g), tv in zip(fr, times):
        reader.UpdatePipeline(tv)
        data = reader.GetClientSideObject().GetOutputDataObject(0)
        if data.IsA("vtkMultiBlockDataSet"):
            data = data.GetBlock(0)
        where = f"{tag}, {g.name}"
        n = g["rho"].shape[0]
        pd, cd = arrays(data.GetPointData()), arrays(data.GetCellData())
        listed |= set(pd)
        if data.GetNumberOfPoints() != n or "particle_id" not in pd:
            print(f"{where}: {data.GetNumberOfPoints()} points for {n} particles, arrays {sorted(pd)}")
            ok = False
            continue
        pid = g["pid"][()]
        order_kept = order_kept and np.array_equal(pd["particle_id"], pid)
        pv_rows, h5_rows = np.argsort(pd["particle_id"], kind="stable"), np.argsort(pid, kind="stable")
        if not np.array_equal(pd["particle_id"][pv_rows], pid[h5_rows]):
            print(f"{where}: ParaView's particle ids are not the file's")
            ok = False
            continue
        xyz = vtk_to_numpy(data.GetPoints().GetData())
        want = np.column_stack([g["x"][()], np.zeros(n)])
        if not np.array_equal(xyz[pv_rows], want[h5_rows]):
            print(f"{where}: the points are not x")
            ok = False
        if cd:
            print(f"{where}: cell arrays {sorted(cd)} (none written)")
            ok = False
        expected = {k: fn(g) for k, fn in EXPECTED.items()}
        expected = {k: v for k, v in expected.items() if v is not None}
        if set(pd) != set(expected):
            print(f"{where}: ParaView lists {sorted(pd)}; the file calls for {sorted(expected)}")
            ok = False
        for k in sorted(set(pd) & set(expected)):
            got, exp = pd[k][pv_rows], np.asarray(expected[k])[h5_rows]
            if k == "velocity" and got.shape[1:] == (3,):  # XDMFReader pads a 2-component vector with v_z = 0
                exp = np.column_stack([exp, np.zeros(n)])
            if got.shape != exp.shape:
                print(f"{where}: {k} has shape {got.shape}, the file {exp.shape}")
                ok = False
            elif k in RTOL:
                scale = max(np.abs(exp).max(), 1e-300)
                if not np.allclose(got, exp, rtol=RTOL[k], atol=RTOL[k] * scale):
                    print(f"{where}: {k} differs from the file by up to {np.abs(got - exp).max() / scale:.3g} "
                          "(relative)")
                    ok = False
            elif not np.array_equal(got, exp):
                print(f"{where}: {k} differs from the file ({np.count_nonzero(got != exp)} values)")
                ok = False
    check(f"{tag}: every array of every step holds the file's values ({len(listed)}: {' '.join(sorted(listed))})",
          ok and len(times) == len(fr))
    print(f"{tag}: ParaView keeps the file's point order: {'yes' if order_kept else 'no (matched by particle id)'}")
    simple.Delete(reader)
    f.close()
    return listed


scenes = os.path.join(SRCDIR, "options", "scenes")
run("high_velocity", ["-mcsph_case", "high_velocity", "-mcsph_dx", "0.5e-3", "-ts_max_time", "1e-6",
                      "-mcsph_view_interval", "100", "-mcsph_strict"], nsize=2)
run("sod", ["-options_file", os.path.join(scenes, "sod.opts"), "-ts_max_steps", "20", "-mcsph_view_interval", "10"])
run("rings", ["-options_file", os.path.join(scenes, "rubber_rings.opts"), "-mcsph_effect_energy", "auto",
              "-ts_max_steps", "20", "-mcsph_view_interval", "10"])
seen = {}
for name in ("high_velocity", "sod", "rings"):
    for reader_name, prop in READERS:
        seen[(name, reader_name)] = compare(name, reader_name, prop)
check("high_velocity: every attribute is there", all(seen[("high_velocity", r)] == set(EXPECTED) for r, _ in READERS))
stress = {"von_mises", "S_xx", "S_xy", "S_yy", "S_zz"}
check("sod (no strength): no stress attribute, internal_energy there",
      all(not (seen[("sod", r)] & stress) and "internal_energy" in seen[("sod", r)] for r, _ in READERS))
check("rings (no energy equation): no internal_energy, the stress there",
      all("internal_energy" not in seen[("rings", r)] and stress <= seen[("rings", r)] for r, _ in READERS))

# The picture: the script the README's figure comes from, on the high_velocity run at its last frame.
png = os.path.join(work, "paraview_high_velocity.png")
if os.path.exists(png):
    os.remove(png)
# The X server must accept a client before VTK opens its window (VTK aborts the process on a failed connection; seen
# on a loaded machine): up to 10 s of XOpenDisplay attempts, then a clear failure instead of the abort.
x11 = ctypes.CDLL("libX11.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
for _ in range(40):
    xd = x11.XOpenDisplay(os.environ["DISPLAY"].encode())
    if xd:
        x11.XCloseDisplay(xd)
        break
    time.sleep(0.25)
if not xd:
    print(f"check_paraview.py: the X server on {os.environ['DISPLAY']} accepts no client (alive: {server.poll() is None})")
    sys.exit(1)
info = render_paraview.render("high_velocity.xmf", 1.0, png)
check("render_paraview.py writes the PNG", os.path.isfile(png))
if os.path.isfile(png):
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int).reshape(h, w, 3)[::-1]  # top row first
    x0, y0, x1, y1 = info["box"]
    plot = px[y0:y1, x0:x1]
    # the particles are coloured (the text, the axes and the background are grey)
    drawn = (plot.max(axis=2) - plot.min(axis=2) > 60).mean()
    check(f"the PNG is 1200x700 ({w}x{h})", (w, h) == (1200, 700))
    check(f"the PNG shows the particles ({100 * drawn:.1f}% of the plot coloured)", drawn > 0.02)
sys.exit(1 if fail else 0)
