"""Render one frame of an mcsph particle output with ParaView: the particles coloured by a field, a scalar bar, the
time and axes in mm.

Usage (ParaView's Python; xvfb-run gives it a display on a machine without one):

    xvfb-run -a pvpython --no-mpi share/scripts/render_paraview.py RUN.xmf [options]

RUN.xmf is the XDMF index written beside the -mcsph_view_swarm HDF5 file. Options:

    -t, --time T_US        the frame nearest T_US microseconds (default: the last frame)
    -o, --output PNG       the picture (default: RUN_FIELD.png beside RUN.xmf)
    -f, --field NAME       an attribute of the XDMF (default pressure; velocity is coloured by its magnitude)
    --range LO,HI          colour range in the unit shown (default: the field's 2nd to 98th percentile in the frame)
    --region X0,X1,Y0,Y1   the part of the plane shown, in mm (default: the particles of the frame, a few outliers
                           left out)
    --size WxH             picture size in pixels (default 1200x700)
    --title TEXT           the line above the time (default: the file's name and the field)
    --list                 print the frames' times and the attributes, render nothing

Write --range=LO,HI and --region=X0,X1,Y0,Y1 (with '=') when the first number is negative.

Stress-like fields are shown in GPa, velocity in m/s, density in kg/m^3, internal energy in MJ/kg. The file is read
with the Xdmf3 reader (Xdmf3ReaderS), the one ParaView picks for .xmf. Exit codes: 0, 2 for bad input.
"""

import argparse
import os
import sys

import numpy as np

# Unit of the attributes that have one: (unit shown, factor from SI).
UNITS = {
    "pressure": ("GPa", 1e-9),
    "von_mises": ("GPa", 1e-9),
    "sigma_xx": ("GPa", 1e-9),
    "S_xx": ("GPa", 1e-9),
    "S_yy": ("GPa", 1e-9),
    "S_xy": ("GPa", 1e-9),
    "S_zz": ("GPa", 1e-9),
    "density": ("kg/m^3", 1.0),
    "velocity": ("m/s", 1.0),
    "internal_energy": ("MJ/kg", 1e-6),
    "smoothing_length": ("mm", 1e3),
    "mass": ("kg/m", 1.0),
}


class InputError(Exception):
    """Bad input: a missing file, an unknown field, a malformed option."""


def _pairs(text, n, what):
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        vals = []
    if len(vals) != n:
        raise InputError(f"{what}: expected {n} comma-separated numbers, got '{text}'")
    return vals


def open_xmf(path):
    """The Xdmf3 reader on path (an absolute name: the reader resolves the HDF5 file against its directory)."""
    from paraview import simple

    if not os.path.isfile(path):
        raise InputError(f"no such file: {path}")
    reader = simple.Xdmf3ReaderS(FileName=[os.path.abspath(path)])
    reader.UpdatePipelineInformation()
    return reader


def times_of(reader):
    t = reader.TimestepValues
    return [float(v) for v in (t if hasattr(t, "__len__") else [t])]


def frame_data(reader, t):
    """The reader's output at time t (pvpython's built-in server: the client-side object holds it)."""
    reader.UpdatePipeline(t)
    return reader.GetClientSideObject().GetOutputDataObject(0)


