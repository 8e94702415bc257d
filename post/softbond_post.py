"""Post-processing of softbond run directories (see post/README.md).

A run directory holds test.json, stress_strain.csv and cracks.csv. Every
function here is pure: it takes the loaded arrays and returns numbers.
"""

import csv
import json
import math
import os
import warnings
from dataclasses import dataclass

import numpy as np

STEP = "step"
STRAIN = "strain_axial"
STRESS = "stress_axial_pa"
LATERAL = "strain_lateral"

MODE_TENSILE = 1
MODE_SHEAR = 2

CRACK_COLUMNS = ("step", "time_s", "id1", "id2", "mode", "x_m", "y_m", "z_m",
                 "nx", "ny", "nz", "radius_m", "fn_N", "fs_N", "mb_Nm", "mt_Nm",
                 "delta_n_m", "theta_rad", "softened", "released_J",
                 "dissipated_J")

STRENGTH_KEY = {"ucs": "ucs_mpa", "triaxial": "ucs_mpa",
                "extension": "ucs_mpa", "uts": "uts_mpa",
                "brazilian": "uts_mpa"}

AXIAL_EXTENSION_POSITIVE_TESTS = ("uts", "extension")

ANGLE_DECIMALS = 9


@dataclass
class Run:
    path: str
    test: dict
    curve: dict
    cracks: dict


@dataclass
class Point:
    """A point of the curve between rows index-1 and index.

    stress and strain are interpolated with weight fraction on row index
    (1.0 means row index itself); step is the step of row index, the row
    up to which cracks are counted.
    """
    stress: float
    strain: float
    step: float
    index: int
    fraction: float = 1.0
    reached: bool = True


def parse_float(text):
    text = text.strip()
    return float(text) if text else math.nan


def read_header(path):
    with open(path, newline="") as handle:
        for row in csv.reader(handle):
            if row and not row[0].lstrip().startswith("#"):
                return [name.strip() for name in row]
    raise ValueError(f"{path}: no header row")


def read_values_slowly(path, width):
    """Row-by-row parser that also accepts empty fields (read as NaN)."""
    with open(path, newline="") as handle:
        rows = [row for row in csv.reader(handle)
                if row and not row[0].lstrip().startswith("#")][1:]
    for number, row in enumerate(rows, start=2):
        if len(row) != width:
            raise ValueError(f"{path}: data row {number - 1} has {len(row)} "
                             f"fields, header has {width}")
    return np.array([[parse_float(v) for v in row] for row in rows],
                    dtype=float).reshape(-1, width)


