#!/usr/bin/python3
"""Self-test of the mcsph plotting scripts on synthetic data.

Writes a synthetic snapshot file (disc projectile hitting a plate, three
frames, one with (N,1)/(N*2,) shaped datasets as PETSc may write them),
gauge and conservation tables in a temporary directory, runs
plot_pressure.py (one file, and several as panels), plot_gauges.py and
plot_conservation.py on them and checks
the PNGs exist and are non-trivial (> 10 kB) and that user mistakes give
exit code 2 with a message and no traceback.

Exit status: 0 all checks passed, 1 a check failed, 77 skipped (h5py,
numpy or matplotlib cannot be imported; CTest SKIP_RETURN_CODE 77).
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
MIN_PNG_BYTES = 10 * 1024

GAUGE_X0_MM = (1.8125, 5.4375, 9.0625, 12.6875, 16.3125)
RHO0 = 2700.0          # aluminium, kg/m^3
US = 6.4               # shock speed, mm/us (= km/s)
UP = 0.5               # particle velocity behind the shock, mm/us
P0 = RHO0 * US * UP * 1e6   # Pa, ~8.6 GPa


# --------------------------------------------------------------------------
# synthetic inputs
# --------------------------------------------------------------------------
def _particles(np):
    """Disc (body 0, radius 5 mm, dx 0.125 mm) left of x=0 and a plate
    (body 1, 18.125 mm thick, 30 mm high, dx ~0.25 mm) right of it (SI)."""
    R, dxp = 5e-3, 0.125e-3
    n = int(np.ceil(R / dxp))
    g = (np.arange(-n, n) + 0.5) * dxp
    X, Y = np.meshgrid(g, g, indexing="ij")
    inside = X ** 2 + Y ** 2 < R ** 2
    disc = np.column_stack([X[inside] - R, Y[inside]])
    T, H, nx = 18.125e-3, 30e-3, 72
    dxt = T / nx
    ny = int(round(H / dxt))
    gx = (np.arange(nx) + 0.5) * dxt
    gy = (np.arange(ny) + 0.5) * dxt - H / 2
    X, Y = np.meshgrid(gx, gy, indexing="ij")
    plate = np.column_stack([X.ravel(), Y.ravel()])
    x = np.vstack([disc, plate])
    body = np.concatenate([np.zeros(len(disc)), np.ones(len(plate))])
    h = np.concatenate([np.full(len(disc), 1.3 * dxp),
                        np.full(len(plate), 1.3 * dxt)])
    m = np.concatenate([np.full(len(disc), RHO0 * dxp ** 2),
                        np.full(len(plate), RHO0 * dxt ** 2)])
    return x, body, h, m


def _frame_fields(np, x0, body, h, m, t_us, rng):
    """Plausible fields at time t_us after contact (contact point at 0,0)."""
    x = x0.copy()
    proj = body == 0
    v = np.zeros_like(x)
    v[proj, 0] = 2 * UP * 1e3                    # 1 km/s impact
    if t_us > 0:
        x[proj, 0] += UP * 1e-3 * t_us           # projectile moves on ...
        pen = x[proj, 0] > 0                     # ... and is flattened
        x[np.where(proj)[0][pen], 0] *= 0.15
    else:
        x[proj, 0] += 2 * UP * 1e-3 * t_us       # still approaching
    r_mm = np.hypot(x[:, 0], x[:, 1]) * 1e3
    front = US * max(t_us, 0.0)
    if t_us > 0:
        behind = np.clip(front - r_mm, 0, None)
        shape = np.exp(-behind / 8.0)
        shape *= np.exp(-np.clip(r_mm - front, 0, None) / 0.15)
        p = P0 * shape * 4.0 / (4.0 + r_mm)
        # release (tension) from the target's free rear face at x = 18.125
        xr = 2 * 18.125 - x[:, 0] * 1e3
        rel = np.hypot(xr, x[:, 1] * 1e3) < front
        p[rel & (body == 1)] -= 1.2e9 * (4.0 / (4.0 + r_mm[rel & (body == 1)]))
    else:
        p = np.zeros(len(x))
    p += 5e6 * rng.standard_normal(len(x))
    rho = RHO0 * (1.0 + p / 76e9)
    dirn = np.column_stack([x[:, 0], x[:, 1]]) / np.maximum(
        r_mm[:, None] * 1e-3, 1e-9)
    vmag = p / (RHO0 * US * 1e3)
    v[~proj] += vmag[~proj, None] * dirn[~proj]
    v[proj, 0] -= vmag[proj]
    e = 0.5 * (vmag ** 2)
    S = np.zeros((len(x), 4))
    S[:, 0] = -0.2e9 * np.tanh(p / 1e9)
    S[:, 2] = 0.1e9 * np.tanh(p / 1e9)
    S[:, 3] = -(S[:, 0] + S[:, 2])
    S[:, 1] = 0.05e9 * np.tanh(p / 1e9) * np.sign(x[:, 1])
    return dict(x=x, v=v, rho=rho, e=e, p=p, S=S, sigma_xx=S[:, 0] - p,
                h=h.copy(), m=m.copy())


def make_h5(path, complete=True, seed=1):
    """Synthetic snapshot file in the solver's layout; returns frame info."""
    import numpy as np
    import h5py
    rng = np.random.default_rng(seed)
    x0, body, h, m = _particles(np)
    pid = np.arange(len(x0), dtype=float)
    info = []
    with h5py.File(path, "w") as f:
        fr = f.create_group("frames")
        for k, (step, t_us) in enumerate(((0, -0.5), (120, 1.0), (310, 2.5))):
            d = _frame_fields(np, x0, body, h, m, t_us, rng)
            d["body"], d["pid"] = body.copy(), pid.copy()
            if k == 2:                           # some particles removed
                keep = np.ones(len(x0), bool)
                keep[rng.choice(len(x0), 37, replace=False)] = False
                d = {n: a[keep] for n, a in d.items()}
            g = fr.create_group("step_%06d" % step)
            if k == 1:
                # PETSc-ish oddities: (N,1) scalars, flattened (N*2,) blocks,
                # time attribute as a 1-element array
                g.attrs["time"] = np.array([t_us * 1e-6])
                g.attrs["step"] = np.array([step], dtype=np.int32)
                for n, a in d.items():
                    if a.ndim == 1:
                        a = a.reshape(-1, 1)
                    elif n in ("x", "v"):
                        a = a.reshape(-1)
                    g.create_dataset(n, data=a)
            else:
                g.attrs["time"] = np.float64(t_us * 1e-6)
                g.attrs["step"] = np.int64(step)
                for n, a in d.items():
                    g.create_dataset(n, data=a)
            info.append((step, t_us, len(d["p"])))
        if complete:
            f.attrs["complete"] = np.int32(1)
    return info


