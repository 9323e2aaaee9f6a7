#!/usr/bin/python3
"""Readers for mcsph output files (importable helper module).

Used by plot_pressure.py, plot_gauges.py, plot_conservation.py and by study
scripts.  Import it from a script in the same directory with::

    import os, sys
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import mcsph_h5

Contents
--------
read_frames(path, lazy=True)  -> list of Frame (dict-like, sorted by step)
read_table(path)              -> dict of numpy columns named by the '#' header
is_complete(path)             -> True if the root attribute complete == 1
output_prefix(out, path)      -> output prefix, its directory created
run_cli(prog, run, args)      -> exit code of a script's run(args): 0, 2 or 130
reshape_field(name, data)     -> numpy array in canonical shape
nearest_frame(frames, t_us)   -> the Frame whose time is nearest t_us
McsphInputError               -> raised for unreadable / malformed input

HDF5 snapshot layout (written by the solver through PETSc's HDF5 viewer)::

    /                       attr complete = 1 only for a cleanly finished run
    /frames/step_000123     attrs time (float64, s), step (int)
        x (N,2) m, v (N,2) m/s, v_prev (N,2) m/s, rho (N,) kg/m^3,
        e (N,) J/kg, p (N,) Pa, S (N,4) Pa [Sxx Sxy Syy Szz],
        S_xx S_yy S_xy S_zz (N,) Pa (the columns of S one by one),
        von_mises (N,) Pa (sqrt(3 J2), Szz included), sigma_xx (N,) Pa,
        h (N,) m, m (N,) kg/m, body (N,) float, pid (N,) float
    e is written only with the energy equation, S, its components and
    von_mises only with strength.

Particle order: a run on N ranks writes each frame rank by rank, so the rows of
a frame are in no particular order.  Frame puts every per-particle dataset in
particle-id (pid) order when it reads it, so a frame reads the same whatever the
number of ranks that wrote it.

PETSc may store 1-D vectors as (N,) or (N,1), blocked vectors as (N,bs) or
flattened (N*bs,), and with a leading time-step axis of length 1; all of
these are reshaped to (N,) resp. (N,bs) using the known block sizes below.

This module needs numpy; h5py is imported only when an HDF5 file is read,
so read_table() works without h5py.
"""

import os
import re
import sys
from collections.abc import Mapping

import numpy as np

__all__ = ["McsphInputError", "BLOCK_SIZES", "reshape_field", "read_frames",
           "read_table", "is_complete", "nearest_frame", "Frame",
           "check_readable", "warn", "run_cli", "output_prefix"]

#: Block size (components per particle) of every known particle dataset.
BLOCK_SIZES = {
    "x": 2, "v": 2, "v_prev": 2, "S": 4,
    "rho": 1, "e": 1, "p": 1, "sigma_xx": 1, "h": 1, "m": 1,
    "S_xx": 1, "S_yy": 1, "S_xy": 1, "S_zz": 1, "von_mises": 1,
    "body": 1, "pid": 1,
}

#: Fields that can be derived when not stored.
DERIVED = ("vx", "vy", "sigma_xx", "area", "dx")

FRAME_GROUP = "frames"
_STEP_RE = re.compile(r"^step_(\d+)$")


class McsphInputError(Exception):
    """Input file missing, unreadable or not in the expected format."""


def warn(msg):
    """Print a warning to stderr (scripts use this for non-fatal problems)."""
    prog = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "mcsph"
    print("%s: warning: %s" % (prog, msg), file=sys.stderr)


def output_prefix(out, path):
    """The output file prefix: out, or path without its extension; its
    directory is created if missing (McsphInputError if that fails)."""
    prefix = out if out is not None else os.path.splitext(path)[0]
    outdir = os.path.dirname(prefix)
    if outdir and not os.path.isdir(outdir):
        try:
            os.makedirs(outdir)
        except OSError as exc:
            raise McsphInputError("cannot create output directory %s (%s)"
                                  % (outdir, exc))
    return prefix


