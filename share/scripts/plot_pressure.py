#!/usr/bin/python3
"""Scatter plot of mcsph particles coloured by pressure (or another field).

Like Fig. 5 of the MCSPH paper: particle positions in mm, equal aspect,
colour bar, time after first contact in microseconds in the title.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    import mcsph_h5  # noqa: E402
    from mcsph_h5 import McsphInputError, warn  # noqa: E402
except ImportError as _exc:
    print("%s: error: %s (run with /usr/bin/python3, which has numpy, "
          "h5py and matplotlib)" % (os.path.basename(sys.argv[0]), _exc),
          file=sys.stderr)
    sys.exit(2)

PROG = os.path.basename(sys.argv[0]) if sys.argv[0] else "plot_pressure.py"

# field -> (how to get it from a frame, scale to plotting units, colour-bar
#           label, tag used in the output file name)
FIELDS = {
    "p": ("p", 1e-9, "pressure (GPa)", "pressure"),
    "sigma_xx": ("sigma_xx", 1e-9, r"total stress $\sigma_{xx}$ (GPa)",
                 "sigma_xx"),
    "rho": ("rho", 1.0, r"density (kg/m$^3$)", "rho"),
    "vx": ("vx", 1.0, "x-velocity (m/s)", "vx"),
}

EPILOG = """\
frame selection: by default the last frame is plotted; --time picks the
frame nearest the given time (us after first contact, may be negative),
--step the frame with exactly that step number, --all every frame.  With
--all and no --vmin/--vmax one colour range is used for all frames.

colour range: --vmin/--vmax are in plotting units: GPa for p and sigma_xx,
kg/m^3 for rho, m/s for vx.  Default range: the 2nd and 98th percentiles of
the data, so that the bulk sets the colours and a few extreme particles (the
jet, the contact spike) do not flatten them; arrows on the colour bar show
values outside.

