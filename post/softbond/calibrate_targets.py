"""Optional targets of `softbond calibrate`: the mode-I toughness K_IC and the Mohr-Coulomb
friction angle phi (doc: examples/calibrate/README.md, "Toughness and friction angle").

  --kic K [Pa m^0.5] [--kic-test scb|beam] [--kic-size M]
      adds a notched test (examples/lab/in.scb or in.beam, notch 0.5 R or 0.5 W, as the
      toughness study) to every run and the particle size to the fitted parameters.  At a
      fixed UTS, LEFM gives K_IC ~ sigma_t sqrt(l) with l ~ the grain size, so K_IC moves with
      the radius factor f (rmin = f 0.8 mm, rmax = f 1.328 mm, the make-sample defaults; every
      specimen of the run is made again when f changes).  Measured on the small SCB, K_IC
      falls as the particles grow (d ln K_IC / d ln f = -2.1 between f = 0.8 and 1, the prior;
      LEFM's +0.5 needs ligaments of many grains) and is not monotone: f = 1.25 jams (9.4).
  --phi DEG [--phi-by varpi|mu] [--phi-confining LIST]
      adds triaxial tests (examples/lab/in.triaxial) at the confining stresses of LIST [MPa;
      0 is the UCS test itself; default 0,10,20, tiny scale 0,5,10] to every run and one
      parameter to the fitted ones: the shear-to-normal bond strength ratio varpi =
      tau_c / sigma_c (--phi-by varpi, the default, --varpi its start value: a lower varpi
      lets bonds fail in shear and lowers phi) or the point-contact friction coefficient mu
      (--phi-by mu; it raises phi on the tiny cylinder, the cohesion on the quick one).  phi
      is the slope of the Mohr-Coulomb line through the UCS and triaxial peaks
      (envelope_fit.py).

The priors below are measured sensitivities (the README gives the runs); Broyden's update
corrects them after every run, as for the four base parameters.
"""

import argparse
import math
from typing import Callable, Dict, List, Optional, Tuple

from softbond import engine as sb

# The notched specimens' sizes [m] of the toughness study (post/softbond/toughness.py SIZES),
# its small size the default of --kic-size: SCB disc diameter, beam height.
KIC_SIZES = {"quick": {"scb": 0.036, "beam": 0.010}, "tiny": {"scb": 0.024, "beam": 0.008}}

KIC_TESTS = ("scb", "beam")
RADIUS_DEFAULT_M = (0.8e-3, 1.328e-3)   # make-sample's rmin, rmax [m]
# The radius factor's accepted range: 0.5 makes 8x the particles (the quick cylinder's 2,597
# become about 21,000, every run 8x dearer); 1.5 leaves the tiny beam (W = 8 mm) just the
# 4 largest particles across that make-sample requires (4 x 1.5 x 1.328 mm = 7.97 mm).
RADIUS_BOUNDS = (0.5, 1.5)
VARPI_BOUNDS = (1.0, 100.0)
FRICTION_BOUNDS = (0.1, 2.0)             # point-contact friction coefficient mu [-]
KIC_RANGE = (1e4, 1e8)                   # [Pa m^0.5]
PHI_RANGE = (0.0, 90.0)                  # [deg], both open
CONFINING_RANGE_MPA = (0.0, 200.0)
DEFAULT_CONFINING_MPA = {"tiny": "0,5,10", "quick": "0,10,20", "paper": "0,10,20"}
# A prediction this far beyond a bound (in the factor) stops the calibration at once (for the
# radius: made at the first run, or once the other targets are met at the current radius);
# nearer ones are tried at the bound first.
BEYOND_BOUND = 1.25
# The radius factor changes by at most this factor per run: K_IC of one notched specimen
# scatters by 10 - 20 % between packings, so a secant from two runs can ask for any size.
MAX_RADIUS_STEP = 1.2

