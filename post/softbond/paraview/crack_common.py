"""Shared helpers for the ParaView crack visualisation scripts.

Used by ``render_cracks.py`` (batch, pvbatch) and ``cracks_view.py``
(interactive, ``paraview --script``).  Only the file-discovery helpers are
plain Python; the pipeline helpers need ``paraview.simple`` (i.e. must run
inside pvbatch / pvpython / the ParaView GUI).

Run directory layout (written by the LIGGGHTS crack fix and dump custom/vtk):

    RUN_DIR/cracks.pvd                 VTK collection of the crack files
    RUN_DIR/cracks_<step>.vtp          XML PolyData, one vertex per crack,
                                       point arrays mode (1 tensile,
                                       2 shear), normal (3), radius, step
    RUN_DIR/particles/particles_<step>.vtk   optional legacy VTK particles
"""

import glob
import os
import re
import xml.etree.ElementTree as ET
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

MODE_TENSILE = 1
MODE_SHEAR = 2
MODE_NAMES = {MODE_TENSILE: "tensile", MODE_SHEAR: "shear"}
# Colours as in the paper's Fig. 4: tensile blue, shear green.
MODE_COLORS = {MODE_TENSILE: (0.0, 0.0, 1.0), MODE_SHEAR: (0.0, 0.7, 0.0)}
UNKNOWN_MODE_COLOR = (0.5, 0.5, 0.5)

PARTICLE_COLOR = (0.8, 0.8, 0.8)   # light grey
PARTICLE_OPACITY = 0.1
# Upper bound of the accumulated opacity of all particle layers between the
# camera and the back of the specimen (used by auto_particle_opacity).
PARTICLE_STACK_OPACITY = 0.5
DISC_THICKNESS = 0.1               # disc height as a fraction of its radius

_CRACK_RE = re.compile(r"^cracks_(\d+)\.vtp$")
_VTP_STEP_RE = re.compile(r"^.*_(\d+)\.vtp$")   # <prefix>_<step>.vtp in a .pvd
_PARTICLE_RE = re.compile(r"^particles_(\d+)\.(vtk|vtp|vtu)$")


def _step_from_name(path, regex):
    m = regex.match(os.path.basename(path))
    return int(m.group(1)) if m else None


def find_crack_series(run_dir: str) -> List[Tuple[int, float, str]]:
    """Return [(step, time, path), ...] sorted by step.

    ``cracks.pvd`` is authoritative when present (its ``timestep`` attribute,
    the simulated time in s as written by fix softbond/cracks, is kept as the
    time value); otherwise ``cracks_*.vtp`` are globbed.  The step is taken
    from the file name (``<prefix>_<step>.vtp``), falling back to the pvd
    timestep when the name does not carry one.  ``run_dir`` may also be the
    path of a .pvd file (other prefixes than ``cracks``).
    """
    run_dir = os.path.abspath(run_dir)
    if run_dir.endswith(".pvd") and os.path.isfile(run_dir):
        # a collection given directly (fix softbond/cracks 'vtk PREFIX'
        # with a prefix other than 'cracks')
        pvd, run_dir = run_dir, os.path.dirname(run_dir)
    else:
        pvd = os.path.join(run_dir, "cracks.pvd")
    series = []
    if os.path.isfile(pvd):
        root = ET.parse(pvd).getroot()
        for ds in root.iter("DataSet"):
            fname = ds.get("file")
            if not fname:
                continue
            path = fname if os.path.isabs(fname) else os.path.join(run_dir, fname)
            t = ds.get("timestep")
            tval = float(t) if t not in (None, "") else None
            step = _step_from_name(path, _VTP_STEP_RE)
            if step is None:
                step = int(round(tval)) if tval is not None else len(series)
            series.append((step, tval if tval is not None else float(step), path))
    if not series:
        for path in glob.glob(os.path.join(run_dir, "cracks_*.vtp")):
            step = _step_from_name(path, _VTP_STEP_RE)
            if step is not None:
                series.append((step, float(step), path))
    series.sort(key=lambda s: s[0])
    return series


def find_particle_files(run_dir: str) -> List[Tuple[int, str]]:
    """Return [(step, path), ...] of RUN_DIR/particles/particles_<step>.vtk
    (also .vtp/.vtu), sorted by step.  Other files there (e.g. LIGGGHTS
    bounding-box files) are ignored.  ``run_dir`` may be a .pvd path (its
    directory is used)."""
    run_dir = os.path.abspath(run_dir)
    if run_dir.endswith(".pvd") and os.path.isfile(run_dir):
        run_dir = os.path.dirname(run_dir)
    pdir = os.path.join(run_dir, "particles")
    files = []
    for path in glob.glob(os.path.join(pdir, "particles_*")):
        step = _step_from_name(path, _PARTICLE_RE)
        if step is not None:
            files.append((step, path))
    files.sort()
    return files


