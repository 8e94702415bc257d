"""Failure-envelope fits of lab-test strengths: Hoek-Brown and Mohr-Coulomb with a tension
cut-off (Ma & Huang, Fig. 5 and section 5; doc/model.md section 11).

A point is one test's strength as principal stresses at failure, compression positive [Pa]:
triaxial compression gives (sigma3 = confining, sigma1 = peak axial), the UCS test (0, UCS),
triaxial extension (sigma3 = axial at failure, negative in tension; sigma1 = confining),
direct tension (-UTS, 0).

- Hoek-Brown (intact rock, a = 1/2): sigma1 = sigma3 + sigma_ci sqrt(m_i sigma3 / sigma_ci + 1),
  fitted by Hoek's linear regression of (sigma1 - sigma3)^2 = sigma_ci^2 + m_i sigma_ci sigma3.
- Mohr-Coulomb with a tension cut-off: sigma1 = C0 + N sigma3 (N = (1 + sin phi)/(1 - sin phi),
  cohesion c = C0 / (2 sqrt N)) in compression, and sigma3 = -T (the cut-off) for sigma1 up to
  the corner sigma1* = C0 - N T, where the line meets the cut-off. The paper's omega, the
  ratio of the limiting confining stress where the cut-off ends to the UTS, is given twice:
  omega = sigma1*/UTS of the fit, and omega_data, from where the extension tests leave the
  cut-off.
"""

import math
from typing import Callable, Dict, List, NamedTuple, Optional, Sequence, Tuple

import numpy as np


class Point(NamedTuple):
    sigma3_pa: float
    sigma1_pa: float
    test: str = ""
    seed: int = 0


def hoek_brown_sigma1(sigma3_pa: float, sigma_ci_pa: float, m_i: float) -> float:
    """sigma1 at failure [Pa]; nan where m_i sigma3 / sigma_ci + 1 < 0 (beyond the HB tensile
    strength sigma_ci / m_i)."""
    arg = m_i * sigma3_pa / sigma_ci_pa + 1.0
    return sigma3_pa + sigma_ci_pa * math.sqrt(arg) if arg >= 0.0 else math.nan