# (parameter, the quantity it governs, its diagonal prior, bounds), as calibrate.PARAMS.
# Only the parameters in a run's parameter set take part (start_params adds the --phi-by one).
PARAMS = (("radius", "kic", -2.1, RADIUS_BOUNDS),
          ("friction", "phi", 0.15, FRICTION_BOUNDS),
          ("varpi", "phi", 0.17, VARPI_BOUNDS))
PHI_BY = {"varpi": "varpi", "mu": "friction"}
# Prior Jacobian entries d ln(quantity) / d ln(parameter) (calibrate.PRIOR).  K_IC and the
# UTS in the radius factor: measured on the quick specimens (SCB D = 36 mm, Table 1, seed 1;
# README): f 0.8 -> 1 lowers K_IC from 1.484 to 0.928 MPa m^0.5 (-2.1, not LEFM's +0.5: the
# ligament is 2 - 4 particle diameters long) and the UTS from 8.658 to 7.739 MPa (-0.50).
# K_IC is proportional to the bond strength (as every strength) and rises with chi as the
# UTS does.  phi over sigma3 = 0, 10, 20 MPa on the quick cylinder (Table 1, README): varpi
# 21.33 -> 5 lowers it from 38.8 to 30.4 deg (0.17); mu 0.5 -> 1 leaves it at 38.6 deg (the
# cohesion rises) - the mu prior 0.15 is the tiny cylinder's (34.6 -> 38.3 deg over 0-10 MPa).
PRIOR = {("kic", "radius"): -2.1, ("uts", "radius"): -0.5, ("kic", "sigma"): 1.0,
         ("kic", "chi"): 0.3,
         ("phi", "friction"): 0.15, ("phi", "varpi"): 0.17}


def add_options(p: argparse.ArgumentParser) -> None:
    """The options of the added targets, in their own group of --help."""
    g = p.add_argument_group(
        "toughness and friction-angle targets",
        "--kic moves the particle radius factor f (LEFM: K_IC ~ UTS sqrt(grain size); "
        "measured on the small SCB: d ln K_IC / d ln f = -2.1 between f = 0.8 and 1, the "
        "prior, finer particles tougher; f in [%g, %g]); --phi moves varpi = tau_c/sigma_c "
        "(--phi-by varpi, the default: a lower varpi, more shear bond failure, a lower phi; "
        "prior d ln phi / d ln varpi = 0.17 measured on the quick cylinder; varpi in [%g, %g]) "
        "or the contact friction mu (--phi-by mu: prior 0.15 from the tiny cylinder; on the "
        "quick one mu raises the cohesion and leaves phi; mu in [%g, %g])."
        % (RADIUS_BOUNDS + VARPI_BOUNDS + FRICTION_BOUNDS))
    g.add_argument("--kic", type=float, help="target mode-I toughness K_IC [Pa m^0.5]")
    g.add_argument("--kic-test", default="scb", help="scb | beam: the notched test (scb)")
    g.add_argument("--kic-size", type=float,
                   help="SCB disc diameter or beam height [m] (the toughness study's small "
                        "size: 0.036 / 0.010; tiny scale 0.024 / 0.008)")
    g.add_argument("--phi", type=float, help="target Mohr-Coulomb friction angle [deg]")
    g.add_argument("--phi-by", default="varpi",
                   help="varpi | mu: the parameter fitted to phi (varpi; --varpi or the "
                        "--start file's mu is its start value)")
    g.add_argument("--phi-confining",
                   help="confining stresses of the phi fit [MPa], 0 = the UCS test (0,10,20; "
                        "tiny scale 0,5,10: the tiny cylinder loses particles at 20 MPa)")


