"""Post-processing of softbond run directories (see post/README.md).

A run directory holds test.json, stress_strain.csv and cracks.csv. Every
function here is pure: it takes the loaded arrays and returns numbers.
"""

import csv
import json
import math
import os
import re
import warnings
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from softbond import repo

STEP = "step"
STRAIN = "strain_axial"
STRESS = "stress_axial_pa"
LATERAL = "strain_lateral"

REPO = repo.REPO
SCHEMA_HEADER = os.path.join(repo.CONTACT_MODELS, "softbond_crack_schema.h")
RECORDS_HEADER = os.path.join(repo.CONTACT_MODELS, "softbond_records.h")

# Columns of a CSV file (a curve, the cracks): column name -> values.
Columns = Dict[str, np.ndarray]


def crack_schema(path: str = SCHEMA_HEADER) -> List[Dict[str, str]]:
    """The crack record's columns as fix softbond/cracks declares them: a list of dicts with
    name, unit, meaning, kind ("Integer" or "Real") and vtk (its VTK point array, "" if none)."""
    with open(path) as handle:
        text = handle.read()
    entry = re.compile(r'\{"(\w+)",\s*"([^"]*)",\s*"([^"]*)",\s*k(Integer|Real),\s*"([^"]*)"')
    columns = [dict(zip(("name", "unit", "meaning", "kind", "vtk"), m.groups()))
               for m in entry.finditer(text)]
    if not columns:
        raise ValueError(f"{path}: no crack columns found")
    return columns


def crack_mode(name: str, path: str = RECORDS_HEADER) -> int:
    """The value of a CrackMode constant (kCrackTensile, kCrackShear) of softbond_records.h."""
    with open(path) as handle:
        m = re.search(r"\b%s\s*=\s*(\d+)" % name, handle.read())
    if not m:
        raise ValueError(f"{path}: no crack mode {name}")
    return int(m.group(1))


def crack_schema_markdown(columns: Optional[Sequence[Dict[str, str]]] = None) -> str:
    """The column table of doc/fix_softbond_cracks.md, generated from the crack schema."""
    rows = ["| column | meaning | unit |", "|--------|---------|------|"]
    for c in columns or crack_schema():
        meaning = c["meaning"].replace("|", "\\|")
        rows.append("| `%s` | %s | %s |" % (c["name"], meaning, c["unit"].replace("-", "–")))
    return "\n".join(rows) + "\n"


MODE_TENSILE = crack_mode("kCrackTensile")
MODE_SHEAR = crack_mode("kCrackShear")
CRACK_COLUMNS = tuple(c["name"] for c in crack_schema())

DEVIATOR = "stress_deviatoric_pa"
LOAD = "load_n"
BENDING_SHARE = "bending_share"
PHASE = "phase"

KNOWN_TESTS = ("ucs", "uts", "triaxial", "extension", "brazilian", "scb", "beam")
TOUGHNESS_TESTS = ("scb", "beam")

# Kept for the drivers and the lab tests: triaxial and extension runs still
# carry ucs_mpa (peak of stress_axial_pa), Brazilian runs uts_mpa (= bts_mpa).
STRENGTH_KEY = {"ucs": "ucs_mpa", "triaxial": "ucs_mpa",
                "extension": "ucs_mpa", "uts": "uts_mpa",
                "brazilian": "uts_mpa"}

# Fraction of rows with negative stress above which a curve is suspicious.
NEGATIVE_ROWS_WARNING = 0.5

AXIAL_EXTENSION_POSITIVE_TESTS = ("uts", "extension")

ANGLE_DECIMALS = 9


class RunError(Exception):
    """A run directory the tools cannot read; the message is one line."""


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


def parse_float(text: str) -> float:
    """The number in a CSV field; NaN for an empty field."""
    text = text.strip()
    return float(text) if text else math.nan


def read_header(path: str) -> List[str]:
    """The column names: the first row that is not a # comment."""
    with open(path, newline="") as handle:
        for row in csv.reader(handle):
            if row and not row[0].lstrip().startswith("#"):
                return [name.strip() for name in row]
    raise ValueError(f"{path}: no header row")


def read_values_slowly(path: str, width: int) -> np.ndarray:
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


def read_values(path: str, width: int) -> np.ndarray:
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