def run_cli(prog, run, args):
    """Run a plot script's work run(args) and turn its errors into exit codes.

    Bad input (McsphInputError) or a missing Python package (ImportError)
    prints "PROG: error: ..." on stderr and gives 2; Ctrl-C gives 130;
    success gives 0.
    """
    try:
        run(args)
    except McsphInputError as exc:
        print("%s: error: %s" % (prog, exc), file=sys.stderr)
        return 2
    except ImportError as exc:
        print("%s: error: %s (run with /usr/bin/python3)" % (prog, exc),
              file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return 0


def check_readable(path):
    """Raise McsphInputError unless path is an existing, readable file."""
    if not os.path.exists(path):
        raise McsphInputError("no such file: %s" % path)
    if not os.path.isfile(path):
        raise McsphInputError("not a regular file: %s" % path)
    if not os.access(path, os.R_OK):
        raise McsphInputError("file is not readable: %s" % path)


# --------------------------------------------------------------------------
# reshaping
# --------------------------------------------------------------------------
def reshape_field(name, data, bs=None):
    """Return data in canonical shape: (N,) for bs == 1, (N, bs) otherwise.

    Accepts (N,), (N,1), (N,bs), (N*bs,), (1,N,bs), (1,N*bs) and so on, i.e.
    anything whose total size is a multiple of bs, after dropping leading
    axes of length 1 (PETSc's time-step axis).  Unknown names are returned
    with trailing axes of length 1 squeezed.
    """
    a = np.asarray(data)
    if bs is None:
        bs = BLOCK_SIZES.get(name)
    if bs is None:
        # unknown dataset: squeeze singleton axes but keep at least 1-D
        while a.ndim > 1 and a.shape[-1] == 1:
            a = a[..., 0]
        while a.ndim > 1 and a.shape[0] == 1:
            a = a[0]
        return a
    if a.ndim == 0:
        a = a.reshape(1)
    # a leading axis of length 1 whose removal still leaves whole blocks is a
    # PETSc time-step axis ((1,N,bs) or (1,N)); (1,bs) with one particle is
    # handled identically by the size-based reshape below.
    if a.size % bs != 0:
        raise McsphInputError(
            "dataset '%s' has shape %s, which is not a whole number of "
            "blocks of size %d" % (name, a.shape, bs))
    if a.ndim >= 2 and a.shape[-1] not in (1, bs) and bs > 1:
        # e.g. (N, 3) for a block size 2 field: refuse rather than scramble
        if not (a.ndim == 2 and a.shape[0] == 1):
            raise McsphInputError(
                "dataset '%s' has shape %s; expected (N,%d) or (N*%d,)"
                % (name, a.shape, bs, bs))
    if bs == 1:
        return a.reshape(-1)
    return a.reshape(-1, bs)


def _scalar_attr(value):
    a = np.asarray(value)
    if a.size == 0:
        raise ValueError("empty attribute")
    v = a.reshape(-1)[0]
    if isinstance(v, (bytes, np.bytes_)):
        v = v.decode()
    return v


# --------------------------------------------------------------------------
# HDF5 frames
# --------------------------------------------------------------------------
def _import_h5py():
    # let a run that is still writing its file be plotted (HDF5 >= 1.10
    # otherwise refuses to open a file another process has open for writing)
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
    try:
        import h5py  # noqa: F401
    except ImportError as exc:  # pragma: no cover - environment problem
        raise McsphInputError(
            "h5py is not available (%s); run the script with /usr/bin/python3"
            % exc)
    return h5py


def _open_h5(path):
    check_readable(path)
    h5py = _import_h5py()
    try:
        return h5py.File(path, "r")
    except OSError as exc:
        raise McsphInputError("cannot open %s as an HDF5 file (%s)"
                              % (path, exc))


def is_complete(path):
    """True if the file carries root attribute complete == 1."""
    with _open_h5(path) as f:
        if "complete" not in f.attrs:
            return False
        try:
            return int(_scalar_attr(f.attrs["complete"])) == 1
        except (TypeError, ValueError):
            return False


class Frame(Mapping):
    """One output frame; behaves like a read-only dict.

    Keys: 'step' (int), 'time' (float, s), 'time_us' (float, us), 'name'
    (HDF5 group path), 'N' (particle count), every dataset in the group, and
    the derived fields 'vx', 'vy', 'area' (= m/rho, m^2 per particle),
    'dx' (= sqrt(area)) and 'sigma_xx' (= Sxx - p when not stored).
    Datasets are read from the file on first access and cached (lazy); call
    load() to read everything at once.  Arrays are in canonical shape, see
    reshape_field().
    """

    def __init__(self, path, group, step, time, datasets):
        self.path = path
        self.group = group
        self._meta = {"step": step, "time": time,
                      "time_us": time * 1e6, "name": group}
        self._datasets = list(datasets)
        self._cache = {}
        self._perm = None

    # -- dict interface ---------------------------------------------------
    def _derivable(self):
        have = set(self._datasets)
        out = []
        if "v" in have:
            out += ["vx", "vy"]
        if "sigma_xx" not in have and {"S", "p"} <= have:
            out.append("sigma_xx")
        if {"m", "rho"} <= have:
            out += ["area", "dx"]
        return out

    def keys(self):
        return list(self._meta) + ["N"] + self._datasets + self._derivable()

    def __iter__(self):
        return iter(self.keys())

    def __len__(self):
        return len(self.keys())

    def __contains__(self, key):
        return key in self.keys()

    def __getitem__(self, key):
        if key in self._meta:
            return self._meta[key]
        if key in self._cache:
            return self._cache[key]
        if key == "N":
            val = self._count()
        elif key in self._datasets:
            val = self._read([key])[key]
        elif key in self._derivable():
            val = self._derive(key)
        else:
            raise KeyError(key)
        self._cache[key] = val
        return val

    def __repr__(self):
        return "<Frame step=%d t=%.4g us %s>" % (
            self["step"], self["time_us"], self.group)

    # -- loading ----------------------------------------------------------
    def _order(self, g):
        """Permutation putting the rows in pid order (None without pid)."""
        if self._perm is None:
            self._perm = False
            if "pid" in g:
                pid = reshape_field("pid", g["pid"][()])
                self._perm = np.argsort(pid, kind="stable")
        return None if self._perm is False else self._perm

    def _read(self, names):
        out = {}
        with _open_h5(self.path) as f:
            g = f[self.group]
            perm = self._order(g)
            for name in names:
                try:
                    raw = g[name][()]
                except Exception as exc:  # corrupt/truncated dataset
                    raise McsphInputError("cannot read %s/%s in %s (%s)"
                                          % (self.group, name, self.path, exc))
                val = reshape_field(name, raw)
                if perm is not None and val.ndim >= 1 and val.shape[0] == perm.shape[0]:
                    val = val[perm]
                out[name] = val
        for name, val in out.items():
            self._cache[name] = val
        return out

    def load(self):
        """Read every dataset of the frame now; returns self."""
        missing = [n for n in self._datasets if n not in self._cache]
        if missing:
            self._read(missing)
        return self

    def _count(self):
        for name in ("x", "p", "rho", "h", "m", "v"):
            if name in self._datasets:
                a = self[name]
                return a.shape[0]
        for name in self._datasets:
            return np.asarray(self[name]).shape[0]
        return 0

    def _derive(self, key):
        if key == "vx":
            return self["v"][:, 0]
        if key == "vy":
            return self["v"][:, 1]
        if key == "sigma_xx":
            return self["S"][:, 0] - self["p"]
        if key == "area":
            with np.errstate(divide="ignore", invalid="ignore"):
                return np.where(self["rho"] > 0, self["m"] / self["rho"], np.nan)
        if key == "dx":
            with np.errstate(invalid="ignore"):
                return np.sqrt(self["area"])
        raise KeyError(key)

    def check_consistent(self):
        """Raise McsphInputError if per-particle datasets differ in length."""
        lengths = {}
        for name in self._datasets:
            if name in BLOCK_SIZES:
                lengths[name] = self[name].shape[0]
        if len(set(lengths.values())) > 1:
            raise McsphInputError(
                "frame %s in %s: datasets have different particle counts: %s"
                % (self.group, self.path,
                   ", ".join("%s=%d" % kv for kv in sorted(lengths.items()))))


def read_frames(path, lazy=True):
    """Return the list of Frame objects in an mcsph HDF5 file, sorted by step.

    With lazy=True (default) only attributes are read now; datasets are read
    on first access.  With lazy=False all datasets are read immediately.
    Raises McsphInputError for a missing/unreadable file or a file without
    frames.  Does not warn about incomplete runs: use is_complete().
    """
    frames = []
    with _open_h5(path) as f:
        if FRAME_GROUP not in f:
            raise McsphInputError("%s has no /%s group: not an mcsph snapshot "
                                  "file" % (path, FRAME_GROUP))
        top = f[FRAME_GROUP]
        h5py = _import_h5py()
        for name in top:
            g = top[name]
            if not isinstance(g, h5py.Group):
                continue
            m = _STEP_RE.match(name)
            step = None
            if "step" in g.attrs:
                try:
                    step = int(_scalar_attr(g.attrs["step"]))
                except (TypeError, ValueError):
                    step = None
            if step is None:
                if m is None:
                    continue  # some unrelated group
                step = int(m.group(1))
            time = float("nan")
            if "time" in g.attrs:
                try:
                    time = float(_scalar_attr(g.attrs["time"]))
                except (TypeError, ValueError):
                    pass
            if not np.isfinite(time):
                warn("frame %s in %s has no usable 'time' attribute"
                     % (name, path))
            datasets = [k for k in g if isinstance(g[k], h5py.Dataset)]
            frames.append(Frame(path, g.name, step, time, datasets))
    if not frames:
        raise McsphInputError("%s contains no frames under /%s"
                              % (path, FRAME_GROUP))
    frames.sort(key=lambda fr: (fr["step"], fr["time"]))
    if not lazy:
        for fr in frames:
            fr.load()
    return frames


def nearest_frame(frames, time_us):
    """Frame whose time (in microseconds) is nearest time_us."""
    best, dist = None, None
    for fr in frames:
        t = fr["time_us"]
        if not np.isfinite(t):
            continue
        d = abs(t - time_us)
        if dist is None or d < dist:
            best, dist = fr, d
    if best is None:
        raise McsphInputError("no frame has a valid time attribute")
    return best


# --------------------------------------------------------------------------
# ASCII tables
# --------------------------------------------------------------------------
def _is_number(tok):
    try:
        float(tok)
        return True
    except ValueError:
        return False


def read_table(path, required=None):
    """Read a whitespace-separated table with a '#' comment header.

    The column names come from the last comment line before the first data
    row whose token count equals the number of data columns (and that is not
    itself numeric).  Returns a dict name -> 1-D float numpy array, in
    column order.  A truncated last line (partial run) is dropped with a
    warning.  required: iterable of column names that must be present.
    Raises McsphInputError on problems.
    """
    check_readable(path)
    try:
        with open(path, "r", errors="replace") as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        raise McsphInputError("cannot read %s (%s)" % (path, exc))

    comments = []   # (line index, tokens) of comment lines before data
    rows = []       # (line number, tokens)
    for i, line in enumerate(lines):
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            if not rows:
                comments.append(s.lstrip("#").split())
            continue
        rows.append((i + 1, s.split()))

    ncol = None
    if rows:
        counts = [len(t) for _, t in rows]
        ncol = max(set(counts), key=counts.count)   # most common width
    header = None
    for toks in reversed(comments):
        if not toks or all(_is_number(t) for t in toks):
            continue
        if ncol is None or len(toks) == ncol:
            header = toks
            break
    if header is None:
        if not rows:
            raise McsphInputError("%s is empty (no header, no data)" % path)
        raise McsphInputError(
            "%s: no '#' header line with %d column names found" % (path, ncol))
    ncol = len(header)

    data = []
    for k, (lineno, toks) in enumerate(rows):
        bad = len(toks) != ncol
        vals = None
        if not bad:
            try:
                vals = [float(t) for t in toks]
            except ValueError:
                bad = True
        if bad:
            if k == len(rows) - 1:
                warn("%s: ignoring incomplete last line %d" % (path, lineno))
                break
            raise McsphInputError("%s line %d: expected %d numbers, got: %s"
                                  % (path, lineno, ncol, " ".join(toks)[:80]))
        data.append(vals)
    arr = np.array(data, dtype=float).reshape(-1, ncol)
    table = {name: arr[:, j].copy() for j, name in enumerate(header)}
    if required:
        missing = [c for c in required if c not in table]
        if missing:
            raise McsphInputError("%s: missing column(s) %s (header has: %s)"
                                  % (path, ", ".join(missing),
                                     " ".join(header)))
    return table


if __name__ == "__main__":  # tiny inspection tool
    import argparse
    ap = argparse.ArgumentParser(
        description="List the frames of an mcsph HDF5 file or the columns "
                    "of an mcsph ASCII table.")
    ap.add_argument("file")
    a = ap.parse_args()
    try:
        if a.file.endswith((".h5", ".hdf5", ".he5")):
            fr = read_frames(a.file)
            print("complete:", is_complete(a.file))
            for f_ in fr:
                print("%-22s step %7d  t = %10.4f us  N = %d  [%s]" % (
                    f_.group, f_["step"], f_["time_us"], f_["N"],
                    " ".join(f_._datasets)))
        else:
            t = read_table(a.file)
            for k, v in t.items():
                print("%-14s %6d rows  min %.6g  max %.6g" % (
                    k, v.size, np.nanmin(v) if v.size else np.nan,
                    np.nanmax(v) if v.size else np.nan))
    except McsphInputError as e:
        print("mcsph_h5.py: error: %s" % e, file=sys.stderr)
        sys.exit(2)
