"""Render the crack pattern of a LIGGGHTS bonded-particle run to a PNG.

Run with pvbatch (normally through the ``post/render-cracks`` launcher):

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvbatch post/softbond/paraview/render_cracks.py RUN_DIR OUT.png \
        [--at peak|80|stop|STEP] [--view iso|front|side|top] [--size WxH]

The state drawn is step S of --at (default: the 80 % post-peak point, the
state analyze-run's statistics use; crack_state.py says how S is found).
The cracks are the rows of cracks.csv with step <= S, so the picture holds
exactly the cracks the statistics count; without cracks.csv they come from
the VTK frame at or before S (a warning says when that frame holds fewer
cracks than cracks.csv). Each crack is a thin disc (cylinder glyph, radius
= bond radius, height = 0.1 * radius) whose axis is the crack normal;
tensile cracks (mode 1) blue, shear cracks (mode 2) green. The particle
frame at or before S is drawn underneath as faint grey spheres, with the
specimen's outline, a scale bar and the mode counts; the notch of a notched
specimen (test.json notch_tip_m, notch_direction, notch_m) as a red line.
"""

import argparse
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from softbond.paraview import crack_common as cc
from softbond.paraview import crack_state as cs


def parse_args(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The checked options of softbond render."""
    p = argparse.ArgumentParser(
        prog="softbond render",
        description="Render LIGGGHTS bond cracks (tensile blue, shear green) "
                    "as discs over faint particles to a PNG.")
    p.add_argument("run_dir", help="run directory with cracks.pvd / cracks_*.vtp "
                   "(or the path of a crack .pvd file)")
    p.add_argument("out_png", help="output PNG file")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--at", default=None,
                   help="state to draw: peak, 80 (80 %% post-peak, the "
                        "default: the state the statistics use), stop, or a "
                        "step number")
    g.add_argument("--step", type=int, default=None,
                   help="the same as --at STEP")
    g.add_argument("--last", action="store_true", help="the same as --at stop")
    p.add_argument("--cracks", choices=("auto", "csv", "vtk"), default="auto",
                   help="crack source: cracks.csv rows up to the step (exact), "
                        "or the VTK frame at or before it; auto (default): "
                        "cracks.csv when it exists")
    p.add_argument("--view", choices=sorted(cc.VIEW_DIRECTIONS), default="iso",
                   help="camera direction (front: x right z up; side: y right "
                        "z up; iso: from (+x,-y,+z); default iso)")
    p.add_argument("--size", default="auto",
                   help="image size WxH, or auto (default): %d px high, as "
                        "wide as the specimen needs (at least %d px, for the "
                        "text and the legend)" % (cs.AUTO_HEIGHT, cs.AUTO_MIN_WIDTH))
    p.add_argument("--particles", default=None,
                   help="particle file to draw instead of the automatic choice, "
                        "or 'none' to draw no particles")
    p.add_argument("--particle-opacity", default="auto",
                   help="opacity of the particle spheres, or 'auto' (default): "
                        "%g, lowered for thick specimens so that cracks deep "
                        "inside stay visible (the particle layers in front of "
                        "the farthest crack add up to at most %g opacity)"
                   % (cc.PARTICLE_OPACITY, cc.PARTICLE_STACK_OPACITY))
    p.add_argument("--no-legend", action="store_true", help="no colour legend")
    p.add_argument("--axes", action="store_true", help="show the orientation axes")
    p.add_argument("--title", default=None, help="extra text line above the counts")
    p.add_argument("--zoom", type=float, default=1.0,
                   help="zoom factor after fitting the specimen, its outline "
                        "and the scale bar into the image (>1 zooms in; "
                        "default %(default)s)")
    p.add_argument("--no-outline", action="store_true",
                   help="no specimen outline")
    p.add_argument("--no-scale-bar", action="store_true", help="no scale bar")
    return check_args(p, p.parse_args(argv))


def check_args(p: argparse.ArgumentParser, a: argparse.Namespace) -> argparse.Namespace:
    """The option values argparse cannot check; `p.error` (exit 2) names a wrong one."""
    if a.zoom <= 0:
        p.error("--zoom must be > 0, got %g" % a.zoom)
    if a.size != "auto":
        try:
            w, h = (int(v) for v in a.size.lower().split("x"))
            if w <= 0 or h <= 0:
                raise ValueError
        except ValueError:
            p.error("--size must be auto or look like 1200x900, got %r" % a.size)
        a.size = (w, h)
    if a.particle_opacity != "auto":
        try:
            a.particle_opacity = float(a.particle_opacity)
        except ValueError:
            p.error("--particle-opacity must be a number in [0,1] or 'auto'")
    return a


def requested_state(args: argparse.Namespace) -> Tuple[Union[str, int], bool]:
    """(state for crack_state.resolve_step, explicitly given?)."""
    if args.step is not None:
        return cs.parse_at(str(args.step)), True
    if args.last:
        return "stop", True
    if args.at is not None:
        return cs.parse_at(args.at), True
    return "80", False


def resolve(run_dir: str, args: argparse.Namespace, series: Sequence[Tuple[int, float, str]]
            ) -> Tuple[int, str]:
    """(step, text) of the state asked for; the stop state when the default one is not found."""
    at, explicit = requested_state(args)
    last = series[-1][0] if series else None
    try:
        return cs.resolve_step(run_dir, at, last)
    except cs.StateError as error:
        if explicit:
            raise
        sys.stderr.write("render-cracks: %s; drawing the stop state\n" % error)
        return cs.resolve_step(run_dir, "stop", last)


def read_cracks(path: str, max_step: Optional[float] = None) -> Tuple[Any, Dict[int, int]]:
    """Read a crack .vtp into a clean vtkPolyData (points + one vertex per
    point + the crack arrays), optionally keeping only cracks with
    step <= max_step.  Returns (polydata, {mode: count})."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray
    from vtkmodules.vtkCommonCore import vtkPoints

    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode():
        raise RuntimeError("cannot read %s" % path)
    src = r.GetOutput()
    n = src.GetNumberOfPoints()
    pd_in = src.GetPointData()
    step_arr = pd_in.GetArray("step")
    mode_arr = pd_in.GetArray("mode")
    keep = list(range(n))
    if max_step is not None and step_arr is not None:
        keep = [i for i in keep if step_arr.GetTuple1(i) <= max_step]

    out = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    verts = vtkCellArray()
    for j, i in enumerate(keep):
        pts.InsertNextPoint(src.GetPoint(i))
        verts.InsertNextCell(1)
        verts.InsertCellPoint(j)
    out.SetPoints(pts)
    out.SetVerts(verts)
    for k in range(pd_in.GetNumberOfArrays()):
        a = pd_in.GetAbstractArray(k)
        if a is None or a.GetName() is None:
            continue
        b = a.NewInstance()
        b.SetName(a.GetName())
        b.SetNumberOfComponents(a.GetNumberOfComponents())
        b.SetNumberOfTuples(len(keep))
        for j, i in enumerate(keep):
            b.SetTuple(j, i, a)
        out.GetPointData().AddArray(b)

    counts = {}
    for i in keep:
        m = int(mode_arr.GetTuple1(i)) if mode_arr is not None else 0
        counts[m] = counts.get(m, 0) + 1
    return out, counts


def polydata_from_csv(cracks: Dict[str, np.ndarray]) -> Any:
    """vtkPolyData, one vertex per crack, arrays mode, normal, radius, step."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray
    from vtkmodules.vtkCommonCore import vtkPoints

    n = len(cracks["step"])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.column_stack(
        [cracks["x_m"], cracks["y_m"], cracks["z_m"]]).astype(float),
        deep=True))
    verts = vtkCellArray()
    for k in range(n):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(k)
    out = vtkPolyData()
    out.SetPoints(points)
    out.SetVerts(verts)
    normal = np.column_stack([cracks["nx"], cracks["ny"], cracks["nz"]])
    for name, values in (("mode", cracks["mode"].astype(np.int32)),
                         ("normal", normal.astype(float)),
                         ("radius", cracks["radius_m"].astype(float)),
                         ("step", cracks["step"].astype(np.int64))):
        array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        array.SetName(name)
        out.GetPointData().AddArray(array)
    return out


def crack_set(run_dir: str, args: argparse.Namespace, series: Sequence[Tuple[int, float, str]],
              step: int) -> Tuple[Any, Dict[int, int], str]:
    """(polydata, {mode: count}, source text) of the cracks at step."""
    from_csv = cs.csv_cracks(run_dir, step)
    use_csv = args.cracks == "csv" or (args.cracks == "auto"
                                       and from_csv is not None)
    if use_csv:
        if from_csv is None:
            raise cs.StateError("%s: no cracks.csv (--cracks csv)" % run_dir)
        return (polydata_from_csv(from_csv), cs.mode_counts(from_csv["mode"]),
                "cracks.csv")
    frame = cs.at_or_before(series, step)
    if frame is None:
        raise cs.StateError("%s: no cracks.csv, no cracks.pvd or cracks_*.vtp"
                            % run_dir)
    polydata, counts = read_cracks(frame[2], step)
    if frame[0] > step:
        sys.stderr.write("render-cracks: WARNING: the first crack frame is "
                         "step %d, after step %d\n" % (frame[0], step))
    if from_csv is not None and polydata.GetNumberOfPoints() < len(from_csv["step"]):
        sys.stderr.write(
            "render-cracks: WARNING: frame %s (step %d) holds %d cracks, "
            "cracks.csv has %d at step %d; the picture misses %d (use "
            "--cracks csv)\n" % (os.path.basename(frame[2]), frame[0],
                                 polydata.GetNumberOfPoints(),
                                 len(from_csv["step"]), step,
                                 len(from_csv["step"]) - polydata.GetNumberOfPoints()))
    return polydata, counts, os.path.basename(frame[2])


def new_view(args: argparse.Namespace) -> Any:
    """A new active render view: white, headlight only, axes if asked for."""
    from paraview import simple as pvs
    view = pvs.CreateView("RenderView")
    pvs.SetActiveView(view)
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 1 if args.axes else 0
    if hasattr(view, "UseFXAA"):
        view.UseFXAA = 1
    cc.setup_lighting(view)
    return view


def particle_path(run_dir: str, args: argparse.Namespace, step: int) -> Optional[str]:
    """The particle file to draw: --particles, or the frame at or before step; None for none."""
    if args.particles is None:
        chosen = cs.at_or_before(cc.find_particle_files(run_dir), step)
        return chosen[1] if chosen else None
    if args.particles.lower() == "none":
        return None
    return os.path.abspath(args.particles)


def show_particles(view: Any, path: str, args: argparse.Namespace) -> Optional[List[float]]:
    """Draw the particle file; return its bounds or None."""
    from paraview import simple as pvs
    reader = pvs.OpenDataFile(path)
    if reader is None:
        sys.stderr.write("render-cracks: cannot open particle file %s\n" % path)
        return None
    reader.UpdatePipeline()
    if reader.GetDataInformation().GetNumberOfPoints() == 0:
        sys.stdout.write("render-cracks: particles %s (empty)\n" % path)
        return None
    glyph = cc.make_particle_glyph(reader)
    glyph.UpdatePipeline()
    bounds = list(glyph.GetDataInformation().GetBounds())
    opacity = args.particle_opacity
    if opacity == "auto":
        opacity = cc.auto_particle_opacity(bounds, cc.particle_radius(reader),
                                           args.view)
    cc.style_particle_display(pvs.Show(glyph, view), opacity)
    sys.stdout.write("render-cracks: particles %s (opacity %.3g)\n"
                     % (path, opacity))
    return bounds


def show_cracks(view: Any, cracks: Any, counts: Dict[int, int],
                args: argparse.Namespace) -> Optional[List[float]]:
    """Draw the crack discs; return their bounds or None."""
    from paraview import simple as pvs
    if cracks.GetNumberOfPoints() == 0:
        return None
    source = pvs.TrivialProducer(registrationName="cracks")
    source.GetClientSideObject().SetOutput(cracks)
    source.UpdatePipeline()
    arrays = [cracks.GetPointData().GetArrayName(i)
              for i in range(cracks.GetPointData().GetNumberOfArrays())]
    glyph = cc.make_crack_glyph(source, arrays=arrays)
    labels = dict((m, "%s: %d" % (cc.MODE_NAMES.get(m, "mode %d" % m), c))
                  for m, c in counts.items())
    lut = cc.mode_lookup_table(labels)
    cc.style_crack_display(pvs.Show(glyph, view), lut)
    if not args.no_legend:
        cc.style_legend(pvs.GetScalarBar(lut, view))
    glyph.UpdatePipeline()
    return list(glyph.GetDataInformation().GetBounds())


def show_lines(view: Any, lines: Sequence[cs.Points], name: str, colour: Sequence[float],
               width: float) -> List[cs.Vector]:
    """Draw polylines (arrays of points); return the points."""
    from paraview import simple as pvs
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray
    from vtkmodules.vtkCommonCore import vtkPoints
    points, cells = vtkPoints(), vtkCellArray()
    for line in lines:
        cells.InsertNextCell(len(line))
        for p in line:
            cells.InsertCellPoint(points.InsertNextPoint(*p))
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(cells)
    source = pvs.TrivialProducer(registrationName=name)
    source.GetClientSideObject().SetOutput(data)
    display = pvs.Show(source, view)
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = list(colour)
    display.DiffuseColor = list(colour)
    display.LineWidth = width
    return [p for line in lines for p in line]


def box_corners(bounds: Sequence[float]) -> List[Tuple[float, float, float]]:
    """The eight corners of bounds (xmin, xmax, ymin, ymax, zmin, zmax)."""
    return [(bounds[i], bounds[2 + j], bounds[4 + k])
            for i in (0, 1) for j in (0, 1) for k in (0, 1)]


def outline(test: Dict[str, Any], particle_bounds: Optional[Sequence[float]],
            crack_bounds: Optional[Sequence[float]], view_dir: Sequence[float]
            ) -> Tuple[Optional[List[np.ndarray]], Optional[cs.Shape]]:
    """(outline polylines, specimen shape) of the specimen; (None, None) when unknown."""
    shape = cs.specimen_shape(test, particle_bounds, crack_bounds)
    if shape is None:
        return None, None
    return cs.outline_polylines(*shape, view_dir=view_dir), shape


def show_scale_bar(view: Any, points: cs.Points, right: np.ndarray, up: np.ndarray,
                   span: float) -> Tuple[List[np.ndarray], float]:
    """Draw a scale bar below the points; return its end points and text."""
    from paraview import simple as pvs
    start, end, length = cs.scale_bar(points, right, up, span)
    show_lines(view, [[start, end]], "scale bar", (0.0, 0.0, 0.0), 4.0)
    label = pvs.Text(registrationName="scale label",
                     Text=cs.length_text(length))
    display = pvs.Show(label, view)
    display.TextPropMode = "Billboard 3D Text"
    right = (end - start) / length
    display.BillboardPosition = list(end + 0.04 * span * right)
    display.Justification = "Left"
    display.VerticalJustification = "Center"
    display.Color = [0.0, 0.0, 0.0]
    display.FontSize = 16
    return [start, end], length


def show_text(view: Any, lines: Sequence[str]) -> None:
    """Draw lines of text at the upper left corner."""
    from paraview import simple as pvs
    text = pvs.Text(registrationName="counts", Text="\n".join(lines))
    display = pvs.Show(text, view)
    display.Color = [0.0, 0.0, 0.0]
    display.FontSize = 18
    display.Justification = "Left"
    display.WindowLocation = "Upper Left Corner"


def frame_camera(view: Any, points: cs.Points, direction: Sequence[float],
                 up: Sequence[float], args: argparse.Namespace) -> None:
    """Parallel projection filling the image with the points."""
    import numpy as np
    right, image_up = cs.view_basis(direction, up)
    if args.size == "auto":
        args.size = cs.auto_size(points, right, image_up, reserve=0 if (
            args.no_legend) else cs.LEGEND_RESERVE)
    view.ViewSize = list(args.size)
    aspect = args.size[0] / float(args.size[1])
    cx, cy, half = cs.fit_parallel(points, right, image_up, aspect)
    points = np.asarray(points, float)
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    depth = (points.mean(axis=0) @ d) * d
    focal = depth + cx * right + cy * image_up
    reach = float(np.ptp(points, axis=0).max()) * 3.0 + 1e-9
    view.CameraFocalPoint = list(focal)
    view.CameraPosition = list(focal + d * reach)
    view.CameraViewUp = list(up)
    view.CameraParallelProjection = 1
    view.CameraParallelScale = half / args.zoom


def counts_lines(args: argparse.Namespace, state_text: str, counts: Dict[int, int], n_cracks: int,
                 source: str, scale: Optional[float]) -> List[str]:
    """The text lines of the picture: title, state, crack counts, scale bar, source."""
    n_t = counts.get(cc.MODE_TENSILE, 0)
    n_s = counts.get(cc.MODE_SHEAR, 0)
    lines = [args.title] if args.title else []
    lines.append(state_text)
    lines.append("tensile: %d, shear: %d" % (n_t, n_s))
    other = n_cracks - n_t - n_s
    if other:
        lines.append("other mode: %d" % other)
    if scale is not None:
        lines.append("scale bar %s" % cs.length_text(scale))
    lines.append("cracks from %s" % source)
    return lines


def draw_frame(view: Any, args: argparse.Namespace, test: Dict[str, Any],
               particle_bounds: Optional[Sequence[float]], crack_bounds: Optional[Sequence[float]]
               ) -> Tuple[List[cs.Vector], Optional[float]]:
    """Draw the outline and the scale bar; return (points to frame, scale
    bar length or None)."""
    direction, up = cc.VIEW_DIRECTIONS[args.view]
    points = []
    for bounds in (particle_bounds, crack_bounds):
        if bounds is not None:
            points += box_corners(bounds)
    lines, shape = outline(test, particle_bounds, crack_bounds, direction)
    if lines is not None:
        if not args.no_outline:
            show_lines(view, lines, "outline", (0.25, 0.25, 0.25), 2.0)
        points = [p for line in lines for p in line]
    notch = cs.notch_polyline(test)
    if notch is not None:
        show_lines(view, [notch], "notch", (0.85, 0.1, 0.1), 3.0)
    if not points:
        points = box_corners([-1e-3, 1e-3] * 3)
    if args.no_scale_bar:
        return points, None
    span = shape[2] if shape else max(
        max(p[i] for p in points) - min(p[i] for p in points) for i in range(3))
    bar, scale = show_scale_bar(view, points, *cs.view_basis(direction, up), span)
    return list(points) + bar, scale


def main(argv: Optional[Sequence[str]]) -> int:
    """Exit code of softbond render: 0, or 2 on a missing run or state."""
    args = parse_args(argv)
    from paraview import simple as pvs

    run_dir = os.path.abspath(args.run_dir)
    if not os.path.isdir(run_dir) and not run_dir.endswith(".pvd"):
        sys.stderr.write("render-cracks: %s: not a directory\n" % run_dir)
        return 2
    series = cc.find_crack_series(run_dir)
    if run_dir.endswith(".pvd"):
        run_dir = os.path.dirname(run_dir)
    try:
        step, state_text = resolve(run_dir, args, series)
        cracks, counts, source = crack_set(run_dir, args, series, step)
        test = cs.read_json(os.path.join(run_dir, "test.json"))
    except cs.StateError as error:
        sys.stderr.write("render-cracks: %s\n" % error)
        return 2
    direction, up = cc.VIEW_DIRECTIONS[args.view]

    view = new_view(args)
    ppath = particle_path(run_dir, args, step)
    particle_bounds = show_particles(view, ppath, args) if ppath else None
    crack_bounds = show_cracks(view, cracks, counts, args)
    points, scale = draw_frame(view, args, test, particle_bounds, crack_bounds)
    show_text(view, counts_lines(args, state_text, counts,
                                 cracks.GetNumberOfPoints(), source, scale))
    frame_camera(view, points, direction, up, args)

    out = os.path.abspath(args.out_png)
    if os.path.dirname(out) and not os.path.isdir(os.path.dirname(out)):
        os.makedirs(os.path.dirname(out))
    pvs._DisableFirstRenderCameraReset()
    pvs.Render(view)
    pvs.SaveScreenshot(out, view, ImageResolution=list(args.size),
                       OverrideColorPalette="WhiteBackground",
                       TransparentBackground=0)
    sys.stdout.write("render-cracks: %s step %d (tensile: %d, shear: %d) -> %s\n"
                     % (source, step, counts.get(cc.MODE_TENSILE, 0),
                        counts.get(cc.MODE_SHEAR, 0), out))
    return 0


def _run():
    """Run main() and return its exit status.

    pvbatch 5.11 crashes (SIGSEGV) in its finalisation when the script calls
    sys.exit(), so SystemExit (e.g. from argparse) and errors are caught here
    and a non-zero status is returned through os._exit() instead."""
    import traceback
    try:
        rc = main(sys.argv[1:])
    except SystemExit as e:
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        if e.code is not None and not isinstance(e.code, int):
            sys.stderr.write("%s\n" % e.code)
    except Exception:
        traceback.print_exc()
        rc = 1
    sys.stdout.flush()
    sys.stderr.flush()
    if rc:
        os._exit(rc)
    return rc


if __name__ == "__main__":
    _run()