output: PREFIX_pressure_t{time:.2f}us.png for --field p, otherwise
PREFIX_{field}_t{time:.2f}us.png; PREFIX defaults to the input file name
without extension (in the input's directory).  Written names are printed.

several files: one figure with a panel per file (runs side by side, like
the paper's Fig. 6), each at the frame --time or --step selects (default:
its last), one colour range and one extent for all, titled by --labels
(default: the file names); written as PREFIX_{tag}_panels.png, PREFIX
defaulting to the first file's.  --all is for one file only.
Marker size: each particle is drawn as a disc of diameter sqrt(2)*dx,
dx = sqrt(m/rho) the side of the area it represents (m is per metre depth),
so a lattice is covered without gaps; dx falls back to h/1.3 if m or rho
is missing.

exit status: 0 success, 2 bad usage or missing/unreadable/malformed input.
examples:
  plot_pressure.py out.h5                  # last frame
  plot_pressure.py out.h5 --time 2.5 --vmin -2 --vmax 12
  plot_pressure.py out.h5 --all --out frames/impact
  plot_pressure.py a.h5 b.h5 --labels "MCSPH,SAV2" --time 8 --out fig6
"""


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog=PROG, description=__doc__.strip().splitlines()[0],
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", metavar="FILE.h5", nargs="+",
                    help="mcsph HDF5 snapshot file (several: one panel each)")
    sel = ap.add_mutually_exclusive_group()
    sel.add_argument("--time", type=float, metavar="T_us",
                     help="plot the frame nearest this time (microseconds)")
    sel.add_argument("--step", type=int, metavar="N",
                     help="plot the frame with this step number")
    sel.add_argument("--all", action="store_true", help="plot every frame")
    ap.add_argument("--field", choices=sorted(FIELDS), default="p",
                    help="quantity to colour by (default: p)")
    ap.add_argument("--out", metavar="PREFIX",
                    help="output file prefix (default: input stem)")
    ap.add_argument("--vmin", type=float, help="lower colour limit (GPa for "
                    "p/sigma_xx, kg/m^3 for rho, m/s for vx)")
    ap.add_argument("--vmax", type=float, help="upper colour limit (same units)")
    ap.add_argument("--cmap", default="turbo",
                    help="matplotlib colour map (default: turbo)")
    ap.add_argument("--dpi", type=int, default=150,
                    help="resolution of the PNG (default: 150)")
    ap.add_argument("--body", type=int, choices=(0, 1),
                    help="plot only this body (0 projectile, 1 target)")
    ap.add_argument("--labels", metavar="A,B,...",
                    help="panel titles, one per file (several files)")
    ap.add_argument("--cols", type=int, default=5,
                    help="panels per row (several files; default: 5)")
    ap.add_argument("--window", metavar="X0,X1,Y0,Y1",
                    help="the region shown, in mm (several files; default: "
                    "all particles)")
    a = ap.parse_args(argv)
    if len(a.file) > 1 and a.all:
        ap.error("--all plots every frame of one file; give one file")
    if a.labels is not None:
        a.labels = [t.strip() for t in a.labels.split(",")]
        if len(a.labels) != len(a.file):
            ap.error("--labels has %d names for %d files"
                     % (len(a.labels), len(a.file)))
    if a.cols < 1:
        ap.error("--cols must be at least 1")
    if a.window is not None:
        try:
            a.window = [float(t) for t in a.window.split(",")]
        except ValueError:
            a.window = []
        if len(a.window) != 4 or not (a.window[0] < a.window[1] and
                                      a.window[2] < a.window[3]):
            ap.error("--window needs X0,X1,Y0,Y1 in mm with X0 < X1, Y0 < Y1")
    if a.vmin is not None and a.vmax is not None and a.vmin >= a.vmax:
        ap.error("--vmin must be smaller than --vmax")
    if a.dpi < 20 or a.dpi > 1200:
        ap.error("--dpi must be between 20 and 1200")
    return a


def frame_data(frame, field, body=None):
    """Positions (mm), values (plotting units), marker side (mm)."""
    import numpy as np
    key, scale = FIELDS[field][0], FIELDS[field][1]
    if key not in frame:
        raise McsphInputError("frame %s has no field '%s' (has: %s)" % (
            frame.group, key, " ".join(frame._datasets)))
    frame.check_consistent()
    x = frame["x"] * 1e3
    val = np.asarray(frame[key], dtype=float) * scale
    side = None
    if "dx" in frame:
        side = frame["dx"] * 1e3
        if not np.all(np.isfinite(side) & (side > 0)):
            side = None
    if side is None:
        if "h" in frame:
            side = frame["h"] * 1e3 / 1.3
        else:
            side = np.full(len(val), np.nan)
    if body is not None:
        if "body" not in frame:
            raise McsphInputError("frame %s has no 'body' dataset" % frame.group)
        keep = np.rint(frame["body"]).astype(int) == body
        x, val, side = x[keep], val[keep], side[keep]
    return x, val, side


def robust_range(values):
    import numpy as np
    v = np.concatenate([np.ravel(a) for a in values]) if values else np.array([])
    v = v[np.isfinite(v)]
    if v.size == 0:
        return 0.0, 1.0
    lo, hi = np.percentile(v, [2.0, 98.0])
    if hi <= lo:
        lo, hi = v.min(), v.max()
    if hi <= lo:          # constant field (e.g. before contact)
        pad = max(abs(lo) * 0.05, 1e-3)
        lo, hi = lo - pad, hi + pad
    return float(lo), float(hi)


def colour_range(a, values):
    """--vmin/--vmax, the missing one from the data's robust range."""
    if a.vmin is not None and a.vmax is not None:
        return a.vmin, a.vmax
    lo, hi = robust_range(values)
    vmin = lo if a.vmin is None else a.vmin
    vmax = hi if a.vmax is None else a.vmax
    if vmin >= vmax:
        raise McsphInputError(
            "colour range is empty (vmin %.4g >= vmax %.4g); give both "
            "--vmin and --vmax" % (vmin, vmax))
    return vmin, vmax


def sides_or_estimate(x, side):
    """The particles' sides, or with no size information at all one side
    estimated from the bounding box."""
    import numpy as np
    if not np.all(np.isnan(side)):
        return side
    ext = np.ptp(x, axis=0)
    return np.full(len(side), np.sqrt(max(ext[0] * ext[1], 1e-12) /
                                      max(len(side), 1)))


def plot_frame(frame, x, val, side, field, vmin, vmax, cmap, dpi, outname,
               partial):
    import numpy as np
    import matplotlib.pyplot as plt

    finite = np.isfinite(x).all(axis=1)
    if not finite.all():
        warn("%s: %d particles with non-finite position skipped"
             % (frame.group, int((~finite).sum())))
        x, val, side = x[finite], val[finite], side[finite]
    side = sides_or_estimate(x, side)
    smax = np.nanmax(side)
    lo, hi = x.min(axis=0) - smax, x.max(axis=0) + smax
    span = hi - lo
    margin = 0.03 * span.max()
    lo, hi = lo - margin, hi + margin
    span = hi - lo
    # figure shaped like the data; 7 inch wide plotting area
    aspect = span[1] / span[0]
    w = 7.0
    hgt = min(max(w * aspect, 2.5), 9.0)
    if w * aspect > 9.0:
        w = 9.0 / aspect
        w = max(w, 3.0)
    fig, ax = plt.subplots(figsize=(w + 1.6, hgt + 0.9), dpi=dpi)
    sc = ax.scatter(x[:, 0], x[:, 1], c=val, s=1.0,
                    cmap=cmap, vmin=vmin, vmax=vmax, marker="o",
                    linewidths=0, rasterized=True)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    vfin = val[np.isfinite(val)]
    extend = "neither"
    if vfin.size:
        below, above = vfin.min() < vmin, vfin.max() > vmax
        extend = {(True, True): "both", (True, False): "min",
                  (False, True): "max"}.get((below, above), "neither")
    cb = fig.colorbar(sc, ax=ax, extend=extend, shrink=0.9, pad=0.02)
    cb.set_label(FIELDS[field][2])
    name = FIELDS[field][2].split(" (")[0]
    name = name[0].upper() + name[1:]
    title = "%s, t = %.2f µs (step %d)" % (name, frame["time_us"],
                                           frame["step"])
    if partial:
        title += "  [incomplete run]"
    ax.set_title(title)
    # marker size: disc circumscribing the particle's square cell
    # (diameter sqrt(2) * side, side = sqrt(m/rho)): no gaps on a lattice
    fig.canvas.draw()
    p0 = ax.transData.transform((0.0, 0.0))
    p1 = ax.transData.transform((1.0, 0.0))
    pts_per_mm = abs(p1[0] - p0[0]) * 72.0 / fig.dpi
    diam = side * np.sqrt(2.0) * pts_per_mm
    diam = np.where(np.isfinite(diam), diam, np.nanmedian(diam))
    sc.set_sizes(np.maximum(diam, 0.3) ** 2)
    fig.savefig(outname, dpi=dpi, bbox_inches="tight")
    plt.close(fig)


def select_frame(path, frames, a):
    """The frame of one file that --step or --time picks, else its last."""
    if a.step is not None:
        chosen = [f for f in frames if f["step"] == a.step]
        if not chosen:
            raise McsphInputError(
                "no frame with step %d in %s (steps %d..%d, %d frames)"
                % (a.step, path, frames[0]["step"], frames[-1]["step"],
                   len(frames)))
        return chosen[0]
    if a.time is not None:
        return mcsph_h5.nearest_frame(frames, a.time)
    return frames[-1]


def plot_panels(a):
    """One figure, a panel per file at the selected frame: one colour range,
    one extent (the union of the panels'), marker sizes as plot_frame's."""
    import numpy as np
    import matplotlib.pyplot as plt
    labels = a.labels or [os.path.basename(f) for f in a.file]
    panels = []
    for path, label in zip(a.file, labels):
        frames = mcsph_h5.read_frames(path)
        if not mcsph_h5.is_complete(path):
            warn("%s has no 'complete' attribute: partial run" % path)
            label += " [incomplete run]"
        fr = select_frame(path, frames, a)
        x, val, side = frame_data(fr, a.field, a.body)
        keep = np.isfinite(x).all(axis=1)
        if not keep.any():
            raise McsphInputError("%s: frame %s has no particle to plot"
                                  % (path, fr.group))
        x, val, side = x[keep], val[keep], side[keep]
        side = sides_or_estimate(x, side)
        panels.append((label, fr, x, val, side))
    vmin, vmax = colour_range(a, [p[3] for p in panels])
    smax = max(np.nanmax(p[4]) for p in panels)
    lo = np.min([p[2].min(axis=0) for p in panels], axis=0) - smax
    hi = np.max([p[2].max(axis=0) for p in panels], axis=0) + smax
    margin = 0.03 * (hi - lo).max()
    lo, hi = lo - margin, hi + margin
    if a.window is not None:
        lo = np.array([a.window[0], a.window[2]])
        hi = np.array([a.window[1], a.window[3]])
    cols = min(a.cols, len(panels))
    rows = (len(panels) + cols - 1) // cols
    w = 3.2
    hgt = min(max(w * (hi[1] - lo[1]) / (hi[0] - lo[0]), 1.5), 6.0)
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols + 1.2,
                                                  (hgt + 0.6) * rows),
                             dpi=a.dpi, squeeze=False)
    scs = []
    for k, ax in enumerate(axes.flat):
        if k >= len(panels):
            ax.axis("off")
            continue
        label, fr, x, val, side = panels[k]
        sc = ax.scatter(x[:, 0], x[:, 1], c=val, s=1.0, cmap=a.cmap,
                        vmin=vmin, vmax=vmax, marker="o", linewidths=0,
                        rasterized=True)
        scs.append((ax, sc, side))
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title("%s\nt = %.2f µs" % (label, fr["time_us"]), fontsize=9)
        ax.tick_params(labelsize=7)
        if k % cols == 0:
            ax.set_ylabel("y (mm)", fontsize=8)
        if k >= len(panels) - cols:
            ax.set_xlabel("x (mm)", fontsize=8)
    allv = np.concatenate([p[3][np.isfinite(p[3])] for p in panels])
    extend = {(True, True): "both", (True, False): "min",
              (False, True): "max"}.get(
        (bool(allv.size) and allv.min() < vmin,
         bool(allv.size) and allv.max() > vmax), "neither")
    cb = fig.colorbar(scs[0][1], ax=axes.ravel().tolist(), extend=extend,
                      shrink=0.9, pad=0.02)
    cb.set_label(FIELDS[a.field][2])
    fig.canvas.draw()
    for ax, sc, side in scs:
        p0 = ax.transData.transform((0.0, 0.0))
        p1 = ax.transData.transform((1.0, 0.0))
        diam = side * np.sqrt(2.0) * abs(p1[0] - p0[0]) * 72.0 / fig.dpi
        diam = np.where(np.isfinite(diam), diam, np.nanmedian(diam))
        sc.set_sizes(np.maximum(diam, 0.3) ** 2)
    out = "%s_%s_panels.png" % (mcsph_h5.output_prefix(a.out, a.file[0]),
                                FIELDS[a.field][3])
    try:
        fig.savefig(out, dpi=a.dpi, bbox_inches="tight")
    except OSError as exc:
        raise McsphInputError("cannot write %s (%s)" % (out, exc))
    plt.close(fig)
    print(out)