def read_values(path, width):
    """Numeric rows after the header; numpy's fast reader when it can."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2,
                                comments="#", dtype=float)
    except ValueError:
        return read_values_slowly(path, width)
    if values.size == 0:
        return np.zeros((0, width))
    if values.shape[1] != width:
        raise ValueError(f"{path}: rows have {values.shape[1]} fields, "
                         f"header has {width}")
    return values


def read_columns(path):
    """Read a comma-separated file with one header row into name -> array."""
    header = read_header(path)
    values = read_values(path, len(header))
    return {name: values[:, k] for k, name in enumerate(header)}


def empty_cracks():
    return {name: np.zeros(0) for name in CRACK_COLUMNS}


def load_run(run_dir):
    """Load test.json, stress_strain.csv and (if present) cracks.csv."""
    with open(os.path.join(run_dir, "test.json")) as handle:
        test = json.load(handle)
    curve = read_columns(os.path.join(run_dir, "stress_strain.csv"))
    for name in (STEP, STRAIN, STRESS):
        if name not in curve:
            raise ValueError(f"{run_dir}: stress_strain.csv lacks '{name}'")
    crack_path = os.path.join(run_dir, "cracks.csv")
    cracks = read_columns(crack_path) if os.path.exists(crack_path) \
        else empty_cracks()
    for name in ("step", "mode", "nx", "ny", "nz"):
        cracks.setdefault(name, np.zeros(0))
    return Run(run_dir, test, curve, cracks)


def peak(curve):
    """(peak stress, strain at peak, row index); first row of the maximum."""
    index = int(np.nanargmax(curve[STRESS]))
    return float(curve[STRESS][index]), float(curve[STRAIN][index]), index


def column_at(curve, name, index, fraction=1.0):
    """Column value a fraction of the way from row index-1 to row index."""
    column = curve[name]
    if fraction == 1.0:
        return float(column[index])
    return float(column[index - 1] + fraction * (column[index] -
                                                 column[index - 1]))


def point_at(curve, index, fraction=1.0, reached=True):
    return Point(column_at(curve, STRESS, index, fraction),
                 column_at(curve, STRAIN, index, fraction),
                 float(curve[STEP][index]),
                 index, fraction, reached)


def crossing_point(curve, index, level):
    """Point where the stress reaches level between rows index-1 and index."""
    if index == 0:
        return point_at(curve, 0)
    before, after = curve[STRESS][index - 1], curve[STRESS][index]
    fraction = 1.0 if after == before else (level - before) / (after - before)
    return point_at(curve, index, float(fraction))


def pre_peak_point(curve, fraction):
    """Interpolated point where the stress first reaches fraction * peak."""
    peak_stress, _, peak_index = peak(curve)
    level = fraction * peak_stress
    index = int(np.argmax(curve[STRESS][:peak_index + 1] >= level))
    return crossing_point(curve, index, level)


def point_80_post_peak(curve, fraction=0.8):
    """First post-peak crossing of fraction * peak, interpolated.

    `index` and `step` are those of the first row after the peak with
    stress <= fraction * peak; strain is interpolated linearly between the
    row before it and that row, so stress is exactly fraction * peak. If the
    stress never drops that far the last row is returned, reached=False.
    """
    peak_stress, _, peak_index = peak(curve)
    level = fraction * peak_stress
    below = np.nonzero(curve[STRESS][peak_index + 1:] <= level)[0]
    if len(below) == 0:
        return point_at(curve, len(curve[STRESS]) - 1, reached=False)
    return crossing_point(curve, peak_index + 1 + int(below[0]), level)


def pre_peak_window(curve, low, high, names=(STRAIN, STRESS)):
    """Mask of pre-peak rows with low*peak <= stress <= high*peak."""
    peak_stress, _, peak_index = peak(curve)
    stress = curve[STRESS]
    mask = (stress >= low * peak_stress) & (stress <= high * peak_stress)
    mask[peak_index + 1:] = False
    for name in names:
        mask &= np.isfinite(curve[name])
    return mask


def fitted_slope(x, y):
    """Least-squares slope of y against x; NaN with fewer than two points."""
    if len(x) < 2 or np.ptp(x) == 0:
        return math.nan
    return float(np.polyfit(x, y, 1)[0])


def young_secant(curve):
    half = pre_peak_point(curve, 0.5)
    return half.stress / half.strain if half.strain else math.nan


def young_fit(curve, low=0.2, high=0.5):
    window = pre_peak_window(curve, low, high)
    return fitted_slope(curve[STRAIN][window], curve[STRESS][window])


def young_modulus(curve):
    """(secant modulus at 50 % of peak, least-squares fit over 20-50 %), Pa."""
    return young_secant(curve), young_fit(curve)


def axial_is_extension_positive(test):
    """True when strain_axial is positive in extension for this test."""
    override = test.get("axial_positive")
    if override is not None:
        return override == "extension"
    return test.get("test") in AXIAL_EXTENSION_POSITIVE_TESTS


def poisson_sign(test):
    """Factor turning strain_lateral / strain_axial into Poisson's ratio."""
    return -1.0 if axial_is_extension_positive(test) else 1.0


def has_lateral(curve):
    return LATERAL in curve and bool(np.any(np.isfinite(curve[LATERAL])))


def poisson_secant(curve, test):
    half = pre_peak_point(curve, 0.5)
    lateral = column_at(curve, LATERAL, half.index, half.fraction)
    if not math.isfinite(lateral) or not half.strain:
        return None
    return poisson_sign(test) * lateral / half.strain


def poisson_fit(curve, test, low=0.2, high=0.5):
    window = pre_peak_window(curve, low, high, names=(STRAIN, LATERAL))
    slope = fitted_slope(curve[STRAIN][window], curve[LATERAL][window])
    return None if math.isnan(slope) else poisson_sign(test) * slope