def closest_particle_file(files: Sequence[Tuple[int, str]],
                          step: Optional[float]) -> Optional[str]:
    """Particle file whose step is closest to ``step`` (ties: the earlier
    one); the last file when ``step`` is None; None when there are none."""
    if not files:
        return None
    if step is None:
        return files[-1][1]
    return min(files, key=lambda f: (abs(f[0] - step), f[0]))[1]


def step_to_time_mapper(series: Sequence[Tuple[int, float, str]]
                        ) -> Callable[[float], float]:
    """Function mapping a step number to the crack series' time value.

    Used to put particle files on the same time axis as cracks.pvd (whose
    timestep attribute may be the step or the simulated time).  Linear
    interpolation / extrapolation between crack outputs."""
    pts = sorted({(s, t) for s, t, _ in series})
    if len(pts) == 0:
        return float
    if len(pts) == 1:
        s0, t0 = pts[0]
        return (lambda s: float(s)) if s0 == t0 else (lambda s: t0)

    def f(s):
        for (sa, ta), (sb, tb) in zip(pts, pts[1:]):
            if s <= sb or (sb, tb) == pts[-1]:
                if sb == sa:
                    return ta
                return ta + (tb - ta) * (s - sa) / float(sb - sa)
        return pts[-1][1]
    return f


# --------------------------------------------------------------------------
# ParaView pipeline helpers (need paraview.simple)
# --------------------------------------------------------------------------

def point_array_names(proxy: Any) -> List[str]:
    """The names of the point arrays of a ParaView proxy's data."""
    info = proxy.GetDataInformation().DataInformation
    pinfo = info.GetPointDataInformation()
    return [pinfo.GetArrayInformation(i).GetName()
            for i in range(pinfo.GetNumberOfArrays())]


def particle_radius(reader: Any) -> Optional[float]:
    """Typical particle radius (mid-range of the ``radius`` array), or None."""
    ainfo = reader.GetDataInformation().DataInformation \
        .GetPointDataInformation().GetArrayInformation("radius")
    if ainfo is None:
        return None
    lo, hi = ainfo.GetComponentRange(0)
    return 0.5 * (lo + hi) if hi > 0 else None


def make_crack_glyph(source: Any, resolution: int = 24,
                     arrays: Optional[Sequence[str]] = None) -> Any:
    """Cylinder glyphs as thin discs: radius = point array ``radius``,
    height = DISC_THICKNESS * radius, disc axis along ``normal``."""
    from paraview import simple as pvs
    if arrays is None:
        arrays = point_array_names(source)
    g = pvs.Glyph(registrationName="crack discs", Input=source,
                  GlyphType="Cylinder")
    g.GlyphMode = "All Points"
    # The cylinder glyph source has its axis along Y; Glyph aligns the
    # glyph's X axis with the orientation vector, so rotate Y onto X first.
    g.GlyphTransform.Rotate = [0.0, 0.0, 90.0]
    g.GlyphType.Radius = 1.0              # times ScaleArray (= bond radius)
    g.GlyphType.Height = DISC_THICKNESS   # times ScaleArray
    g.GlyphType.Resolution = resolution
    g.GlyphType.Capping = 1
    if "normal" in arrays:
        g.OrientationArray = ["POINTS", "normal"]
    else:
        g.OrientationArray = ["POINTS", "No orientation array"]
    _scale_by_radius(g, arrays)
    return g


def _scale_by_radius(glyph, arrays):
    """Scale a glyph by the ``radius`` point array when the source has one."""
    if "radius" in arrays:
        glyph.ScaleArray = ["POINTS", "radius"]
        glyph.ScaleFactor = 1.0
    else:
        glyph.ScaleArray = ["POINTS", "No scale array"]