def read_columns(path: str) -> Columns:
    """Read a comma-separated file with one header row into name -> array."""
    header = read_header(path)
    values = read_values(path, len(header))
    return {name: values[:, k] for k, name in enumerate(header)}


def empty_cracks() -> Columns:
    """The crack columns of a run without cracks: every column empty."""
    return {name: np.zeros(0) for name in CRACK_COLUMNS}


def read_test_json(run_dir: str) -> Dict[str, Any]:
    """The test.json object of run_dir; RunError if missing or not an object."""
    path = os.path.join(run_dir, "test.json")
    try:
        with open(path) as handle:
            test = json.load(handle)
    except FileNotFoundError:
        raise RunError(f"{run_dir}: no test.json (is this a run directory?)")
    except json.JSONDecodeError as error:
        raise RunError(f"{path}: not valid JSON ({error.msg}, line "
                       f"{error.lineno})")
    if not isinstance(test, dict):
        raise RunError(f"{path}: not a JSON object")
    return test


def check_test_name(test: Dict[str, Any], run_dir: str) -> None:
    """Raise RunError unless test.json names one of KNOWN_TESTS."""
    name = test.get("test")
    if name not in KNOWN_TESTS:
        raise RunError(f"{run_dir}/test.json: unknown test {name!r}; known "
                       f"tests: {', '.join(KNOWN_TESTS)}")


def read_curve(run_dir: str) -> Columns:
    """The columns of stress_strain.csv; RunError if missing, empty or incomplete."""
    path = os.path.join(run_dir, "stress_strain.csv")
    if not os.path.isfile(path):
        raise RunError(f"{run_dir}: no stress_strain.csv")
    try:
        curve = read_columns(path)
    except ValueError as error:
        raise RunError(str(error))
    for name in (STEP, STRAIN, STRESS):
        if name not in curve:
            raise RunError(f"{path}: no column '{name}'")
    if len(curve[STEP]) == 0:
        raise RunError(f"{path}: header but no data rows")
    if not np.any(np.isfinite(curve[STRESS])):
        raise RunError(f"{path}: '{STRESS}' has no finite value")
    return curve


def read_cracks(run_dir: str) -> Columns:
    """The loading cracks of cracks.csv; empty columns without the file."""
    path = os.path.join(run_dir, "cracks.csv")
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        return empty_cracks()
    try:
        cracks = read_columns(path)
    except ValueError as error:
        raise RunError(str(error))
    for name in ("step", "mode", "nx", "ny", "nz"):
        cracks.setdefault(name, np.zeros(0))
    return loading_cracks(cracks)


def loading_cracks(cracks: Columns) -> Columns:
    """The cracks of the loading: the rows of phase 1 when the table has any (a lab test of
    fix softbond/labtest, whose phase-0 rows broke before loading), else all rows."""
    phase = cracks.get(PHASE)
    if phase is None or not np.any(phase == 1):
        return cracks
    keep = phase == 1
    return {name: values[keep] for name, values in cracks.items()}


def load_run(run_dir: str) -> Run:
    """Load test.json, stress_strain.csv and (if present) cracks.csv.

    Raises RunError with a one-line message on a directory that is not a
    run, an unknown test name, or an unreadable or empty file.
    """
    if not os.path.isdir(run_dir):
        raise RunError(f"{run_dir}: not a directory")
    test = read_test_json(run_dir)
    check_test_name(test, run_dir)
    return Run(run_dir, test, read_curve(run_dir), read_cracks(run_dir))


def peak(curve: Columns) -> Tuple[float, float, int]:
    """(peak stress, strain at peak, row index); first row of the maximum."""
    index = int(np.nanargmax(curve[STRESS]))
    return float(curve[STRESS][index]), float(curve[STRAIN][index]), index


def column_at(curve: Columns, name: str, index: int, fraction: float = 1.0) -> float:
    """Column value a fraction of the way from row index-1 to row index."""
    column = curve[name]
    if fraction == 1.0:
        return float(column[index])
    return float(column[index - 1] + fraction * (column[index] -
                                                 column[index - 1]))


def point_at(curve: Columns, index: int, fraction: float = 1.0,
             reached: bool = True) -> Point:
    """The Point a fraction of the way from row index-1 to row index."""
    return Point(column_at(curve, STRESS, index, fraction),
                 column_at(curve, STRAIN, index, fraction),
                 float(curve[STEP][index]),
                 index, fraction, reached)