def check(prog: str, a: argparse.Namespace) -> None:
    """Validates the new options and adds their targets (K_IC in MPa m^0.5, phi in deg)."""
    if a.kic_test not in KIC_TESTS:
        sb.fail(prog, "--kic-test %s is not accepted; accepted: %s" % (a.kic_test, " | ".join(KIC_TESTS)))
    if a.kic is not None:
        if not KIC_RANGE[0] <= a.kic <= KIC_RANGE[1]:
            sb.fail(prog, "--kic %g is outside the accepted range [%g, %g] Pa m^0.5" % ((a.kic,) + KIC_RANGE))
        a.targets["kic"] = a.kic / 1e6
    if a.phi is not None:
        if not PHI_RANGE[0] < a.phi < PHI_RANGE[1]:
            sb.fail(prog, "--phi %g is outside the accepted range (0, 90) deg" % a.phi)
        a.targets["phi"] = a.phi
        if a.phi_by not in PHI_BY:
            sb.fail(prog, "--phi-by %s is not accepted; accepted: varpi | mu" % a.phi_by)
        if a.phi_by == "varpi" and not VARPI_BOUNDS[0] <= a.varpi <= VARPI_BOUNDS[1]:
            sb.fail(prog, "--varpi %g (the start of the --phi fit) is outside the accepted "
                    "range [%g, %g]" % ((a.varpi,) + VARPI_BOUNDS))
    a.phi_confining = a.phi_confining or DEFAULT_CONFINING_MPA.get(a.scale, "0,10,20")
    a.confining_mpa = confining_list(prog, a.phi_confining)
    default = KIC_SIZES["tiny" if a.scale == "tiny" else "quick"][a.kic_test]
    a.kic_size = a.kic_size if a.kic_size is not None else default
    smallest = 4.0 * RADIUS_DEFAULT_M[1] * RADIUS_BOUNDS[1]
    if not smallest <= a.kic_size <= 0.5:
        sb.fail(prog, "--kic-size %g is outside the accepted range [%.4g, 0.5] m (4 of the "
                "largest particles at the radius factor %g)" % (a.kic_size, smallest, RADIUS_BOUNDS[1]))


def confining_list(prog: str, text: str) -> List[float]:
    """The confining stresses above 0 of --phi-confining [MPa], sorted (0 is the UCS test)."""
    try:
        values = [float(w) for w in text.split(",")]
    except ValueError:
        sb.fail(prog, "--phi-confining %s: expected comma-separated numbers [MPa]" % text)
    bad = [v for v in values if not CONFINING_RANGE_MPA[0] <= v <= CONFINING_RANGE_MPA[1]]
    if bad:
        sb.fail(prog, "--phi-confining %s: %g is outside the accepted range [%g, %g] MPa"
                % ((text, bad[0]) + CONFINING_RANGE_MPA))
    if not [v for v in values if v > 0.0]:
        sb.fail(prog, "--phi-confining %s: needs a confining stress above 0 MPa (0 is the "
                "UCS test; the line needs a second point)" % text)
    return sorted(set(v for v in values if v > 0.0))


def quantities(a: argparse.Namespace) -> List[str]:
    """The added targets, in report order."""
    return [q for q in ("kic", "phi") if q in a.targets]


def start_params(a: argparse.Namespace, p: Dict[str, float]) -> Dict[str, float]:
    """The base start parameters with the added ones (only for targets given)."""
    p = dict(p)
    if "kic" in a.targets:
        p["radius"] = 1.0
    if "phi" in a.targets and a.phi_by == "varpi":
        p["varpi"] = a.varpi
    elif "phi" in a.targets:
        p["friction"] = float(a.passed.pop("mu", sb.TABLE1["mu"]))   # fitted, not passed
    return p


def scene_vars(p: Dict[str, float]) -> Dict[str, float]:
    """Scene variables set by the added parameters: mu by the friction one; with the radius
    factor every test stops past its peak only after a bond broke (mincracks 1): the quick
    cylinder refined to f = 0.8 (5,067 spheres) otherwise stops on a false peak of 0.22 MPa
    at 0.006 % strain, before any bond broke."""
    out = {"mu": p["friction"]} if "friction" in p else {}
    if "radius" in p:
        out["mincracks"] = 1
    return out