def make_particle_glyph(source: Any, arrays: Optional[Sequence[str]] = None,
                        resolution: int = 12) -> Any:
    """Sphere glyphs scaled by the particle ``radius`` point array."""
    from paraview import simple as pvs
    if arrays is None:
        arrays = point_array_names(source)
    g = pvs.Glyph(registrationName="particle spheres", Input=source,
                  GlyphType="Sphere")
    g.GlyphMode = "All Points"
    g.OrientationArray = ["POINTS", "No orientation array"]
    g.GlyphType.Radius = 1.0
    g.GlyphType.ThetaResolution = resolution
    g.GlyphType.PhiResolution = max(4, resolution // 2 + 2)
    _scale_by_radius(g, arrays)
    return g


def mode_lookup_table(labels: Optional[Dict[int, str]] = None) -> Any:
    """Categorical colour map for the ``mode`` array.

    ``labels``: {mode: legend text}; only these modes are listed in the
    legend (default: both tensile and shear)."""
    from paraview import simple as pvs
    lut = pvs.GetColorTransferFunction("mode")
    lut.InterpretValuesAsCategories = 1
    if labels is None:
        labels = dict(MODE_NAMES)
    ann, cols = [], []
    for mode in sorted(labels):
        ann += [str(mode), labels[mode]]
        cols += list(MODE_COLORS.get(mode, UNKNOWN_MODE_COLOR))
    lut.Annotations = ann
    lut.IndexedColors = cols
    lut.NanColor = list(UNKNOWN_MODE_COLOR)
    if hasattr(lut, "NanOpacity"):
        lut.NanOpacity = 1.0
    return lut


def setup_lighting(view: Any) -> None:
    """Headlight only (light at the camera) instead of ParaView's light kit:
    discs facing the camera get their full mode colour (0,0,1) / (0,0.7,0),
    oblique ones are shaded darker; no washed-out highlights.  Also turns
    depth peeling off (see below)."""
    if hasattr(view, "UseLight"):
        view.UseLight = 0          # light kit off
    if hasattr(view, "LightSwitch"):
        view.LightSwitch = 1       # headlight on
    if hasattr(view, "DepthPeeling"):
        # All translucent geometry is the particles, all of one colour and
        # opacity, so plain alpha blending gives the same picture in any
        # order; depth peeling made a 12k-particle render ~3x slower.
        view.DepthPeeling = 0


def style_crack_display(disp: Any, lut: Any) -> None:
    """Colour a crack display by mode through lut, with some ambient light."""
    from paraview import simple as pvs
    pvs.ColorBy(disp, ("POINTS", "mode"))
    disp.LookupTable = lut
    # Some ambient light so that discs seen obliquely keep a clearly
    # recognisable (if darker) mode colour.
    disp.Ambient = 0.3
    disp.Diffuse = 0.7
    disp.Specular = 0.0


def style_particle_display(disp: Any, opacity: float = PARTICLE_OPACITY) -> None:
    """Draw a particle display in solid light grey at the given opacity."""
    disp.ColorArrayName = ["POINTS", ""]
    disp.AmbientColor = list(PARTICLE_COLOR)
    disp.DiffuseColor = list(PARTICLE_COLOR)
    disp.Opacity = opacity
    disp.Specular = 0.0


def style_legend(bar: Any, title: str = "crack mode") -> None:
    """Show a scalar bar in black text at the upper right corner."""
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = 16
    bar.LabelFontSize = 14
    bar.WindowLocation = "Upper Right Corner"
    bar.Visibility = 1


VIEW_DIRECTIONS = {
    # name: (direction from focal point to camera, view up)
    "iso": ((1.0, -1.0, 0.8), (0.0, 0.0, 1.0)),
    "front": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),   # x right, z up
    "side": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),     # y right, z up
    "top": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),      # x right, y up
}


def set_camera(view: Any, bounds: Sequence[float], name: str = "iso",
               zoom: float = 1.0) -> None:
    """Point the camera at the centre of ``bounds`` from direction ``name``
    and fit the bounds into the view."""
    d, up = VIEW_DIRECTIONS[name]
    cx = 0.5 * (bounds[0] + bounds[1])
    cy = 0.5 * (bounds[2] + bounds[3])
    cz = 0.5 * (bounds[4] + bounds[5])
    diag = max(1e-12, ((bounds[1] - bounds[0]) ** 2 + (bounds[3] - bounds[2]) ** 2
                       + (bounds[5] - bounds[4]) ** 2) ** 0.5)
    view.CameraFocalPoint = [cx, cy, cz]
    view.CameraPosition = [cx + d[0] * diag, cy + d[1] * diag, cz + d[2] * diag]
    view.CameraViewUp = list(up)
    view.CameraParallelProjection = 0
    view.ResetCamera(*bounds)
    if zoom != 1.0:
        view.GetActiveCamera().Dolly(zoom)


def auto_particle_opacity(bounds: Sequence[float], radius: Optional[float],
                          view_name: str = "iso", base: float = PARTICLE_OPACITY,
                          stack: float = PARTICLE_STACK_OPACITY) -> float:
    """Per-sphere opacity: ``base`` (0.1), lowered for thick specimens so
    that the L sphere layers along the viewing direction add up to at most
    ``stack``: 1 - (1 - a)**L <= stack.  L = longest chord of the specimen's
    bounding box along the view direction / particle diameter."""
    if not radius or radius <= 0:
        return base
    d, _ = VIEW_DIRECTIONS[view_name]
    norm = sum(c * c for c in d) ** 0.5
    # longest chord of the bounding box along the view direction
    depth = min((bounds[2 * i + 1] - bounds[2 * i]) / (abs(c) / norm)
                for i, c in enumerate(d) if c != 0.0)
    layers = max(1.0, depth / (2.0 * radius))
    return min(base, 1.0 - (1.0 - stack) ** (1.0 / layers))