def crossing_point(curve: Columns, index: int, level: float) -> Point:
    """Point where the stress reaches level between rows index-1 and index."""
    if index == 0:
        return point_at(curve, 0)
    before, after = curve[STRESS][index - 1], curve[STRESS][index]
    fraction = 1.0 if after == before else (level - before) / (after - before)
    return point_at(curve, index, float(fraction))


def pre_peak_point(curve: Columns, fraction: float) -> Point:
    """Interpolated point where the stress first reaches fraction * peak."""
    peak_stress, _, peak_index = peak(curve)
    level = fraction * peak_stress
    index = int(np.argmax(curve[STRESS][:peak_index + 1] >= level))
    return crossing_point(curve, index, level)


def stop_level(curve: Columns, peak_stress: float, fraction: float = 0.8) -> float:
    """The post-peak level [Pa]: fraction * peak, or for a peak at or below zero (confined
    extension past the corner of the envelope: sigma3 compressive at failure) fraction of the
    rise from the first row, as fix softbond/labtest stops (contact_models/physics/
    lab_test_rule.h)."""
    start = float(curve[STRESS][0])
    if peak_stress > 0.0 or start >= 0.0:
        return fraction * peak_stress
    return start + fraction * (peak_stress - start)


def point_80_post_peak(curve: Columns, fraction: float = 0.8) -> Point:
    """First post-peak crossing of stop_level (fraction * peak), interpolated.

    `index` and `step` are those of the first row after the peak with
    stress <= fraction * peak; strain is interpolated linearly between the
    row before it and that row, so stress is exactly fraction * peak. If the
    stress never drops that far the last row is returned, reached=False.
    """
    peak_stress, _, peak_index = peak(curve)
    level = stop_level(curve, peak_stress, fraction)
    below = np.nonzero(curve[STRESS][peak_index + 1:] <= level)[0]
    if len(below) == 0:
        return point_at(curve, len(curve[STRESS]) - 1, reached=False)
    return crossing_point(curve, peak_index + 1 + int(below[0]), level)


def pre_peak_window(curve: Columns, low: float, high: float,
                    names: Sequence[str] = (STRAIN, STRESS)) -> np.ndarray:
    """Mask of pre-peak rows with low*peak <= stress <= high*peak."""
    peak_stress, _, peak_index = peak(curve)
    stress = curve[STRESS]
    mask = (stress >= low * peak_stress) & (stress <= high * peak_stress)
    mask[peak_index + 1:] = False
    for name in names:
        mask &= np.isfinite(curve[name])
    return mask