def poisson(curve, test):
    """(secant at 50 % of peak, fit over 20-50 %); (None, None) w/o lateral."""
    if not has_lateral(curve):
        return None, None
    return poisson_secant(curve, test), poisson_fit(curve, test)


def crack_counts(cracks, step):
    """(n_tensile, n_shear) of cracks with crack step <= step."""
    modes = cracks["mode"][cracks["step"] <= step]
    return (int(np.count_nonzero(modes == MODE_TENSILE)),
            int(np.count_nonzero(modes == MODE_SHEAR)))


def eta_pct(n_tensile, n_shear):
    """Shear crack percentage 100*shear/(shear+tensile); None if no cracks."""
    total = n_tensile + n_shear
    return None if total == 0 else 100.0 * n_shear / total


def orientation_deg(cracks):
    """Angle between crack normal and horizontal plane, degrees in [0, 90]."""
    normals = np.column_stack([cracks["nx"], cracks["ny"], cracks["nz"]])
    lengths = np.linalg.norm(normals, axis=1)
    sine = np.abs(cracks["nz"]) / np.where(lengths > 0, lengths, 1.0)
    return np.round(np.degrees(np.arcsin(np.clip(sine, 0.0, 1.0))),
                    ANGLE_DECIMALS)


def orientation_histogram(alpha_deg, modes, bin_width=10.0):
    """(edges, n_tensile, n_shear) over [0, 90].

    Bins are [lo, hi) except the last, which is [lo, 90] closed, so 0 deg
    falls in the first bin, 90 deg in the last, and an interior edge (e.g.
    10 deg) in the bin above it.
    """
    edges = np.arange(0.0, 90.0 + bin_width / 2, bin_width)
    tensile = np.histogram(alpha_deg[modes == MODE_TENSILE], bins=edges)[0]
    shear = np.histogram(alpha_deg[modes == MODE_SHEAR], bins=edges)[0]
    return edges, tensile, shear


def cracks_up_to(cracks, step):
    """Crack columns restricted to cracks with step <= step."""
    keep = cracks["step"] <= step
    return {name: column[keep] for name, column in cracks.items()}


def crack_strains(curve, cracks):
    """Axial strain at each crack, interpolated from the curve by step."""
    return np.interp(cracks["step"], curve[STEP], curve[STRAIN])


def finite_or_none(value):
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def scaled(value, factor):
    value = finite_or_none(value)
    return None if value is None else value * factor


def summarize(run):
    """The summary.json dictionary of a run (see post/README.md)."""
    curve, cracks = run.curve, run.cracks
    peak_stress, peak_strain, peak_index = peak(curve)
    point80 = point_80_post_peak(curve)
    secant, fit = young_modulus(curve)
    nu_secant, nu_fit = poisson(curve, run.test)
    tensile_peak, shear_peak = crack_counts(cracks, curve[STEP][peak_index])
    tensile_80, shear_80 = crack_counts(cracks, point80.step)
    test = run.test.get("test")
    return {
        "test": test,
        STRENGTH_KEY.get(test, "ucs_mpa"): peak_stress / 1e6,
        "peak_strain": peak_strain,
        "peak_step": float(curve[STEP][peak_index]),
        "young_gpa": scaled(secant, 1e-9),
        "young_fit_gpa": scaled(fit, 1e-9),
        "poisson": finite_or_none(nu_secant),
        "poisson_fit": finite_or_none(nu_fit),
        "strain_80": point80.strain,
        "stress_80_mpa": point80.stress / 1e6,
        "step_80": point80.step,
        "reached_80_post_peak": point80.reached,
        "n_tensile_peak": tensile_peak,
        "n_shear_peak": shear_peak,
        "eta_pct_peak": eta_pct(tensile_peak, shear_peak),
        "n_tensile_80": tensile_80,
        "n_shear_80": shear_80,
        "eta_pct_80": eta_pct(tensile_80, shear_80),
        "chi": run.test.get("chi"),
        "tau_over_sigma": run.test.get("tau_over_sigma"),
    }


def strength_mpa(summary):
    """The peak strength of a summary, whichever key holds it."""
    return summary.get("ucs_mpa", summary.get("uts_mpa"))