def make_gauges(path, shift_us=0.0, smooth=0.05, scale=1.0, seed=2):
    """Synthetic gauge table (long format) with a decaying shock."""
    import numpy as np
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 6.0 + 1e-9, 0.02)
    with open(path, "w") as fh:
        fh.write("# mcsph gauge history (synthetic)\n")
        fh.write("# t_us gauge x0_mm p_GPa rho_kg_m3 vx_m_s sigma_xx_GPa\n")
        for ti in t:
            for gi, x0 in enumerate(GAUGE_X0_MM, start=1):
                ta = x0 / US + shift_us
                amp = scale * P0 * 1e-9 * 2.0 / (2.0 + x0)
                rise = 0.5 * (1 + np.tanh((ti - ta) / smooth))
                decay = np.exp(-np.clip(ti - ta, 0, None) / 1.2)
                p = amp * rise * decay + 0.02 * rng.standard_normal()
                rho = RHO0 * (1 + p / 76.0)
                vx = p * 1e9 / (RHO0 * US * 1e3)
                sxx = -p - 0.2 * np.tanh(p)
                fh.write("%.4f %d %.4f %.6e %.6e %.6e %.6e\n"
                         % (ti, gi, x0, p, rho, vx, sxx))


def make_cons(path, seed=3):
    """Synthetic conservation table: KE -> IE with a small energy drift."""
    import numpy as np
    rng = np.random.default_rng(seed)
    mass = 0.5
    v0 = 1000.0
    ke0 = 0.5 * mass * 0.12 * v0 ** 2
    with open(path, "w") as fh:
        fh.write("# mcsph conservation history (synthetic)\n")
        fh.write("# step t_us mass px py kinetic internal total\n")
        for i, step in enumerate(range(0, 2001, 20)):
            t_us = -1.0 + step * 0.004
            frac = 0.0 if t_us < 0 else 0.35 * (1 - np.exp(-t_us / 2.0))
            ke = ke0 * (1 - frac)
            ie = ke0 * frac
            drift = 2e-4 * max(t_us, 0) / 7.0 + 1e-6 * rng.standard_normal()
            tot = (ke + ie) * (1 + drift)
            px = mass * 0.12 * v0 * (1 + 1e-7 * rng.standard_normal())
            py = 1e-9 * rng.standard_normal()
            fh.write("%d %.6f %.12e %.12e %.12e %.12e %.12e %.12e\n"
                     % (step, t_us, mass, px, py, ke, ie, tot))


