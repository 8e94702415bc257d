"""Which state a crack picture shows, and the geometry drawn around it.

Plain Python and numpy (no ParaView), used by render_cracks.py and tested
by tests/post/test_crack_state.py.

The state is a step S: the peak, the 80 % post-peak point (the state the
statistics of analyze-run use), the stop step or a given step. The cracks
drawn are the rows of cracks.csv with step <= S (exact); only when there is
no cracks.csv are they taken from the VTK frame at or before S.
"""

import json
import math
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from softbond import analysis as sp

STATES = ("peak", "80", "stop")
AUTO_HEIGHT = 900
AUTO_MIN_WIDTH = 760
AUTO_MAX_WIDTH = 1800
LEGEND_RESERVE = 150  # pixels kept free right (and left) of the specimen
STATE_TEXT = {"peak": "peak", "80": "80 % post-peak", "stop": "stop"}
# stop.json 'frames' keys of each state (written by the lab scenes).
FRAME_KEYS = {"peak": "peak", "80": "post80", "stop": "stop"}

# A point or direction (x, y, z), points as an (n, 3) array or a list of them, and the
# specimen outline of specimen_shape: (centre, axis, diameter [m], length [m]).
Vector = Union[Sequence[float], np.ndarray]
Points = Union[np.ndarray, Sequence[Vector]]
Shape = Tuple[List[float], Tuple[float, float, float], float, float]


class StateError(Exception):
    """A state that cannot be found; the message is one line."""


def read_json(path: str) -> Dict[str, Any]:
    """The object in a JSON file; {} when there is no such file."""
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as handle:
            content = json.load(handle)
    except ValueError as error:
        raise StateError(f"{path}: not valid JSON ({error})")
    if not isinstance(content, dict):
        raise StateError(f"{path}: not a JSON object")
    return content


def parse_at(text: str) -> Union[str, int]:
    """'peak', '80', 'stop' or a non-negative step number (int)."""
    if text in STATES:
        return text
    try:
        step = int(text)
    except ValueError:
        raise StateError(f"--at {text!r}: accepted peak, 80, stop or a step "
                         f"number")
    if step < 0:
        raise StateError(f"--at {text}: a step must be >= 0")
    return step


def summary_steps(run_dir: str) -> Dict[str, int]:
    """{'peak': step, '80': step, 'stop': last row} from stress_strain.csv,
    or {} when the run cannot be analysed."""
    try:
        run = sp.load_run(run_dir)
    except sp.RunError:
        return {}
    curve = sp.statistic_curve(run)
    _, _, peak_index = sp.peak(curve)
    return {"peak": int(curve[sp.STEP][peak_index]),
            "80": int(sp.point_80_post_peak(curve).step),
            "stop": int(curve[sp.STEP][-1])}


def resolve_step(run_dir: str, at: Union[str, int],
                 last_frame_step: Optional[int] = None) -> Tuple[int, str]:
    """(step, text) of the state 'at' (see parse_at).

    Order: stop.json 'frames' (written by the scenes), then the curve
    (stress_strain.csv: peak, 80 % point, last row; stop.json 'final_step'
    for stop), then, for 'stop' only, the last VTK frame.
    """
    if isinstance(at, int):
        return at, f"step {at}"
    stop = read_json(os.path.join(run_dir, "stop.json"))
    frames = stop.get("frames") or {}
    step = frames.get(FRAME_KEYS[at])
    if step is None and at == "stop":
        step = stop.get("final_step")
    if step is None:
        step = summary_steps(run_dir).get(at)
    if step is None and at == "stop":
        step = last_frame_step
    if step is None:
        raise StateError(f"{run_dir}: cannot find the {STATE_TEXT[at]} step "
                         f"(no stop.json frames, no readable test.json and "
                         f"stress_strain.csv); give --at STEP")
    return int(step), f"{STATE_TEXT[at]}, step {int(step)}"


def csv_cracks(run_dir: str, step: float) -> Optional[sp.Columns]:
    """Columns of the cracks.csv rows with step <= step, or None without
    cracks.csv."""
    path = os.path.join(run_dir, "cracks.csv")
    if not os.path.isfile(path):
        return None
    cracks = sp.read_cracks(run_dir)
    for name in ("x_m", "y_m", "z_m", "radius_m"):
        cracks.setdefault(name, np.zeros(len(cracks["step"])))
    return sp.cracks_up_to(cracks, step)


def mode_counts(modes: Vector) -> Dict[int, int]:
    """{mode: count} of an array of modes."""
    values, counts = np.unique(np.asarray(modes, dtype=int),
                               return_counts=True)
    return {int(v): int(c) for v, c in zip(values, counts)}


def at_or_before(items: Sequence[Tuple[Any, ...]], step: float) -> Optional[Tuple[Any, ...]]:
    """The item (step first) with the largest step <= step; the first item
    when all are later; None for no items."""
    if not items:
        return None
    before = [item for item in items if item[0] <= step]
    return before[-1] if before else items[0]


def nice_length(span: float) -> float:
    """A round scale-bar length (1, 2 or 5 x 10^k) of about span / 4."""
    target = span / 4.0
    if target <= 0:
        return 1e-3
    power = 10.0 ** math.floor(math.log10(target))
    for factor in (5.0, 2.0, 1.0):
        if factor * power <= target:
            return factor * power
    return power


def length_text(metres: float) -> str:
    """A length in millimetres for the picture, e.g. '5 mm'."""
    return f"{metres * 1e3:g} mm"


def specimen_axis(test: Dict[str, Any]) -> Tuple[float, float, float]:
    """Unit axis of the specimen: y for a Brazilian disc, z otherwise."""
    return (0.0, 1.0, 0.0) if test.get("test") == "brazilian" else \
        (0.0, 0.0, 1.0)


