"""Render the crack pattern of a LIGGGHTS bonded-particle run to a PNG.

Run with pvbatch (normally through the ``post/render-cracks`` launcher):

    xvfb-run -a pvbatch post/paraview/render_cracks.py RUN_DIR OUT.png \
        [--step N | --last] [--view iso|front|side|top] [--size WxH]

Each crack (a vertex of ``cracks_<step>.vtp``) is drawn as a thin disc
(cylinder glyph, radius = ``radius``, height = 0.1 * radius) whose axis is
the crack ``normal``; tensile cracks (mode 1) blue, shear cracks (mode 2)
green.  If ``RUN_DIR/particles/particles_<step>.vtk`` files exist, the one
whose step is closest to the crack step is drawn underneath as faint grey
spheres.  A text annotation gives the counts ("tensile: N, shear: M").
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crack_common as cc  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="render-cracks",
        description="Render LIGGGHTS bond cracks (tensile blue, shear green) "
                    "as discs over faint particles to a PNG.")
    p.add_argument("run_dir", help="run directory with cracks.pvd / cracks_*.vtp "
                   "(or the path of a crack .pvd file)")
    p.add_argument("out_png", help="output PNG file")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--step", type=int, default=None,
                   help="output step to render (default: last). If there is no "
                        "crack file for exactly this step, the next later file "
                        "is used and cracks with step > N are left out.")
    g.add_argument("--last", action="store_true", help="render the last step (default)")
    p.add_argument("--view", choices=sorted(cc.VIEW_DIRECTIONS), default="iso",
                   help="camera direction (front: x right z up; side: y right "
                        "z up; iso: from (+x,-y,+z); default iso)")
    p.add_argument("--size", default="1200x900", help="image size WxH (default 1200x900)")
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
    p.add_argument("--zoom", type=float, default=1.15,
                   help="camera dolly factor after fitting the specimen "
                        "(>1 zooms in; default %(default)s)")
    a = p.parse_args(argv)
    try:
        w, h = (int(v) for v in a.size.lower().split("x"))
        if w <= 0 or h <= 0:
            raise ValueError
    except ValueError:
        p.error("--size must look like 1200x900")
    a.size = (w, h)
    if a.particle_opacity != "auto":
        try:
            a.particle_opacity = float(a.particle_opacity)
        except ValueError:
            p.error("--particle-opacity must be a number in [0,1] or 'auto'")
    return a


def choose_crack_file(series, step):
    """(path, file_step, max_step_filter or None)."""
    if step is None:
        s, _, path = series[-1]
        return path, s, None
    for s, _, path in series:
        if s == step:
            return path, s, None
    later = [x for x in series if x[0] > step]
    if later:
        s, _, path = later[0]
        return path, s, step
    s, _, path = series[-1]
    sys.stderr.write("render-cracks: step %d is after the last crack output "
                     "(%d); rendering step %d\n" % (step, s, s))
    return path, s, None


def read_cracks(path, max_step=None):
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


def main(argv):
    args = parse_args(argv)
    from paraview import simple as pvs

    run_dir = os.path.abspath(args.run_dir)
    series = cc.find_crack_series(run_dir)
    if not series:
        sys.stderr.write("render-cracks: no cracks.pvd / cracks_*.vtp in %s\n" % run_dir)
        return 2
    crack_path, crack_step, max_step = choose_crack_file(series, args.step)
    shown_step = crack_step if max_step is None else max_step
    cracks, counts = read_cracks(crack_path, max_step)
    n_cracks = cracks.GetNumberOfPoints()

    view = pvs.CreateView("RenderView")
    pvs.SetActiveView(view)
    view.ViewSize = list(args.size)
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 1 if args.axes else 0
    if hasattr(view, "UseFXAA"):
        view.UseFXAA = 1
    cc.setup_lighting(view)

    bounds = None

    def merge(b, c):
        if b is None:
            return list(c)
        return [min(b[0], c[0]), max(b[1], c[1]), min(b[2], c[2]),
                max(b[3], c[3]), min(b[4], c[4]), max(b[5], c[5])]

    # -- particles (optional) ---------------------------------------------
    if args.particles is None:
        ppath = cc.closest_particle_file(cc.find_particle_files(run_dir), shown_step)
    elif args.particles.lower() == "none":
        ppath = None
    else:
        ppath = os.path.abspath(args.particles)
    if ppath:
        preader = pvs.OpenDataFile(ppath)
        if preader is None:
            sys.stderr.write("render-cracks: cannot open particle file %s\n" % ppath)
        else:
            preader.UpdatePipeline()
            if preader.GetDataInformation().GetNumberOfPoints() > 0:
                pglyph = cc.make_particle_glyph(preader)
                pglyph.UpdatePipeline()
                pbounds = pglyph.GetDataInformation().GetBounds()
                opacity = args.particle_opacity
                if opacity == "auto":
                    opacity = cc.auto_particle_opacity(
                        pbounds, cc.particle_radius(preader), args.view)
                pdisp = pvs.Show(pglyph, view)
                cc.style_particle_display(pdisp, opacity)
                bounds = merge(bounds, pbounds)
                sys.stdout.write("render-cracks: particles %s (opacity %.3g)\n"
                                 % (ppath, opacity))
            else:
                sys.stdout.write("render-cracks: particles %s (empty)\n" % ppath)

    # -- cracks --------------------------------------------------------------
    if n_cracks > 0:
        csrc = pvs.TrivialProducer(registrationName="cracks")
        csrc.GetClientSideObject().SetOutput(cracks)
        csrc.UpdatePipeline()
        arrays = [cracks.GetPointData().GetArrayName(i)
                  for i in range(cracks.GetPointData().GetNumberOfArrays())]
        cglyph = cc.make_crack_glyph(csrc, arrays=arrays)
        cdisp = pvs.Show(cglyph, view)
        labels = dict((m, "%s: %d" % (cc.MODE_NAMES.get(m, "mode %d" % m), c))
                      for m, c in counts.items())
        lut = cc.mode_lookup_table(labels)
        cc.style_crack_display(cdisp, lut)
        if not args.no_legend:
            bar = pvs.GetScalarBar(lut, view)
            cc.style_legend(bar)
        cglyph.UpdatePipeline()
        if bounds is None:
            bounds = list(cglyph.GetDataInformation().GetBounds())

    # -- annotation ----------------------------------------------------------
    n_t = counts.get(cc.MODE_TENSILE, 0)
    n_s = counts.get(cc.MODE_SHEAR, 0)
    lines = []
    if args.title:
        lines.append(args.title)
    lines.append("step %d" % shown_step)
    lines.append("tensile: %d, shear: %d" % (n_t, n_s))
    other = n_cracks - n_t - n_s
    if other:
        lines.append("other mode: %d" % other)
    text = pvs.Text(registrationName="counts", Text="\n".join(lines))
    tdisp = pvs.Show(text, view)
    tdisp.Color = [0.0, 0.0, 0.0]
    tdisp.FontSize = 18
    tdisp.WindowLocation = "Upper Left Corner"

    if bounds is None:
        bounds = [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0]
    cc.set_camera(view, bounds, args.view, args.zoom)

    out = os.path.abspath(args.out_png)
    if os.path.dirname(out) and not os.path.isdir(os.path.dirname(out)):
        os.makedirs(os.path.dirname(out))
    pvs.Render(view)
    pvs.SaveScreenshot(out, view, ImageResolution=list(args.size),
                       OverrideColorPalette="WhiteBackground",
                       TransparentBackground=0)
    sys.stdout.write("render-cracks: %s step %d (tensile: %d, shear: %d) -> %s\n"
                     % (os.path.basename(crack_path), shown_step, n_t, n_s, out))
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