# --------------------------------------------------------------------------
# test driver
# --------------------------------------------------------------------------
class Checker:
    def __init__(self, workdir, python, verbose):
        self.dir = workdir
        self.py = python
        self.verbose = verbose
        self.failures = []
        self.env = dict(os.environ, MPLBACKEND="Agg",
                        MPLCONFIGDIR=os.path.join(workdir, ".mplconfig"))

    def run(self, script, *args):
        cmd = [self.py, os.path.join(HERE, script)] + list(args)
        r = subprocess.run(cmd, cwd=self.dir, env=self.env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=300)
        if self.verbose:
            print("$ " + " ".join(cmd[1:]))
            for line in (r.stdout + r.stderr).splitlines():
                print("    " + line)
            print("    -> exit %d" % r.returncode)
        return r

    def check(self, cond, what):
        print(("ok     " if cond else "FAILED ") + what)
        if not cond:
            self.failures.append(what)
        return cond

    def expect_pngs(self, r, what, count=None):
        ok = self.check(r.returncode == 0 and "Traceback" not in r.stderr,
                        "%s: exit 0 (got %d)%s" % (
                            what, r.returncode,
                            "" if r.returncode == 0 else ": " + r.stderr[-400:]))
        if not ok:
            return []
        names = [l.strip() for l in r.stdout.splitlines()
                 if l.strip().endswith(".png")]
        if count is not None:
            self.check(len(names) == count, "%s: %d PNG(s) reported (want %d)"
                       % (what, len(names), count))
        for n in names:
            p = n if os.path.isabs(n) else os.path.join(self.dir, n)
            size = os.path.getsize(p) if os.path.isfile(p) else -1
            self.check(size > MIN_PNG_BYTES, "%s: %s exists, %d bytes > %d"
                       % (what, n, size, MIN_PNG_BYTES))
        return names

    def expect_usage_error(self, r, what):
        self.check(r.returncode == 2 and "Traceback" not in r.stderr
                   and "error" in r.stderr and r.stderr.strip() != "",
                   "%s: exit 2 with a message (got %d: %s)"
                   % (what, r.returncode, r.stderr.strip()[-200:]))