def run(a):
    """The script's work for parsed arguments a; errors are raised, not printed."""
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401
    if a.cmap not in matplotlib.colormaps:
        raise McsphInputError("unknown colour map '%s'" % a.cmap)

    if len(a.file) > 1:
        plot_panels(a)
        return
    path = a.file[0]
    frames = mcsph_h5.read_frames(path)
    partial = not mcsph_h5.is_complete(path)
    if partial:
        warn("%s has no 'complete' attribute: partial run, plotting "
             "what is there" % path)
    chosen = frames if a.all else [select_frame(path, frames, a)]

    data = []
    for fr in chosen:
        x, val, side = frame_data(fr, a.field, a.body)
        if len(val) == 0:
            warn("frame %s has no particles; skipped" % fr.group)
            continue
        data.append((fr, x, val, side))
    if not data:
        raise McsphInputError("nothing to plot")

    vmin, vmax = colour_range(a, [d[2] for d in data])

    prefix = mcsph_h5.output_prefix(a.out, path)
    tag = FIELDS[a.field][3]
    used = set()
    for fr, x, val, side in data:
        t = fr["time_us"]
        if np.isfinite(t):
            out = "%s_%s_t%.2fus.png" % (prefix, tag, t)
        else:
            out = "%s_%s_step%06d.png" % (prefix, tag, fr["step"])
        if out in used:   # two frames round to the same time
            out = out[:-4] + "_step%06d.png" % fr["step"]
        used.add(out)
        try:
            plot_frame(fr, x, val, side, a.field, vmin, vmax, a.cmap,
                       a.dpi, out, partial)
        except OSError as exc:
            raise McsphInputError("cannot write %s (%s)" % (out, exc))
        print(out)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    return mcsph_h5.run_cli(PROG, run, a)


if __name__ == "__main__":
    sys.exit(main())