def _array(data, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def _points(data):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    return vtk_to_numpy(data.GetPoints().GetData())


def point_arrays(data):
    pd = data.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


def render(xmf, time_us=None, output=None, field="pressure", value_range=None, region=None, size=(1200, 700),
           title=None):
    """Render one frame to a PNG; returns a dict: output, time_us (of the frame shown), range (in the unit shown) and
    box, the region's rectangle in the picture (pixels left, top, right, bottom from the top left corner)."""
    from paraview import simple

    reader = open_xmf(xmf)
    times = times_of(reader)
    if not times:
        raise InputError(f"{xmf} has no frames")
    t = times[-1] if time_us is None else min(times, key=lambda v: abs(v - time_us * 1e-6))
    data = frame_data(reader, t)
    names = point_arrays(data)
    if field not in names:
        raise InputError(f"{xmf} has no attribute '{field}' (it has {', '.join(names)})")
    unit, factor = UNITS.get(field, ("", 1.0))
    values = _array(data, field)
    values_are_vectors = values.ndim > 1
    if values_are_vectors:
        if field != "velocity":
            raise InputError(f"'{field}' has {values.shape[1]} components: colour by a scalar or by velocity")
        values = np.linalg.norm(values, axis=1)
    values = values * factor
    if not values.size:
        raise InputError(f"{xmf}: the frame at t = {t * 1e6:.4g} us has no particles")
    xy = _points(data)[:, :2] * 1e3
    if region is None:
        lo_xy, hi_xy = np.percentile(xy, 0.2, axis=0), np.percentile(xy, 99.8, axis=0)
        pad = 0.04 * max(hi_xy - lo_xy)
        region = (lo_xy[0] - pad, hi_xy[0] + pad, lo_xy[1] - pad, hi_xy[1] + pad)
    x0, x1, y0, y1 = region
    if not (x1 > x0 and y1 > y0):
        raise InputError(f"the region {x0:g},{x1:g},{y0:g},{y1:g} mm is empty")
    in_region = (xy[:, 0] >= x0) & (xy[:, 0] <= x1) & (xy[:, 1] >= y0) & (xy[:, 1] <= y1)
    if value_range is None:  # over the particles shown
        lo, hi = np.percentile(values[in_region], [2, 98]) if in_region.any() else (0.0, 1.0)
        if not hi > lo and in_region.any():
            lo, hi = float(values[in_region].min()), float(values[in_region].max())
        if not hi > lo:
            hi = lo + 1.0
        value_range = (float(lo), float(hi))
    # a 2D parallel projection that puts the region in the plot area: margins (pixels) for the title above, the
    # axis labels below and on the left, the scalar bar on the right
    left, right, bottom, top = 100, 230, 80, 80
    plot_w, plot_h = size[0] - left - right, size[1] - bottom - top
    mm_per_px = max((x1 - x0) / plot_w, (y1 - y0) / plot_h)
    # discs of a typical particle spacing (mm), at least a few pixels wide
    area = _array(data, "mass") / _array(data, "density") if {"mass", "density"} <= set(names) else None
    spacing = float(np.sqrt(np.median(area))) * 1e3 if area is not None else 0.0
    radius = max(0.5 * spacing, 1.5 * mm_per_px)

    simple.LoadPalette("WhiteBackground")
    view = simple.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.ViewTime = t
    scaled = simple.Transform(Input=reader)
    scaled.Transform.Scale = [1e3, 1e3, 1.0]  # m -> mm; the vectors keep their values
    inside = simple.Clip(Input=scaled)  # the particles in the region
    inside.ClipType = "Box"
    inside.ClipType.Position = [x0, y0, -1.0]
    inside.ClipType.Length = [x1 - x0, y1 - y0, 2.0]
    inside.Invert = 1
    shown = simple.Calculator(Input=inside)
    shown.ResultArrayName = f"{field}_shown"
    # velocity has two components (the Xdmf3 reader keeps the (N, 2) shape of the file)
    shown.Function = (f"sqrt(velocity_X^2+velocity_Y^2)*{factor!r}" if values_are_vectors else f"{field}*{factor!r}")
    disp = simple.Show(shown, view)
    disp.SetRepresentationType("Point Gaussian")
    disp.ShaderPreset = "Plain circle"
    disp.GaussianRadius = radius
    simple.ColorBy(disp, ("POINTS", shown.ResultArrayName))
    lut = simple.GetColorTransferFunction(shown.ResultArrayName)
    lut.ApplyPreset("Turbo", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(value_range[0], value_range[1])
    simple.GetOpacityTransferFunction(shown.ResultArrayName).RescaleTransferFunction(value_range[0], value_range[1])
    bar = simple.GetScalarBar(lut, view)
    bar.Title = field.replace("_", " ") + (" (magnitude)" if values_are_vectors else "")
    bar.ComponentTitle = f"({unit})" if unit else ""
    bar.TitleFontSize = 20
    bar.LabelFontSize = 18
    bar.ScalarBarLength = 0.6
    bar.WindowLocation = "Any Location"
    # the region's box in the picture, in pixels from the top left corner
    half_w, half_h = 0.5 * (x1 - x0) / mm_per_px, 0.5 * (y1 - y0) / mm_per_px
    mid_x, mid_y = left + 0.5 * plot_w, top + 0.5 * plot_h
    box = (round(mid_x - half_w), round(mid_y - half_h), round(mid_x + half_w), round(mid_y + half_h))
    bar.Position = [(box[2] + 60) / size[0], (bottom + 0.2 * plot_h) / size[1]]
    bar.RangeLabelFormat = "%-#.3g"
    bar.AddRangeLabels = 1
    bar.Visibility = 1
    heading = title if title is not None else f"{os.path.basename(xmf)}: {field.replace('_', ' ')}"
    label = simple.Text(Text=f"{heading}\nt = {t * 1e6:.2f} us")
    ldisp = simple.Show(label, view)
    ldisp.WindowLocation = "Upper Left Corner"
    ldisp.FontSize = 22
    ldisp.Justification = "Left"
    grid = view.AxesGrid
    grid.Visibility = 1
    grid.XTitle, grid.YTitle = "x (mm)", "y (mm)"
    grid.XTitleFontSize = grid.YTitleFontSize = 20
    grid.XLabelFontSize = grid.YLabelFontSize = 18
    grid.UseCustomBounds = 1  # a frame around the region, labelled below and on the left
    grid.CustomBounds = [x0, x1, y0, y1, 0.0, 0.0]
    grid.FacesToRender = 0x04
    grid.AxesToLabel = 0x01 | 0x02
    fx = 0.5 * (x0 + x1) + (0.5 * size[0] - (left + 0.5 * plot_w)) * mm_per_px
    fy = 0.5 * (y0 + y1) + (0.5 * size[1] - (bottom + 0.5 * plot_h)) * mm_per_px
    view.InteractionMode = "2D"
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [fx, fy, 0.0]
    view.CameraPosition = [fx, fy, 1.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = 0.5 * size[1] * mm_per_px
    if output is None:
        output = os.path.splitext(xmf)[0] + f"_{field}.png"
    simple.SaveScreenshot(output, view, ImageResolution=list(size), TransparentBackground=0)
    for proxy in (label, shown, inside, scaled, reader):
        simple.Delete(proxy)
    simple.Delete(view)
    return {"output": output, "time_us": t * 1e6, "range": value_range, "box": box}


def main(argv=None):
    p = argparse.ArgumentParser(prog="render_paraview.py", description=__doc__.split("\n\n")[0])
    p.add_argument("xmf")
    p.add_argument("-t", "--time", type=float, default=None, help="time in us (default: the last frame)")
    p.add_argument("-o", "--output", default=None)
    p.add_argument("-f", "--field", default="pressure")
    p.add_argument("--range", default=None, help="LO,HI in the unit shown")
    p.add_argument("--region", default=None, help="X0,X1,Y0,Y1 in mm")
    p.add_argument("--size", default="1200x700", help="WxH in pixels")
    p.add_argument("--title", default=None)
    p.add_argument("--list", action="store_true", help="print the frames and attributes, render nothing")
    a = p.parse_args(argv)
    try:
        if a.list:
            reader = open_xmf(a.xmf)
            times = times_of(reader)
            print(f"{len(times)} frame(s), t = " + ", ".join(f"{v * 1e6:.4g}" for v in times) + " us")
            if times:
                print("attributes: " + ", ".join(point_arrays(frame_data(reader, times[-1]))))
            return 0
        try:
            size = tuple(int(v) for v in a.size.lower().split("x"))
        except ValueError:
            size = ()
        if len(size) != 2 or size[0] < 500 or size[1] < 300:
            raise InputError(f"--size: expected WxH, at least 500x300, got '{a.size}'")
        info = render(a.xmf, a.time, a.output, a.field, _pairs(a.range, 2, "--range") if a.range else None,
                      _pairs(a.region, 4, "--region") if a.region else None, size, a.title)
    except InputError as e:
        print(f"render_paraview.py: error: {e}", file=sys.stderr)
        return 2
    print(f"{info['output']}: t = {info['time_us']:.3f} us, colour range {info['range'][0]:.4g} to "
          f"{info['range'][1]:.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