def radius_options(p: Dict[str, float]) -> Dict[str, float]:
    """make-sample options of the radius factor: none at 1 (the default samples)."""
    f = p.get("radius", 1.0)
    if f == 1.0:
        return {}
    return {"rmin": float("%.4g" % (f * RADIUS_DEFAULT_M[0])),
            "rmax": float("%.4g" % (f * RADIUS_DEFAULT_M[1]))}


def cylinder(a: argparse.Namespace, p: Dict[str, float]) -> sb.Sample:
    """The UCS/UTS/triaxial cylinder of the scale, at the radius factor of p."""
    return sb.Sample(a.scale, a.seed, **radius_options(p))


def notched_sample(a: argparse.Namespace, p: Dict[str, float]) -> sb.Sample:
    """The SCB half disc (diameter --kic-size) or the beam (height --kic-size, 5 x long),
    as in the toughness study."""
    size = a.kic_size
    if a.kic_test == "scb":
        return sb.Sample("quick", a.seed, shape="disc", diameter=size, **radius_options(p))
    return sb.Sample("quick", a.seed, shape="prism", width=5 * size, depth=size, height=size,
                     **radius_options(p))


def jobs(a: argparse.Namespace, p: Dict[str, float], v: Dict, cyl: sb.Sample) -> List[sb.Job]:
    """The added tests of one run (none without --kic and --phi)."""
    from softbond.envelope import max_strain
    out = []
    if "kic" in a.targets:
        out.append(sb.Job(a.kic_test, notched_sample(a, p), dict(v, notchratio=0.5),
                          label=a.kic_test))
    if "phi" in a.targets:
        for s3 in a.confining_mpa:
            tv = dict(v, confining=s3 * 1e6, maxstrain=max_strain(v, "triaxial", s3))
            out.append(sb.Job("triaxial", cyl, tv, label="triaxial %g MPa" % s3))
    return out


def measure(a: argparse.Namespace, extra: List[sb.Job], res: Dict, measured: Dict) -> None:
    """Adds K_IC [MPa m^0.5], the notched specimen's particle count, phi [deg] and the added
    tests' times to a run's measurements."""
    for j in extra:
        measured["wall_s"] += res[j.key].get("wall_s", 0.0)
        measured["cpu_s"] += res[j.key].get("cpu_s", 0.0)
    notched = [j for j in extra if j.test in KIC_TESTS]
    if notched:
        r = res[notched[0].key]
        ok = sb.reached_post_peak(r)
        measured["kic"] = r.get("summary", {}).get("kic_mpa_sqrt_m") if ok else None
        measured["kic_particles"] = r.get("test_json", {}).get("n_particles")
    if "phi" in a.targets:
        measured["phi"] = friction_angle(measured.get("ucs"), measured.get("uts"),
                                         [res[j.key] for j in extra if j.test == "triaxial"])


def friction_angle(ucs_mpa: Optional[float], uts_mpa: Optional[float],
                   triaxial: List[Dict]) -> Optional[float]:
    """phi [deg] of the Mohr-Coulomb line through the UCS and the triaxial peaks, or None
    when a test has no peak or the slope gives no friction."""
    from softbond import envelope_fit as env   # numpy: only for a --phi calibration
    if ucs_mpa is None or any(sb.strength_mpa(r) is None for r in triaxial):
        return None
    points = [env.Point(0.0, ucs_mpa * 1e6, "ucs")]
    points += [env.Point(r["summary"]["sigma3_mpa"] * 1e6, r["summary"]["sigma1_peak_mpa"] * 1e6,
                         "triaxial") for r in triaxial]
    if uts_mpa:
        points.append(env.Point(-uts_mpa * 1e6, 0.0, "uts"))
    try:
        return env.fit_mohr_coulomb_cutoff(points, uts_mpa * 1e6 if uts_mpa else None)["phi_deg"]
    except ValueError:
        return None


# ----------------------------------------------------------------------------
# Reachability
# ----------------------------------------------------------------------------

