"""Mode-I fracture toughness of notched lab specimens (doc/fracture_toughness.md).

- Semi-circular bend (SCB), the ISRM suggested method (Kuruppu, Obara, Ayatollahi, Chong and
  Funatsu 2014, Rock Mech Rock Eng 47:267-274): a half disc of radius R and thickness B, a
  straight notch of length a from the middle of its flat edge, on two supports at +-s, loaded
  at the top of its arc: K_IC = Y' P_max sqrt(pi a) / (2 R B), with the geometry factor
  Y' = -1.297 + 9.516 (s/R) - (0.47 + 16.457 (s/R)) beta + (1.071 + 34.401 (s/R)) beta^2,
  beta = a/R, fitted for 0.5 <= s/R <= 0.8 and 0.2 <= beta <= 0.8.
- Single-edge notched beam in three-point bending (SENB, span S = 4 W): height W, thickness
  B, notch a: K_IC = P_max S / (B W^1.5) f(a/W), with Srawley's (1976) f of ASTM E399:
  f(x) = 3 sqrt(x) [1.99 - x (1 - x)(2.15 - 3.93 x + 2.7 x^2)] / (2 (1 + 2x)(1 - x)^1.5).
- The fracture process zone from the micro-cracks up to the peak: its length ahead of the
  notch tip and its width across the ligament.
SI units: N, m, Pa sqrt(m).
"""

import math
from typing import Any, Dict, Sequence

import numpy as np

SCB_SPAN_RANGE = (0.5, 0.8)   # s/R of the ISRM fit [-]
SCB_NOTCH_RANGE = (0.2, 0.8)  # a/R of the ISRM fit [-]


RANGE_ROUND_OFF = 1e-9  # relative slack of the range checks: s/R = 0.8 computed from a
                       # measured R lands a few ulp beyond 0.8


def _check(name: str, value: float, low: float, high: float) -> None:
    if not low * (1 - RANGE_ROUND_OFF) <= value <= high * (1 + RANGE_ROUND_OFF):
        raise ValueError("%s = %.4g is outside the accepted range [%g, %g]" % (name, value, low, high))


def scb_geometry_factor(notch_over_radius: float, half_span_over_radius: float) -> float:
    """Y' of the ISRM SCB method [-]."""
    _check("SCB a/R", notch_over_radius, *SCB_NOTCH_RANGE)
    _check("SCB s/R", half_span_over_radius, *SCB_SPAN_RANGE)
    b, s = notch_over_radius, half_span_over_radius
    return -1.297 + 9.516 * s - (0.47 + 16.457 * s) * b + (1.071 + 34.401 * s) * b * b


def scb_toughness(peak_load_n: float, radius_m: float, thickness_m: float, notch_m: float,
                  half_span_m: float) -> float:
    """K_IC of an SCB test [Pa sqrt(m)]."""
    y = scb_geometry_factor(notch_m / radius_m, half_span_m / radius_m)
    return y * peak_load_n * math.sqrt(math.pi * notch_m) / (2.0 * radius_m * thickness_m)


def senb_geometry_factor(notch_over_height: float) -> float:
    """f(a/W) of a three-point bend beam with S = 4 W (ASTM E399) [-]."""
    _check("SENB a/W", notch_over_height, 0.0, 0.99)
    x = notch_over_height
    top = 3.0 * math.sqrt(x) * (1.99 - x * (1.0 - x) * (2.15 - 3.93 * x + 2.7 * x * x))
    return top / (2.0 * (1.0 + 2.0 * x) * (1.0 - x) ** 1.5)


def senb_toughness(peak_load_n: float, span_m: float, thickness_m: float, height_m: float,
                   notch_m: float) -> float:
    """K_IC of a notched beam in three-point bending with span 4 x height [Pa sqrt(m)]."""
    _check("SENB span/height", span_m / height_m, 3.99, 4.01)
    f = senb_geometry_factor(notch_m / height_m)
    return peak_load_n * span_m / (thickness_m * height_m ** 1.5) * f


def characteristic_length(toughness_pa_sqrt_m: float, tensile_strength_pa: float) -> float:
    """Irwin's characteristic length (K_IC / sigma_t)^2 [m]."""
    return (toughness_pa_sqrt_m / tensile_strength_pa) ** 2


def process_zone(positions_m: np.ndarray, tip_m: Sequence[float], direction: Sequence[float],
                 across: Sequence[float], band_m: float) -> Dict[str, float]:
    """Length and width [m] of the fracture process zone of the cracks at positions_m
    (N x 3): of the cracks ahead of the notch tip (distance along `direction` > 0) within
    band_m of the notch plane (|offset along `across`| <= band_m), the length is the 90th
    percentile of the distance ahead and the width the 5-95 % range of the offset across;
    count is their number (0: no zone, lengths 0)."""
    pos = np.asarray(positions_m, float).reshape(-1, 3) - np.asarray(tip_m, float)
    ahead = pos @ np.asarray(direction, float)
    offset = pos @ np.asarray(across, float)
    keep = (ahead > 0.0) & (np.abs(offset) <= band_m)
    if not keep.any():
        return {"length_m": 0.0, "width_m": 0.0, "count": 0}
    lo, hi = np.percentile(offset[keep], [5.0, 95.0])
    return {"length_m": float(np.percentile(ahead[keep], 90.0)), "width_m": float(hi - lo),
            "count": int(keep.sum())}


def size_effect_fit(sizes_m: Sequence[float], toughness: Sequence[float]) -> Dict[str, Any]:
    """Bazant's size effect law for geometrically similar notched specimens, fitted by least
    squares: the apparent toughness K(D) of size D follows K^2 = K_inf^2 D / (D + D0), i.e.
    1 / K^2 = 1 / K_inf^2 + (D0 / K_inf^2) / D, linear in 1 / D (Bazant and Kazemi 1990, Int J
    Fract 44:111-131).  Returns k_inf (the toughness of an infinitely large specimen, same unit
    as `toughness`), d0_m (the transitional size [m]) and rms_rel (the RMS of K_fit / K - 1);
    k_inf and d0_m are None when the intercept is not positive (K still grows as sqrt(D):
    every specimen is smaller than the process zone).  At least two distinct sizes."""
    d = np.asarray(sizes_m, float)
    k = np.asarray(toughness, float)
    if d.size != k.size or len(set(d.tolist())) < 2 or (k <= 0).any() or (d <= 0).any():
        raise ValueError("size_effect_fit: needs >= 2 distinct sizes > 0 and toughness > 0, "
                         "one per size; got sizes %s, toughness %s" % (d.tolist(), k.tolist()))
    y = 1.0 / k ** 2
    slope, intercept = np.polyfit(1.0 / d, y, 1)
    if intercept <= 1e-9 * float(np.mean(y)):  # zero up to the round-off of the fit
        return {"k_inf": None, "d0_m": None, "rms_rel": None}
    k_inf = intercept ** -0.5
    d0 = slope / intercept
    fit = k_inf * np.sqrt(d / (d + d0))
    return {"k_inf": float(k_inf), "d0_m": float(d0),
            "rms_rel": float(np.sqrt(np.mean((fit / k - 1.0) ** 2)))}