def _linear_fit(x: Sequence[float], y: Sequence[float]):
    """Least-squares y = a + b x: (a, b, standard errors of a and b)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    design = np.column_stack([np.ones_like(x), x])
    coef, _, _, _ = np.linalg.lstsq(design, y, rcond=None)
    dof = len(x) - 2
    if dof > 0:
        resid = y - design @ coef
        cov = np.linalg.inv(design.T @ design) * float(resid @ resid) / dof
        se = np.sqrt(np.diag(cov))
    else:
        se = np.array([math.nan, math.nan])
    return float(coef[0]), float(coef[1]), float(se[0]), float(se[1])


def fit_hoek_brown(points: Sequence[Point]) -> Dict:
    """sigma_ci [Pa] and m_i [-] of the points (at least 2 distinct sigma3), with the residuals
    of sigma1 [Pa]."""
    if len({p.sigma3_pa for p in points}) < 2:
        raise ValueError("Hoek-Brown fit: needs points at 2 or more distinct sigma3, got %d"
                         % len({p.sigma3_pa for p in points}))
    a, b, _, _ = _linear_fit([p.sigma3_pa for p in points],
                             [(p.sigma1_pa - p.sigma3_pa) ** 2 for p in points])
    if not a > 0.0:
        raise ValueError("Hoek-Brown fit: the intercept sigma_ci^2 = %.4g Pa^2 is not positive; "
                         "the points do not follow a Hoek-Brown envelope" % a)
    sigma_ci = math.sqrt(a)
    m_i = b / sigma_ci
    resid = [p.sigma1_pa - hoek_brown_sigma1(p.sigma3_pa, sigma_ci, m_i) for p in points]
    return {"sigma_ci_pa": sigma_ci, "m_i": m_i, "tensile_pa": sigma_ci / m_i if m_i > 0 else None,
            "residuals_pa": resid, "rms_pa": _rms(resid), "n": len(points)}


def _rms(values: Sequence[float]) -> float:
    finite = [v for v in values if math.isfinite(v)]
    return math.sqrt(sum(v * v for v in finite) / len(finite)) if finite else math.nan


CUTOFF_TOLERANCE = 0.15  # a tension point is on the cut-off when |sigma3 + T| <= this x T [-]


def _cutoff_points(points: Sequence[Point], start_pa: float) -> List[int]:
    """Indices of the tension points within CUTOFF_TOLERANCE of the cut-off T, with T the mean
    -sigma3 of those points (iterated from start_pa until the set no longer changes)."""
    cutoff, chosen = start_pa, None
    for _ in range(len(points) + 1):
        new = [k for k, p in enumerate(points)
               if p.sigma3_pa < 0.0 and abs(p.sigma3_pa + cutoff) <= CUTOFF_TOLERANCE * cutoff]
        if new == chosen or not new:
            return new
        chosen = new
        cutoff = -sum(points[k].sigma3_pa for k in chosen) / len(chosen)
    return chosen


def cutoff_end_sigma1(points: Sequence[Point], cutoff_pa: float) -> Optional[float]:
    """The sigma1 [Pa] where the tension points leave the cut-off: along rising sigma1, where
    -sigma3 first falls below (1 - CUTOFF_TOLERANCE) T, interpolated linearly between the last
    sigma1 on the cut-off and the first one off it; None when no tension point with sigma1 > 0
    leaves it.  Points at the same sigma1 (tests of several seeds) count by their mean sigma3."""
    level = (1.0 - CUTOFF_TOLERANCE) * cutoff_pa
    last = None
    for sigma1, sigma3 in _mean_sigma3_along_sigma1(points):
        if -sigma3 >= level:
            last = (sigma1, sigma3)
            continue
        if last is None:
            return sigma1
        t = (-last[1] - level) / (-last[1] + sigma3)
        return last[0] + t * (sigma1 - last[0])
    return None


def _mean_sigma3_along_sigma1(points: Sequence[Point]) -> List[Tuple[float, float]]:
    """(sigma1, mean sigma3) of the tension and extension points, by rising sigma1 [Pa]."""
    groups: Dict[float, List[float]] = {}
    for p in points:
        if p.sigma1_pa > 0.0 and p.sigma3_pa < 0.0 or p.test == "extension":
            groups.setdefault(p.sigma1_pa, []).append(p.sigma3_pa)
    return [(s1, sum(v) / len(v)) for s1, v in sorted(groups.items())]


def _tension_estimate(points: Sequence[Point]) -> float:
    """-sigma3 of the direct-tension points (test "uts"), else the median of the tension
    points' -sigma3 [Pa]; nan without tension points."""
    uts = [-p.sigma3_pa for p in points if p.test == "uts" and p.sigma3_pa < 0.0]
    tension = sorted(-p.sigma3_pa for p in points if p.sigma3_pa < 0.0)
    if uts:
        return sum(uts) / len(uts)
    return tension[len(tension) // 2] if tension else math.nan


def fit_mohr_coulomb_cutoff(points: Sequence[Point], uts_pa: Optional[float] = None) -> Dict:
    """The Mohr-Coulomb line with its tension cut-off (module docstring).

    The line is fitted to the points in compression (sigma3 >= 0: UCS and triaxial), the
    cut-off T to the tension points within CUTOFF_TOLERANCE of it (direct tension and the
    extension tests on the cut-off); the other tension points lie between the two branches.
    The corner sigma1* is where the line meets the cut-off, omega = sigma1*/uts_pa (default T);
    omega_data = sigma1 where the tension points leave the cut-off (cutoff_end_sigma1) / UTS."""
    line = [p for p in points if p.sigma3_pa >= 0.0]
    if len({p.sigma3_pa for p in line}) < 2:
        raise ValueError("Mohr-Coulomb fit: needs 2 or more distinct sigma3 >= 0 (UCS and "
                         "triaxial compression), got %d" % len({p.sigma3_pa for p in line}))
    c0, n, _, se_n = _linear_fit([p.sigma3_pa for p in line], [p.sigma1_pa for p in line])
    on_cut = _cutoff_points(points, uts_pa or _tension_estimate(points))
    cutoff = (-sum(points[k].sigma3_pa for k in on_cut) / len(on_cut) if on_cut
              else (uts_pa or math.nan))
    return _mohr_coulomb_result(points, c0, n, se_n, cutoff, on_cut, uts_pa)


def _mohr_coulomb_result(points, c0, n, se_n, cutoff, on_cut, uts_pa):
    if not n > 1.0:
        raise ValueError("Mohr-Coulomb fit: slope N = %.4g of sigma1 on sigma3 is not above 1 "
                         "(no friction)" % n)
    sin_phi = (n - 1.0) / (n + 1.0)
    dphi_dn = 1.0 / ((n + 1.0) * math.sqrt(n))  # d phi / d N [rad]
    corner = c0 - n * cutoff if math.isfinite(cutoff) else math.nan
    uts = uts_pa if uts_pa else cutoff
    end = cutoff_end_sigma1(points, cutoff) if math.isfinite(cutoff) else None
    branch = ["cutoff" if k in on_cut else "line" if p.sigma3_pa >= 0.0 else "between"
              for k, p in enumerate(points)]
    resid = [(p.sigma3_pa + cutoff) if b == "cutoff" else p.sigma1_pa - (c0 + n * p.sigma3_pa)
             for p, b in zip(points, branch)]
    fitted = [r for r, b in zip(resid, branch) if b != "between"]
    return {"c_pa": c0 / (2.0 * math.sqrt(n)), "phi_deg": math.degrees(math.asin(sin_phi)),
            "phi_se_deg": math.degrees(dphi_dn * se_n), "ucs_line_pa": c0, "N": n,
            "cutoff_pa": cutoff, "corner_sigma1_pa": corner,
            "omega": corner / uts if math.isfinite(corner) and uts else math.nan,
            "cutoff_end_sigma1_pa": end,
            "omega_data": end / uts if end is not None and uts else math.nan,
            "on_cutoff": [b == "cutoff" for b in branch], "branch": branch,
            "residuals_pa": resid, "rms_pa": _rms(fitted), "n": len(points)}


def fit_over_seeds(points: Sequence[Point], fit: Callable[[Sequence[Point]], Dict],
                   keys: Sequence[str]) -> Dict[str, Dict]:
    """The fit per seed and, for each key, the mean and the sample standard deviation over the
    seeds (None with one seed)."""
    seeds = sorted({p.seed for p in points})
    per_seed = {s: fit([p for p in points if p.seed == s]) for s in seeds}
    out = {}
    for key in keys:
        values = [per_seed[s][key] for s in seeds]
        out[key] = {"mean": float(np.mean(values)),
                    "sd": float(np.std(values, ddof=1)) if len(values) > 1 else None,
                    "per_seed": dict(zip(seeds, values))}
    return out


def mohr_circles(points: Sequence[Point]) -> List[Dict[str, float]]:
    """Centre and radius [Pa] of each point's Mohr circle (normal stress, shear stress)."""
    return [{"centre_pa": 0.5 * (p.sigma1_pa + p.sigma3_pa),
             "radius_pa": 0.5 * (p.sigma1_pa - p.sigma3_pa)} for p in points]