def run_tests(workdir, python, verbose):
    import numpy as np
    sys.path.insert(0, HERE)
    import mcsph_h5

    c = Checker(workdir, python, verbose)
    h5 = os.path.join(workdir, "out.h5")
    partial = os.path.join(workdir, "partial.h5")
    gauges = os.path.join(workdir, "gauges.txt")
    ref = os.path.join(workdir, "gauges_ref.txt")
    cons = os.path.join(workdir, "cons.txt")
    info = make_h5(h5, complete=True)
    make_h5(partial, complete=False)
    make_gauges(gauges)
    make_gauges(ref, shift_us=0.08, smooth=0.12, scale=0.93, seed=5)
    make_cons(cons)
    with open(os.path.join(workdir, "garbage.h5"), "w") as fh:
        fh.write("this is not HDF5\n")
    with open(os.path.join(workdir, "bad.txt"), "w") as fh:
        fh.write("# a b\n1 2\n3 x\n4 5\n")

    # --- module -----------------------------------------------------------
    frames = mcsph_h5.read_frames(h5)
    c.check([f["step"] for f in frames] == [s for s, _, _ in info],
            "read_frames: steps %s" % [f["step"] for f in frames])
    c.check(mcsph_h5.is_complete(h5) and not mcsph_h5.is_complete(partial),
            "is_complete distinguishes complete/partial files")
    shapes_ok = True
    for f, (step, t_us, n) in zip(frames, info):
        shapes_ok &= f["x"].shape == (n, 2) and f["v"].shape == (n, 2)
        shapes_ok &= f["S"].shape == (n, 4) and f["p"].shape == (n,)
        shapes_ok &= abs(f["time_us"] - t_us) < 1e-9 and f["N"] == n
        shapes_ok &= np.allclose(f["sigma_xx"], f["S"][:, 0] - f["p"])
    c.check(shapes_ok, "read_frames: canonical shapes for (N,), (N,1), (N*2,)")
    c.check(mcsph_h5.nearest_frame(frames, 1.3)["step"] == 120,
            "nearest_frame(1.3 us) is step 120")
    tab = mcsph_h5.read_table(cons)
    c.check(list(tab)[:3] == ["step", "t_us", "mass"] and tab["t_us"].size == 101,
            "read_table: header columns and row count")

    # --- plot_pressure ------------------------------------------------------
    names = c.expect_pngs(c.run("plot_pressure.py", h5), "pressure default", 1)
    c.check(names == [os.path.join(workdir, "out_pressure_t2.50us.png")],
            "pressure default: last frame, name out_pressure_t2.50us.png")
    c.expect_pngs(c.run("plot_pressure.py", h5, "--all", "--out",
                        os.path.join(workdir, "all", "f")), "pressure --all", 3)
    names = c.expect_pngs(c.run("plot_pressure.py", h5, "--time", "1.2",
                                "--vmin", "-1", "--vmax", "9"),
                          "pressure --time 1.2 (the (N,1) frame)", 1)
    c.check(names and names[0].endswith("_pressure_t1.00us.png"),
            "pressure --time picks the nearest frame (t = 1.00 us)")
    c.expect_pngs(c.run("plot_pressure.py", h5, "--step", "310", "--field",
                        "sigma_xx"), "pressure --field sigma_xx", 1)
    c.expect_pngs(c.run("plot_pressure.py", h5, "--field", "vx", "--step",
                        "120", "--out", "vx"), "pressure --field vx", 1)
    r = c.run("plot_pressure.py", partial, "--out", "partial")
    c.expect_pngs(r, "pressure on partial file", 1)
    c.check("warning" in r.stderr and "partial" in r.stderr,
            "pressure on partial file warns")
    c.expect_usage_error(c.run("plot_pressure.py", "nonexistent.h5"),
                         "pressure missing file")
    c.expect_usage_error(c.run("plot_pressure.py", "garbage.h5"),
                         "pressure non-HDF5 file")
    c.expect_usage_error(c.run("plot_pressure.py", h5, "--step", "7"),
                         "pressure unknown step")
    c.expect_usage_error(c.run("plot_pressure.py", h5, "--vmin", "3",
                               "--vmax", "1"), "pressure vmin > vmax")
    c.expect_usage_error(c.run("plot_pressure.py", gauges),
                         "pressure on a text file")
    # several files: one figure, a panel each
    names = c.expect_pngs(c.run("plot_pressure.py", h5, partial, "--labels",
                                "A,B", "--time", "2.5", "--window=-12,20,-16,16",
                                "--cols", "1", "--out", "panels"),
                          "pressure panels", 1)
    c.check([os.path.basename(n) for n in names] ==
            ["panels_pressure_panels.png"],
            "pressure panels: name panels_pressure_panels.png")
    c.expect_usage_error(c.run("plot_pressure.py", h5, partial, "--labels",
                               "A"), "pressure panels, labels too few")
    c.expect_usage_error(c.run("plot_pressure.py", h5, partial, "--all"),
                         "pressure panels with --all")
    c.expect_usage_error(c.run("plot_pressure.py", h5, partial, "--window",
                               "1,0,0,1"), "pressure panels, empty window")

    # --- plot_gauges --------------------------------------------------------
    c.expect_pngs(c.run("plot_gauges.py", gauges, "--reference", ref,
                        "--ref-label", "synthetic reference"),
                  "gauges with reference", 1)
    c.expect_pngs(c.run("plot_gauges.py", gauges, "--separate", "--out",
                        "sep"), "gauges --separate", 4)
    c.expect_usage_error(c.run("plot_gauges.py", "nonexistent.txt"),
                         "gauges missing file")
    c.expect_usage_error(c.run("plot_gauges.py", cons), "gauges wrong table")
    c.expect_usage_error(c.run("plot_gauges.py", gauges, "--reference",
                               "nope.txt"), "gauges missing reference")

    # --- plot_conservation ----------------------------------------------------
    r = c.run("plot_conservation.py", cons)
    c.expect_pngs(r, "conservation", 1)
    c.check("max_rel_energy_error" in r.stdout, "conservation prints summary")
    c.expect_usage_error(c.run("plot_conservation.py", "nonexistent.txt"),
                         "conservation missing file")
    c.expect_usage_error(c.run("plot_conservation.py", "bad.txt"),
                         "conservation malformed table")

    # --- --help ---------------------------------------------------------------
    for s in ("plot_pressure.py", "plot_gauges.py", "plot_conservation.py"):
        r = c.run(s, "--help")
        c.check(r.returncode == 0 and "usage" in r.stdout, "%s --help" % s)
    return c.failures


