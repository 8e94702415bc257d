"""Interactive ParaView view of a LIGGGHTS crack run (time series).

    CRACKS_RUN_DIR=/path/to/run paraview --script=post/softbond/paraview/cracks_view.py

(or, from the ParaView GUI: View > Python Shell > Run Script, after setting
CRACKS_RUN_DIR before starting paraview; under pvpython/pvbatch the run
directory may also be given as the first argument.)

Opens RUN_DIR/cracks.pvd (all output steps as one time series) with each
crack drawn as a thin disc (cylinder glyph, radius = bond radius, height
0.1 * radius, axis = crack normal), coloured by mode (tensile blue, shear
green), a per-time-step count annotation, and -- if present -- the particle
files RUN_DIR/particles/particles_<step>.vtk as faint grey spheres, put on
the same time axis as the cracks.  Use the VCR toolbar / time slider to step
through the run.

Optional environment variables:
  CRACKS_SAVE_STATE=FILE.pvsm   also save the set-up as a ParaView state file
                                (open later with File > Load State, or
                                paraview --state=FILE.pvsm)
  CRACKS_SCREENSHOT=FILE.png    save a screenshot of the last time step
                                (useful with pvbatch; see README.md)
"""

import os
import sys
import tempfile
from typing import Any, Dict, Optional

from paraview import simple as pvs


from softbond.paraview import crack_common as cc

CRACK_ARRAYS = ["mode", "normal", "radius", "step"]


def _run_dir():
    d = os.environ.get("CRACKS_RUN_DIR")
    if not d:
        args = [a for a in sys.argv[1:] if not a.startswith("-")]
        if args and os.path.exists(args[0]):
            d = args[0]
    if not d:
        raise RuntimeError("cracks_view.py: set CRACKS_RUN_DIR=/path/to/run_dir")
    return os.path.abspath(d)


def _write_particle_series(path, particle_files, step_to_time):
    """ParaView file-series meta file (JSON, ``*.vtk.series``) listing the
    particle files with times on the crack series' time axis.  (A .pvd
    cannot be used: the PVD reader only reads XML VTK files.)"""
    import json
    files = [{"name": os.path.abspath(f), "time": step_to_time(s)}
             for s, f in particle_files]
    with open(path, "w") as f:
        json.dump({"file-series-version": "1.0", "files": files}, f, indent=1)


def _in_gui():
    try:
        with open("/proc/self/cmdline", "rb") as f:
            argv0 = f.read().split(b"\0")[0].decode("utf-8", "replace")
        return os.path.basename(argv0).startswith("paraview")
    except OSError:
        return False


def _go_to_time(t):
    """Show time ``t``.  In the GUI (5.11, --script) setting the animation
    scene's time from a script hangs, so only the time keeper is set there
    (the GUI's VCR controls follow the data time steps by themselves)."""
    if _in_gui():
        pvs.GetTimeKeeper().Time = t
    else:
        scene = pvs.GetAnimationScene()
        scene.UpdateAnimationUsingDataTimeSteps()
        scene.AnimationTime = t


def _white_view(view):
    if view is None:
        view = pvs.GetActiveViewOrCreate("RenderView")
    pvs.SetActiveView(view)
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    cc.setup_lighting(view)
    return view


def _show_cracks(run_dir, series, view, last_time):
    """The crack time series as glyphs coloured by mode, with the legend."""
    pvd = run_dir if run_dir.endswith(".pvd") else os.path.join(run_dir, "cracks.pvd")
    if os.path.isfile(pvd):
        cracks = pvs.PVDReader(registrationName="cracks.pvd", FileName=pvd)
    else:
        cracks = pvs.XMLPolyDataReader(registrationName="cracks",
                                       FileName=[p for _, _, p in series])
    if hasattr(cracks, "PointArrays"):
        cracks.PointArrays = CRACK_ARRAYS
    cracks.UpdatePipeline(last_time)     # last step: arrays are known
    _go_to_time(last_time)
    glyph = cc.make_crack_glyph(cracks, arrays=CRACK_ARRAYS)
    gdisp = pvs.Show(glyph, view)
    lut = cc.mode_lookup_table()
    cc.style_crack_display(gdisp, lut)
    cc.style_legend(pvs.GetScalarBar(lut, view))
    pvs.Hide(cracks, view)
    return cracks, glyph