def predicted_params(a: argparse.Namespace, history: List[Dict]) -> Dict[str, float]:
    """The parameters the full (unclipped, unbounded) Newton step of the last run asks for."""
    from softbond import calibrate as cal
    act = cal.active(a, history)
    last = history[-1]
    rhs = [cal.response(q, a.targets[q]) - cal.response(q, last["measured"][q]) for _, q, _ in act]
    try:
        steps = cal.solve(cal.jacobian(act, history), rhs)
    except ZeroDivisionError:
        return {}
    return {n: last["params"][n] * math.exp(s) for (n, _, _), s in zip(act, steps)}


def radius_segment(history: List[Dict]) -> List[Dict]:
    """The last runs at the last run's radius factor (all runs without one)."""
    f = history[-1]["params"].get("radius")
    k = len(history)
    while k > 0 and history[k - 1]["params"].get("radius") == f:
        k -= 1
    return history[k:]


def base_met(a: argparse.Namespace, run: Dict) -> bool:
    """Every target but K_IC within --tol in the run."""
    return all(v is not None and abs(v) <= a.tol for q, v in run["error"].items() if q != "kic")


def kic_slope(a: argparse.Namespace, history: List[Dict]) -> float:
    """d ln K_IC / d ln f at the other targets: the secant of the last two runs at different
    radii that met them, else the priors' (K ~ sigma f^-2.1 and UTS ~ sigma f^-0.5, so at a
    fixed UTS K ~ f^-1.6)."""
    met = [h for h in history if base_met(a, h) and h["measured"].get("kic")]
    for h in reversed(met[:-1]):
        if h["params"]["radius"] != met[-1]["params"]["radius"]:
            return (math.log(met[-1]["measured"]["kic"] / h["measured"]["kic"]) /
                    math.log(met[-1]["params"]["radius"] / h["params"]["radius"]))
    return PRIOR[("kic", "radius")] - PRIOR[("uts", "radius")] * PRIOR[("kic", "sigma")]


def radius_needed(a: argparse.Namespace, history: List[Dict]) -> float:
    """The radius factor that meets the K_IC target along kic_slope."""
    last = history[-1]
    slope = kic_slope(a, history)
    step = math.log(a.targets["kic"] / last["measured"]["kic"]) / slope if slope else math.inf
    return last["params"]["radius"] * math.exp(max(-50.0, min(50.0, step)))


def next_params(a: argparse.Namespace, history: List[Dict],
                base_next: Callable[[argparse.Namespace, List[Dict]], Dict[str, float]]
                ) -> Dict[str, float]:
    """The next run's parameters: calibrate.next_params (base_next) unchanged without --kic.

    With --kic every radius factor makes new packings, whose E, nu and strengths scatter by
    5 - 10 % (README), so Broyden learns only from the runs at one radius (radius_segment)
    and the K_IC target is not in its system: the radius stays until the other targets are
    met, then moves to radius_needed (by at most MAX_RADIUS_STEP) with sigma_c scaled by
    f^0.5 to keep the UTS (the prior d ln UTS / d ln f = -0.5)."""
    last = history[-1]
    if "radius" not in last["params"]:
        return base_next(a, history)
    held = argparse.Namespace(**vars(a))
    held.targets = {q: t for q, t in a.targets.items() if q != "kic"}
    if not base_met(a, last) or last["measured"].get("kic") is None:
        return base_next(held, radius_segment(history))
    p = limit_steps(last["params"], dict(last["params"], radius=radius_needed(a, history)))
    ratio = p["radius"] / last["params"]["radius"]
    p["sigma"] = float("%.4g" % (p["sigma"] * ratio ** (-PRIOR[("uts", "radius")])))
    return p


def limit_steps(last: Dict[str, float], p: Dict[str, float]) -> Dict[str, float]:
    """p with the radius factor's change from the last run limited to MAX_RADIUS_STEP."""
    if "radius" not in p:
        return p
    p = dict(p)
    lo, hi = last["radius"] / MAX_RADIUS_STEP, last["radius"] * MAX_RADIUS_STEP
    p["radius"] = float("%.4g" % min(hi, max(lo, p["radius"])))
    return p