def main():
    ap = argparse.ArgumentParser(
        description=__doc__.strip().splitlines()[0],
        epilog="exit status: 0 pass, 1 fail, 77 skipped (missing modules)")
    ap.add_argument("--keep", metavar="DIR",
                    help="write inputs and PNGs to DIR and keep them "
                         "(default: a temporary directory, removed)")
    ap.add_argument("--python", default=sys.executable,
                    help="interpreter for the scripts (default: this one, %s)"
                         % sys.executable)
    ap.add_argument("-v", "--verbose", action="store_true",
                    help="show each command and its output")
    a = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import h5py  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as exc:
        print("SKIP: %s (run with /usr/bin/python3, which has numpy, h5py "
              "and matplotlib)" % exc)
        return 77
    if a.keep:
        workdir = os.path.abspath(a.keep)
        os.makedirs(workdir, exist_ok=True)
    else:
        workdir = tempfile.mkdtemp(prefix="mcsph_selftest_plots_")
    try:
        failures = run_tests(workdir, a.python, a.verbose)
    finally:
        if not a.keep:
            shutil.rmtree(workdir, ignore_errors=True)
    if failures:
        print("\n%d check(s) FAILED:" % len(failures))
        for f in failures:
            print("  " + f)
        return 1
    print("\nall checks passed" + (" (files in %s)" % workdir if a.keep else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