def fitted_slope(x: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of y against x; NaN with fewer than two points."""
    if len(x) < 2 or np.ptp(x) == 0:
        return math.nan
    return float(np.polyfit(x, y, 1)[0])


def young_secant(curve: Columns) -> float:
    """Secant modulus at 50 % of the peak, Pa; NaN at zero strain."""
    half = pre_peak_point(curve, 0.5)
    return half.stress / half.strain if half.strain else math.nan


def young_fit(curve: Columns, low: float = 0.2, high: float = 0.5) -> float:
    """Least-squares modulus over low-high of the pre-peak stress, Pa."""
    window = pre_peak_window(curve, low, high)
    return fitted_slope(curve[STRAIN][window], curve[STRESS][window])


def young_modulus(curve: Columns) -> Tuple[float, float]:
    """(secant modulus at 50 % of peak, least-squares fit over 20-50 %), Pa."""
    return young_secant(curve), young_fit(curve)


def axial_is_extension_positive(test: Dict[str, Any]) -> bool:
    """True when strain_axial is positive in extension for this test."""
    override = test.get("axial_positive")
    if override is not None:
        return override == "extension"
    return test.get("test") in AXIAL_EXTENSION_POSITIVE_TESTS


def poisson_sign(test: Dict[str, Any]) -> float:
    """Factor turning strain_lateral / strain_axial into Poisson's ratio."""
    return -1.0 if axial_is_extension_positive(test) else 1.0


def has_lateral(curve: Columns) -> bool:
    """True when the curve has a strain_lateral column with a finite value."""
    return LATERAL in curve and bool(np.any(np.isfinite(curve[LATERAL])))


def poisson_secant(curve: Columns, test: Dict[str, Any]) -> Optional[float]:
    """Poisson's ratio at 50 % of the peak; None without a lateral strain there."""
    half = pre_peak_point(curve, 0.5)
    lateral = column_at(curve, LATERAL, half.index, half.fraction)
    if not math.isfinite(lateral) or not half.strain:
        return None
    return poisson_sign(test) * lateral / half.strain


def poisson_fit(curve: Columns, test: Dict[str, Any], low: float = 0.2,
                high: float = 0.5) -> Optional[float]:
    """Least-squares Poisson's ratio over low-high of the peak; None below 2 rows."""
    window = pre_peak_window(curve, low, high, names=(STRAIN, LATERAL))
    slope = fitted_slope(curve[STRAIN][window], curve[LATERAL][window])
    return None if math.isnan(slope) else poisson_sign(test) * slope


def poisson(curve: Columns, test: Dict[str, Any]) -> Tuple[Optional[float], Optional[float]]:
    """(secant at 50 % of peak, fit over 20-50 %); (None, None) w/o lateral."""
    if not has_lateral(curve):
        return None, None
    return poisson_secant(curve, test), poisson_fit(curve, test)


def crack_counts(cracks: Columns, step: float) -> Tuple[int, int]:
    """(n_tensile, n_shear) of cracks with crack step <= step."""
    modes = cracks["mode"][cracks["step"] <= step]
    return (int(np.count_nonzero(modes == MODE_TENSILE)),
            int(np.count_nonzero(modes == MODE_SHEAR)))


def eta_pct(n_tensile: int, n_shear: int) -> Optional[float]:
    """Shear crack percentage 100*shear/(shear+tensile); None if no cracks."""
    total = n_tensile + n_shear
    return None if total == 0 else 100.0 * n_shear / total


def orientation_deg(cracks: Columns) -> np.ndarray:
    """Angle between crack normal and horizontal plane, degrees in [0, 90]."""
    normals = np.column_stack([cracks["nx"], cracks["ny"], cracks["nz"]])
    lengths = np.linalg.norm(normals, axis=1)
    sine = np.abs(cracks["nz"]) / np.where(lengths > 0, lengths, 1.0)
    return np.round(np.degrees(np.arcsin(np.clip(sine, 0.0, 1.0))),
                    ANGLE_DECIMALS)


def orientation_histogram(alpha_deg: np.ndarray, modes: np.ndarray, bin_width: float = 10.0
                          ) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(edges, n_tensile, n_shear) over [0, 90].

    Bins are [lo, hi) except the last, which is [lo, 90] closed, so 0 deg
    falls in the first bin, 90 deg in the last, and an interior edge (e.g.
    10 deg) in the bin above it.
    """
    edges = np.arange(0.0, 90.0 + bin_width / 2, bin_width)
    tensile = np.histogram(alpha_deg[modes == MODE_TENSILE], bins=edges)[0]
    shear = np.histogram(alpha_deg[modes == MODE_SHEAR], bins=edges)[0]
    return edges, tensile, shear


def cracks_up_to(cracks: Columns, step: float) -> Columns:
    """Crack columns restricted to cracks with step <= step."""
    keep = cracks["step"] <= step
    return {name: column[keep] for name, column in cracks.items()}


def crack_strains(curve: Columns, cracks: Columns) -> np.ndarray:
    """Axial strain at each crack, interpolated from the curve by step."""
    return np.interp(cracks["step"], curve[STEP], curve[STRAIN])


def finite_or_none(value: Optional[float]) -> Optional[float]:
    """value as a float; None when it is None, NaN or infinite."""
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def scaled(value: Optional[float], factor: float) -> Optional[float]:
    """value * factor; None when value is None, NaN or infinite."""
    value = finite_or_none(value)
    return None if value is None else value * factor


def fitted_line(x: np.ndarray, y: np.ndarray) -> Tuple[float, float]:
    """(slope, intercept) of the least-squares line; NaNs below 2 points."""
    if len(x) < 2 or np.ptp(x) == 0:
        return math.nan, math.nan
    slope, intercept = np.polyfit(x, y, 1)
    return float(slope), float(intercept)


def with_stress(curve: Columns, stress: np.ndarray) -> Columns:
    """A copy of curve whose stress column is stress."""
    out = dict(curve)
    out[STRESS] = np.asarray(stress, dtype=float)
    return out


def confining_pa(run: Run) -> Optional[float]:
    """sigma3 of a triaxial run (sigma1 of an extension run), Pa, or None:
    test.json's confining_pa, else the mean of stress_lateral_pa."""
    value = run.test.get("confining_pa")
    if value is None and "stress_lateral_pa" in run.curve:
        value = float(np.nanmean(run.curve["stress_lateral_pa"]))
    return finite_or_none(value)


def brazilian_stress(run: Run) -> np.ndarray:
    """sigma_t = 2 P / (pi D t) from load_n, D and t of test.json; the
    stress_axial_pa column (already sigma_t) when one of them is missing."""
    diameter = run.test.get("diameter_m")
    thickness = run.test.get("thickness_m")
    if LOAD not in run.curve or not diameter or not thickness:
        return run.curve[STRESS]
    return 2.0 * run.curve[LOAD] / (math.pi * diameter * thickness)


def statistic_curve(run: Run) -> Columns:
    """The curve whose peak and 80 % point the statistics use."""
    if run.test.get("test") == "brazilian":
        return with_stress(run.curve, brazilian_stress(run))
    return run.curve


def deviator_curve(run: Run) -> Columns:
    """Curve of the deviator q = sigma1 - sigma3 of a triaxial run."""
    if DEVIATOR in run.curve:
        return with_stress(run.curve, run.curve[DEVIATOR])
    return with_stress(run.curve, run.curve[STRESS] - (confining_pa(run) or 0))


def rise_curve(curve: Columns) -> Columns:
    """Curve of the stress change from the first row (extension runs start
    at -sigma1 and rise to their peak)."""
    return with_stress(curve, curve[STRESS] - curve[STRESS][0])


def seating_strain(curve: Columns, low: float = 0.2, high: float = 0.5) -> float:
    """Strain where the line fitted over low-high of the peak reaches zero
    stress: the strain taken up by seating before the linear part."""
    window = pre_peak_window(curve, low, high)
    slope, intercept = fitted_line(curve[STRAIN][window],
                                   curve[STRESS][window])
    return -intercept / slope if slope else math.nan


def lateral_at_strain(curve: Columns, strain: float) -> float:
    """Lateral strain interpolated at an axial strain before the peak."""
    _, _, peak_index = peak(curve)
    axial = curve[STRAIN][:peak_index + 1]
    return float(np.interp(strain, axial, curve[LATERAL][:peak_index + 1]))


def seating_corrected_elastic(curve: Columns, test: Dict[str, Any]
                              ) -> Tuple[float, float, Optional[float], Optional[float], float]:
    """(E, E fit, nu, nu fit, seating strain) of a curve with a seating toe.

    E is the secant at 50 % of the peak measured from the corrected origin
    (the seating strain eps0, zero stress); nu = sign * (lateral at 50 % -
    lateral at eps0) / (strain at 50 % - eps0). The fits are those of
    young_fit and poisson_fit.
    """
    eps0 = seating_strain(curve)
    half = pre_peak_point(curve, 0.5)
    span = half.strain - eps0
    young = half.stress / span if span > 0 else math.nan
    nu = nu_fit = None
    if has_lateral(curve) and span > 0:
        lateral = column_at(curve, LATERAL, half.index, half.fraction)
        nu = poisson_sign(test) * (lateral - lateral_at_strain(curve, eps0)) \
            / span
        nu_fit = poisson_fit(curve, test)
    return young, young_fit(curve), nu, nu_fit, eps0


def elastic_keys(young: float, fit: float, nu: Optional[float],
                 nu_fit: Optional[float]) -> Dict[str, Optional[float]]:
    """The summary's moduli (GPa) and Poisson's ratios; None where not finite."""
    return {"young_gpa": scaled(young, 1e-9),
            "young_fit_gpa": scaled(fit, 1e-9),
            "poisson": finite_or_none(nu),
            "poisson_fit": finite_or_none(nu_fit)}


def uniaxial_keys(run: Run, peak_stress: float) -> Dict[str, Any]:
    """The summary keys of a ucs or uts run: strength (MPa) and elastic keys."""
    secant, fit = young_modulus(run.curve)
    nu_secant, nu_fit = poisson(run.curve, run.test)
    keys = {STRENGTH_KEY[run.test["test"]]: peak_stress / 1e6}
    keys.update(elastic_keys(secant, fit, nu_secant, nu_fit))
    return keys


def brazilian_keys(run: Run, peak_stress: float) -> Dict[str, Any]:
    """The summary keys of a Brazilian run: bts_mpa, uts_mpa, size, peak load."""
    keys = {"bts_mpa": peak_stress / 1e6, "uts_mpa": peak_stress / 1e6,
            "diameter_m": run.test.get("diameter_m"),
            "thickness_m": run.test.get("thickness_m")}
    if LOAD in run.curve:
        keys["peak_load_n"] = float(np.nanmax(run.curve[LOAD]))
    return keys


def triaxial_keys(run: Run, peak_stress: float) -> Dict[str, Any]:
    """The summary keys of a triaxial run: sigma1, sigma3, deviator and elastic keys."""
    deviator = deviator_curve(run)
    sigma3 = confining_pa(run)
    keys = {"sigma1_peak_mpa": peak_stress / 1e6,
            "sigma3_mpa": scaled(sigma3, 1e-6),
            "deviator_peak_mpa": float(np.nanmax(deviator[STRESS])) / 1e6,
            "ucs_mpa": peak_stress / 1e6}
    young, fit, nu, nu_fit, eps0 = seating_corrected_elastic(deviator,
                                                             run.test)
    keys.update(elastic_keys(young, fit, nu, nu_fit))
    keys["seating_strain"] = finite_or_none(eps0)
    return keys


def extension_keys(run: Run, peak_stress: float) -> Dict[str, Any]:
    """The summary keys of an extension run: sigma3 at failure, sigma1, elastic keys."""
    rise = rise_curve(run.curve)
    secant, fit = young_modulus(rise)
    nu_secant, nu_fit = poisson(rise, run.test)
    keys = {"sigma3_failure_mpa": -peak_stress / 1e6,
            "sigma1_mpa": scaled(confining_pa(run), 1e-6),
            "ucs_mpa": peak_stress / 1e6}
    keys.update(elastic_keys(secant, fit, nu_secant, nu_fit))
    return keys


def toughness_keys(run: Run, peak_stress: float) -> Dict[str, Any]:
    """K_IC from the peak load of an SCB or notched-beam test, and its process zone: the
    loading cracks up to the peak ahead of the notch tip, within half the ligament of the
    notch plane (post/softbond/fracture.py, doc/fracture_toughness.md)."""
    from softbond import fracture as kt
    t = run.test
    _, _, index = peak(run.curve)
    load = float(run.curve[LOAD][index]) if LOAD in run.curve else math.nan
    if t["test"] == "scb":
        kic = kt.scb_toughness(load, t["radius_m"], t["thickness_m"], t["notch_m"],
                               t["half_span_m"])
        ligament = t["radius_m"] - t["notch_m"]
    else:
        kic = kt.senb_toughness(load, t["span_m"], t["thickness_m"], t["height_m"], t["notch_m"])
        ligament = t["height_m"] - t["notch_m"]
    cracks = cracks_up_to(run.cracks, float(run.curve[STEP][index]))
    positions = np.column_stack([cracks.get(k, np.zeros(0)) for k in ("x_m", "y_m", "z_m")])
    zone = kt.process_zone(positions, t["notch_tip_m"], t["notch_direction"], t["notch_normal"],
                           0.5 * ligament)
    return {"kic_pa_sqrt_m": kic, "kic_mpa_sqrt_m": kic / 1e6, "peak_load_n": load,
            "nominal_peak_mpa": peak_stress / 1e6, "notch_m": t["notch_m"],
            "ligament_m": ligament, "fpz_length_m": zone["length_m"],
            "fpz_width_m": zone["width_m"], "fpz_cracks": zone["count"]}


TEST_KEYS = {"ucs": uniaxial_keys, "uts": uniaxial_keys, "scb": toughness_keys,
             "beam": toughness_keys,
             "brazilian": brazilian_keys, "triaxial": triaxial_keys,
             "extension": extension_keys}


def curve_warnings(run: Run, curve: Columns) -> List[str]:
    """Sentences about a curve that is probably not what the user meant."""
    stress = curve[STRESS]
    found = []
    negative = int(np.count_nonzero(stress < 0))
    if run.test.get("test") != "extension" and \
            negative > NEGATIVE_ROWS_WARNING * len(stress):
        found.append(f"stress_axial_pa is negative in {negative} of "
                     f"{len(stress)} rows: check its sign (compression "
                     f"positive for ucs, triaxial, brazilian; extension "
                     f"positive for uts, extension)")
    if peak(curve)[2] == 0:
        found.append("the peak is the first row: the stress never rose")
    return found


def bending_share_stats(cracks: Columns, step: float) -> Optional[Dict[str, Any]]:
    """Mean, quartiles and bending-dominated share (> 0.5) of the broken
    bonds' bending_share up to step; None without the column or cracks."""
    if BENDING_SHARE not in cracks:
        return None
    keep = (cracks["step"] <= step) & np.isin(cracks["mode"], (
        MODE_TENSILE, MODE_SHEAR)) & np.isfinite(cracks[BENDING_SHARE])
    values = cracks[BENDING_SHARE][keep]
    if len(values) == 0:
        return None
    modes = cracks["mode"][keep]
    q25, median, q75 = np.percentile(values, [25, 50, 75])
    by_mode = {name: float(np.mean(values[modes == mode]))
               if np.any(modes == mode) else None
               for name, mode in (("tensile", MODE_TENSILE),
                                  ("shear", MODE_SHEAR))}
    return {"n": int(len(values)), "mean": float(np.mean(values)),
            "q25": float(q25), "median": float(median), "q75": float(q75),
            "dominated_pct": 100.0 * float(np.mean(values > 0.5)),
            "mean_tensile": by_mode["tensile"],
            "mean_shear": by_mode["shear"]}


def bending_share_histogram(cracks: Columns, step: float, bins: int = 10
                            ) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """(edges, counts) of bending_share in [0, 1] (last bin closed) of the
    broken bonds up to step; None without the column."""
    if BENDING_SHARE not in cracks:
        return None
    keep = (cracks["step"] <= step) & np.isin(cracks["mode"], (
        MODE_TENSILE, MODE_SHEAR)) & np.isfinite(cracks[BENDING_SHARE])
    edges = np.arange(bins + 1) / bins  # k / bins: 0.3 is the float 0.3
    return edges, np.histogram(cracks[BENDING_SHARE][keep], bins=edges)[0]


def bending_keys(cracks: Columns, peak_step: float, step_80: float) -> Dict[str, float]:
    """The summary's bending_share keys at the peak and the 80 % point; {} without them."""
    keys = {}
    for suffix, step in (("peak", peak_step), ("80", step_80)):
        stats = bending_share_stats(cracks, step)
        if stats is not None:
            keys[f"bending_share_mean_{suffix}"] = stats["mean"]
            keys[f"bending_share_median_{suffix}"] = stats["median"]
            keys[f"bending_dominated_pct_{suffix}"] = stats["dominated_pct"]
    return keys


def summarize(run: Run) -> Dict[str, Any]:
    """The summary.json dictionary of a run (see post/README.md)."""
    curve, cracks = statistic_curve(run), run.cracks
    peak_stress, peak_strain, peak_index = peak(curve)
    peak_step = float(curve[STEP][peak_index])
    point80 = point_80_post_peak(curve)
    tensile_peak, shear_peak = crack_counts(cracks, peak_step)
    tensile_80, shear_80 = crack_counts(cracks, point80.step)
    summary = {"test": run.test["test"]}
    summary.update(TEST_KEYS[run.test["test"]](run, peak_stress))
    summary.update({
        "peak_strain": peak_strain,
        "peak_step": peak_step,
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
        "n_bonds_broken_before_loading": run.test.get("n_bonds_broken_before_loading"),
        "bond_loss_share": run.test.get("bond_loss_share"),
    })
    summary.update(bending_keys(cracks, peak_step, point80.step))
    summary["warnings"] = curve_warnings(run, curve)
    return summary


def volumetric_strain(curve: Columns, test: Dict[str, Any]) -> np.ndarray:
    """eps_v = eps_ax - 2 * sign * eps_lat, signed like strain_axial
    (sign = poisson_sign: lateral expansion reduces a compressive eps_v)."""
    return curve[STRAIN] - 2.0 * poisson_sign(test) * curve[LATERAL]


def azimuth_deg(cracks: Columns) -> np.ndarray:
    """Azimuth of the crack normal in the x-y plane, degrees in [0, 180):
    a normal and its opposite are one orientation."""
    azimuth = np.degrees(np.arctan2(cracks["ny"], cracks["nx"])) % 180.0
    return np.round(azimuth, ANGLE_DECIMALS) % 180.0