def out_of_reach(value: float, bounds: Tuple[float, float], at_bound: bool) -> bool:
    """Far beyond a bound, or beyond it with the parameter already there."""
    lo, hi = bounds
    if value < lo / BEYOND_BOUND or value > hi * BEYOND_BOUND:
        return True
    return at_bound and not lo <= value <= hi


def unreachable(a: argparse.Namespace, history: List[Dict]) -> Optional[str]:
    """A message naming an added target the model cannot reach, or None."""
    last = history[-1]
    if not any(q in a.targets and last["measured"].get(q) is not None for q in ("kic", "phi")):
        return None
    held = argparse.Namespace(**vars(a))
    held.targets = {q: t for q, t in a.targets.items() if q != "kic"}
    predicted = predicted_params(held, radius_segment(history))
    if "radius" in last["params"] and last["measured"].get("kic") and (
            len(history) == 1 or base_met(a, last)):
        predicted["radius"] = radius_needed(a, history)
    for name, q, _, bounds in PARAMS:
        if name not in predicted or abs(last["error"].get(q) or 0.0) <= a.tol:
            continue
        at_bound = last["params"][name] in bounds
        if out_of_reach(predicted[name], bounds, at_bound):
            seen = [h["measured"][q] for h in history if h["measured"].get(q) is not None]
            return (kic_message if q == "kic" else phi_message)(a, history, predicted[name], seen)
    return None


def kic_message(a: argparse.Namespace, history: List[Dict], factor: float,
                seen: List[float]) -> str:
    """Why the K_IC target is out of reach: the radius and particle count it needs."""
    last = history[-1]
    f_now = last["params"]["radius"]
    n_now = last["measured"].get("kic_particles")
    opts = radius_options({"radius": factor})
    count = ("the %s specimen would take about %s particles (%s at the factor %g)"
             % (a.kic_test, "{:,}".format(int(round(n_now * (f_now / factor) ** 3))),
                "{:,}".format(n_now), f_now)) if n_now else "particle count not measured"
    return ("target kic = %g MPa m^0.5 cannot be reached: at the UTS and UCS targets it needs "
            "particles %.3g x the default radius (rmin %.3g mm, rmax %.3g mm), outside the "
            "accepted radius factor [%g, %g]; %s; measured K_IC ranges %.4g - %.4g MPa m^0.5 "
            "over the runs so far (radius factor %g - %g)"
            % (a.targets["kic"], factor, 1e3 * opts.get("rmin", RADIUS_DEFAULT_M[0]),
               1e3 * opts.get("rmax", RADIUS_DEFAULT_M[1]), RADIUS_BOUNDS[0], RADIUS_BOUNDS[1],
               count, min(seen), max(seen), min(h["params"]["radius"] for h in history),
               max(h["params"]["radius"] for h in history)))


def phi_message(a: argparse.Namespace, history: List[Dict], value: float,
                seen: List[float]) -> str:
    """Why the phi target is out of reach: the mu or varpi it needs."""
    name = PHI_BY[a.phi_by]
    lo, hi = [bounds for n, _, _, bounds in PARAMS if n == name][0]
    what = "mu" if name == "friction" else "varpi = tau_c/sigma_c"
    return ("target phi = %g deg cannot be reached: it needs %s = %.3g, outside the accepted "
            "[%g, %g]; measured phi ranges %.4g - %.4g deg over the runs so far (%s %g - %g)"
            % (a.targets["phi"], what, value, lo, hi, min(seen), max(seen), a.phi_by,
               min(h["params"][name] for h in history), max(h["params"][name] for h in history)))


# ----------------------------------------------------------------------------
# Outputs
# ----------------------------------------------------------------------------