def bounds_centre(bounds: Sequence[float]) -> List[float]:
    """The centre [x, y, z] of bounds (xmin, xmax, ymin, ymax, zmin, zmax)."""
    return [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]


def specimen_shape(test: Dict[str, Any], particle_bounds: Optional[Sequence[float]] = None,
                   centre_bounds: Optional[Sequence[float]] = None) -> Optional[Shape]:
    """(centre, axis, diameter, length) of the specimen outline.

    From the bounds of the particles drawn when given (the current,
    deformed specimen), else from test.json (diameter_m, and height_m or
    thickness_m) centred on centre_bounds (e.g. the cracks'); None when
    neither is known.
    """
    axis = specimen_axis(test)
    k = 1 if axis[1] else 2
    if particle_bounds is not None:
        extents = [particle_bounds[2 * i + 1] - particle_bounds[2 * i]
                   for i in range(3)]
        diameter = max(e for i, e in enumerate(extents) if i != k)
        return bounds_centre(particle_bounds), axis, diameter, extents[k]
    diameter = test.get("diameter_m")
    length = test.get("thickness_m" if k == 1 else "height_m")
    if not diameter or not length:
        return None
    centre = bounds_centre(centre_bounds) if centre_bounds else [0.0] * 3
    return centre, axis, float(diameter), float(length)


def notch_polyline(test: Dict[str, Any]) -> Optional[List[np.ndarray]]:
    """The notch of a notched specimen's test.json as a line from its mouth to its tip
    (notch_tip_m - notch_m notch_direction to notch_tip_m) [m]; None without a notch."""
    if not all(test.get(k) for k in ("notch_tip_m", "notch_direction", "notch_m")):
        return None
    tip = np.asarray(test["notch_tip_m"], float)
    return [tip - float(test["notch_m"]) * np.asarray(test["notch_direction"], float), tip]


def _basis(axis):
    """Two unit vectors perpendicular to the axis."""
    if axis[2]:
        return np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    return np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])


def outline_polylines(centre: Vector, axis: Vector, diameter: float, length: float,
                      view_dir: Vector, n: int = 96) -> List[np.ndarray]:
    """Polylines of a cylinder's outline seen from view_dir: its two end
    circles and the two generators on its silhouette."""
    centre, axis = np.asarray(centre, float), np.asarray(axis, float)
    e1, e2 = _basis(axis)
    radius = 0.5 * diameter
    angles = np.linspace(0.0, 2.0 * np.pi, n + 1)
    ring = np.outer(np.cos(angles), e1) + np.outer(np.sin(angles), e2)
    lines = [centre + sign * 0.5 * length * axis + radius * ring
             for sign in (-1.0, 1.0)]
    view = np.asarray(view_dir, float)
    side = np.cross(axis, view)
    if np.linalg.norm(side) > 1e-9 * np.linalg.norm(view):
        side = side / np.linalg.norm(side)
        for sign in (-1.0, 1.0):
            foot = centre + sign * radius * side
            lines.append(np.array([foot - 0.5 * length * axis,
                                   foot + 0.5 * length * axis]))
    return lines


def view_basis(direction: Vector, up: Vector) -> Tuple[np.ndarray, np.ndarray]:
    """(right, up) unit vectors of the image for a camera looking from
    direction (focal point to camera) with view-up up."""
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    right = np.cross(np.asarray(up, float), d)
    right /= np.linalg.norm(right)
    return right, np.cross(d, right)


def fit_parallel(points: Points, right: np.ndarray, up: np.ndarray, aspect: float,
                 top: float = 0.16, bottom: float = 0.08,
                 side: float = 0.04) -> Tuple[float, float, float]:
    """(centre along right, centre along up, parallel scale) framing all
    points in an image of width / height = aspect, with headroom fractions
    of the points' height above (for the text) and below (for the scale-bar
    label), and side of their width left and right."""
    points = np.asarray(points, float)
    x, y = points @ right, points @ up
    width, height = max(np.ptp(x), 1e-12), max(np.ptp(y), 1e-12)
    low, high = y.min() - bottom * height, y.max() + top * height
    half = max(0.5 * (high - low), 0.5 * width * (1 + 2 * side) / aspect)
    return 0.5 * (x.min() + x.max()), 0.5 * (low + high), half


def auto_size(points: Points, right: np.ndarray, up: np.ndarray, height: int = AUTO_HEIGHT,
              reserve: int = 0) -> Tuple[int, int]:
    """(width, height) of an image the points fill (fit_parallel's
    headroom) with reserve pixels free on either side (for a legend), at
    AUTO_MIN_WIDTH to AUTO_MAX_WIDTH wide; width even."""
    _, _, half = fit_parallel(points, right, up, 1e9)
    points = np.asarray(points, float)
    needed = np.ptp(points @ right) * 1.08 / (2.0 * half)
    width = int(round(needed * height / 2.0 + reserve)) * 2
    return min(AUTO_MAX_WIDTH, max(AUTO_MIN_WIDTH, width)), height


def scale_bar(points: Points, right: np.ndarray, up: np.ndarray, span: float
              ) -> Tuple[np.ndarray, np.ndarray, float]:
    """(start, end, length) of a scale bar below the lower left of the
    points' image, about span / 4 long."""
    points = np.asarray(points, float)
    x, y = points @ right, points @ up
    length = nice_length(span)
    depth = points.mean(axis=0) - (points.mean(axis=0) @ right) * right \
        - (points.mean(axis=0) @ up) * up
    start = depth + x.min() * right + (y.min() - 0.06 * np.ptp(y)) * up
    return start, start + length * right, length