def _show_counts(cracks, view):
    """Per-step counts of tensile and shear cracks, upper left."""
    ann = pvs.PythonAnnotation(registrationName="crack counts", Input=cracks)
    ann.ArrayAssociation = "Point Data"
    # NB: ParaView splits annotation expressions at ' and ' -- avoid it.
    ann.Expression = (
        "('t = %g' % t_value if 't_value' in dir() else '') + '\\n' + "
        "('tensile: %d, shear: %d' % ((mode == 1).sum(), (mode == 2).sum()) "
        "if 'mode' in dir() else 'tensile: 0, shear: 0')")
    adisp = pvs.Show(ann, view)
    adisp.Color = [0.0, 0.0, 0.0]
    adisp.FontSize = 18
    adisp.WindowLocation = "Upper Left Corner"
    return ann


def _show_particles(pfiles, series, view, last_time, state_file):
    """The particle frames on the cracks' time axis, as faint spheres."""
    ext = os.path.splitext(pfiles[0][1])[1]           # .vtk (or .vtp/.vtu)
    pfiles = [f for f in pfiles if f[1].endswith(ext)]
    if state_file:   # keep the series file next to the state file
        pser = os.path.splitext(os.path.abspath(state_file))[0] + "_particles" + ext + ".series"
    else:
        pser = os.path.join(tempfile.mkdtemp(prefix="cracks_view_"),
                            "particles" + ext + ".series")
    _write_particle_series(pser, pfiles, cc.step_to_time_mapper(series))
    particles = pvs.OpenDataFile(pser)
    pvs.RenameSource("particles", particles)
    particles.UpdatePipeline(last_time)
    pglyph = cc.make_particle_glyph(particles)
    pglyph.UpdatePipeline(last_time)
    pdisp = pvs.Show(pglyph, view)
    r = cc.particle_radius(particles)
    cc.style_particle_display(
        pdisp, cc.auto_particle_opacity(pglyph.GetDataInformation().GetBounds(), r, "iso"))
    pvs.Hide(particles, view)
    return particles, pglyph


def open_run(run_dir: str, view: Optional[Any] = None,
             state_file: Optional[str] = None) -> Dict[str, Any]:
    """Build the pipeline; returns dict of the main proxies."""
    series = cc.find_crack_series(run_dir)
    if not series:
        raise RuntimeError("no cracks.pvd / cracks_*.vtp in %s" % run_dir)
    view = _white_view(view)
    last_time = max(t for _, t, _ in series)
    cracks, glyph = _show_cracks(run_dir, series, view, last_time)
    proxies = {"view": view, "cracks": cracks, "crack_glyph": glyph,
               "annotation": _show_counts(cracks, view)}
    pfiles = cc.find_particle_files(run_dir)
    if pfiles:
        particles, pglyph = _show_particles(pfiles, series, view, last_time, state_file)
        proxies.update(particles=particles, particle_glyph=pglyph)
        bounds = pglyph.GetDataInformation().GetBounds()
    else:
        glyph.UpdatePipeline(last_time)
        bounds = glyph.GetDataInformation().GetBounds()
    _go_to_time(last_time)
    if bounds[0] <= bounds[1]:
        cc.set_camera(view, bounds, "iso", 1.15)
    pvs.SetActiveSource(glyph)
    pvs.Render(view)
    return proxies


def main() -> None:
    """Open the run, then save the state file and the screenshot asked for."""
    run_dir = _run_dir()
    state = os.environ.get("CRACKS_SAVE_STATE")
    shot = os.environ.get("CRACKS_SCREENSHOT")
    proxies = open_run(run_dir, state_file=state)
    if state:
        pvs.SaveState(os.path.abspath(state))
        print("cracks_view: state saved to %s" % state)
    if shot:
        proxies["view"].ViewSize = [1200, 900]
        pvs.SaveScreenshot(os.path.abspath(shot), proxies["view"],
                           ImageResolution=[1200, 900],
                           OverrideColorPalette="WhiteBackground")
        print("cracks_view: screenshot saved to %s" % shot)


main()