def progress_text(p: Dict[str, float]) -> str:
    """The added parameters for the progress line ('' without them)."""
    out = ""
    if "radius" in p:
        out += " radius x%.4g" % p["radius"]
    if "varpi" in p:
        out += " varpi=%.4g" % p["varpi"]
    if "friction" in p:
        out += " mu=%.4g" % p["friction"]
    return out


def param_headers(a: argparse.Namespace) -> List[str]:
    """REPORT.md column heads of the added parameters."""
    return (["radius factor f"] if "kic" in a.targets else []) + (
        [{"mu": "μ", "varpi": "ϖ = τ̄c/σ̄c"}[a.phi_by]] if "phi" in a.targets else [])


def param_cells(a: argparse.Namespace, p: Dict[str, float]) -> List[str]:
    """REPORT.md cells of the added parameters of one run."""
    return (["%.4g" % p["radius"]] if "kic" in a.targets else []) + (
        ["%.4g" % p[PHI_BY[a.phi_by]]] if "phi" in a.targets else [])


def specimen_text(a: argparse.Namespace) -> str:
    """The notched specimen in words."""
    if a.kic_test == "scb":
        return "SCB half disc D = %g mm, B = D/2, notch 0.5 R" % (1e3 * a.kic_size)
    return "beam W = B = %g mm, S = 4 W, notch 0.5 W" % (1e3 * a.kic_size)


def report_lines(a: argparse.Namespace, best: Dict) -> List[str]:
    """The REPORT.md paragraph of the added targets (none without them)."""
    out = []
    if "kic" in a.targets:
        opts = radius_options(best["params"])
        out.append("K_IC (MPa m^0.5) from the %s (examples/lab/in.%s), fitted with the particle "
                   "radius factor f (prior d ln K_IC / d ln f = %g): the best run's specimens "
                   "are made with rmin %.4g mm, rmax %.4g mm; the notched specimen has %s "
                   "particles." % (specimen_text(a), a.kic_test, PRIOR[("kic", "radius")],
                                   1e3 * opts.get("rmin", RADIUS_DEFAULT_M[0]),
                                   1e3 * opts.get("rmax", RADIUS_DEFAULT_M[1]),
                                   best["measured"].get("kic_particles", "–")))
    if "phi" in a.targets:
        name = PHI_BY[a.phi_by]
        kept = ("ϖ = %g is kept" % a.varpi if name == "friction" else
                "μ = %s is kept" % a.passed.get("mu", sb.TABLE1["mu"]))
        out.append("φ (deg): the Mohr-Coulomb line through the UCS and the triaxial peaks at "
                   "σ3 = %s MPa, fitted with %s (prior d ln φ / d ln %s = %g); %s."
                   % (", ".join("%g" % s for s in a.confining_mpa),
                      {"friction": "μ", "varpi": "ϖ = τ̄c/σ̄c"}[name], a.phi_by,
                      PRIOR[("phi", name)], kept))
    return [""] + out if out else []


def material_lines(a: argparse.Namespace, p: Dict[str, float]) -> List[str]:
    """Comment lines of material.in for the radius factor (none at the default radii)."""
    if "kic" not in a.targets:
        return []
    opts = radius_options(p)
    if not opts:
        return ["# genesis: the default radii (rmin 0.8 mm, rmax 1.328 mm)"]
    return ["# genesis: make the samples with --rmin %r --rmax %r (radius factor %g): K_IC "
            "was calibrated at this particle size" % (opts["rmin"], opts["rmax"], p["radius"])]


def doc_fields(a: argparse.Namespace) -> Dict:
    """calibration.json fields of the added targets (none without them)."""
    out = {}
    if "kic" in a.targets:
        out.update(kic_test=a.kic_test, kic_size_m=a.kic_size, radius_default_m=RADIUS_DEFAULT_M,
                   radius_bounds=RADIUS_BOUNDS)
    if "phi" in a.targets:
        out.update(phi_confining_mpa=a.confining_mpa, phi_by=a.phi_by,
                   phi_bounds=[b for n, _, _, b in PARAMS if n == PHI_BY[a.phi_by]][0])
    return out
