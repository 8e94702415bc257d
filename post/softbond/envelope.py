"""softbond envelope: the full failure envelope (Ma & Huang Fig. 5 and section 5).

  examples/envelope/run [--study envelope|series|all] [--scale tiny|quick|paper]
      [--seeds N] [--jobs J] [--material FILE ...] [--confining LIST] [--extension LIST]
      [--out DIR] [--report-only | --report-from CSV]

envelope: for each material (--material FILE or table1; default: Table 1 and
examples/calibrate/berea-quick.in),
triaxial compression (examples/lab/in.triaxial) at the confining stresses sigma3 of
--confining (MPa; default 0,5,10,20,40,60,100), confined extension (in.extension) at the
lateral stresses sigma1 of --extension (MPa; default 5,10,20,40,60,80), direct tension
(in.uts) and the Brazilian test (in.brazilian), at genesis seeds 1..N.
series: the Table 1 material with chi in {0, 6.67, 20} at varpi = 21.33 (Table 1's) and
varpi in {3.33, 10, 21.33} at chi = 6.67 (Table 1's), with fewer points per envelope (sigma3
0,10,20,40; sigma1 10,20,40,60; direct tension), for the paper's claims on how chi and varpi
shape the envelope.  The Table 1 member shares its tests with the table1 envelope.

Each envelope is fitted by Hoek-Brown and by Mohr-Coulomb with a tension cut-off
(post/softbond/envelope_fit.py), per seed and over the seeds.  Outputs in DIR (default
out/envelope): results.csv (one row per test), fits.csv (one row per envelope), REPORT.md
(fits with residuals, the paper's claims with verdicts), envelope_*.png (sigma1-sigma3 with
both fits), mohr_*.png (Mohr circles and the Mohr-Coulomb line), modes_*.png (crack-mode
shares and orientations against sigma3) and cracks_*_low|high.png (ParaView pictures of the
failure pattern at the lowest and highest confinement).  Resumable: every finished test is
kept (post/softbond/engine.py); --report-only writes the outputs from them.
"""

from softbond import repo
import argparse
import math
import os
import subprocess
import sys
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from softbond import engine as sb
from softbond import envelope_fit as env
from softbond import paper

PROG = "softbond envelope"
CALIBRATED = os.path.join(sb.REPO, "examples", "calibrate", "berea-quick.in")
CONFINING_MPA = [0, 5, 10, 20, 40, 60, 100]
EXTENSION_MPA = [5, 10, 20, 40, 60, 80]
SERIES = {"chi": [0.0, 6.67, 20.0], "varpi": [3.33, 10.0, 21.33],
          "confining": [0, 10, 20, 40], "extension": [10, 20, 40, 60]}
TABLE1_VARPI = 21.33   # tau / sigma of Table 1 (320 / 15 MPa), as the paper rounds it
MPA = 1e6

# A test's result.json (engine.Study.result): its key, test, summary, stop, point, ...
Result = Dict[str, Any]


def parse_args(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The checked options of softbond envelope."""
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--study", default="envelope", help="envelope | series | all (envelope)")
    p.add_argument("--scale", default="quick", help="tiny | quick | paper (quick)")
    p.add_argument("--seeds", type=int, default=2, help="genesis seeds 1..N (2)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="tests side by side")
    p.add_argument("--material", action="append",
                   help="material snippet, or table1 (repeatable; default: table1 and the "
                        "calibrated examples/calibrate/berea-quick.in)")
    p.add_argument("--confining", help="sigma3 of triaxial compression [MPa], comma-separated")
    p.add_argument("--extension", help="sigma1 of confined extension [MPa], comma-separated")
    p.add_argument("--out", default=os.path.join(sb.REPO, "out", "envelope"),
                   help="output directory (out/envelope)")
    sb.add_report_options(p, "DIR/REPORT.md and the fit plots")
    a = p.parse_args(argv)
    check_args(a)
    return a


def mpa_list(option: str, text: Optional[str], default: Sequence[float],
             low: float) -> List[float]:
    """The stresses [MPa] of a comma-separated option; default without it."""
    if text is None:
        return list(default)
    try:
        values = [float(w) for w in text.split(",")]
    except ValueError:
        sb.fail(PROG, "%s %s: expected comma-separated numbers [MPa]" % (option, text))
    bad = [v for v in values if not (low <= v <= 1000)]
    if bad:
        sb.fail(PROG, "%s %s: %g is outside the accepted range [%g, 1000] MPa"
                % (option, text, bad[0], low))
    return values


def check_args(a: argparse.Namespace) -> None:
    """Exit 2 on a bad option; add confining_mpa, extension_mpa and materials to a."""
    if a.study not in ("envelope", "series", "all"):
        sb.fail(PROG, "--study %s is not accepted; accepted: envelope | series | all" % a.study)
    if a.scale not in sb.SCALES:
        sb.fail(PROG, "--scale %s is not accepted; accepted: %s" % (a.scale, " | ".join(sb.SCALES)))
    for name in ("seeds", "jobs"):
        if getattr(a, name) < 1:
            sb.fail(PROG, "--%s %d is not accepted; accepted: an integer >= 1"
                    % (name, getattr(a, name)))
    a.confining_mpa = mpa_list("--confining", a.confining, CONFINING_MPA, 0.0)
    a.extension_mpa = mpa_list("--extension", a.extension, EXTENSION_MPA, 1e-3)
    try:
        a.materials = sb.read_materials(a.material or ["table1", CALIBRATED])
    except sb.StudyError as e:
        sb.fail(PROG, str(e))


# ----------------------------------------------------------------------------
# The grid
# ----------------------------------------------------------------------------

def envelopes(a: argparse.Namespace) -> List[Tuple[str, Dict[str, Any], List[float], List[float]]]:
    """(name, scene vars, confining list, extension list) of every envelope to run."""
    out = []
    if a.study in ("envelope", "all"):
        for name, m in a.materials:
            out.append((name, m, a.confining_mpa, a.extension_mpa))
    if a.study in ("series", "all"):
        for chi, varpi in series_members():
            out.append((series_name(chi, varpi), series_vars(chi, varpi), SERIES["confining"],
                        SERIES["extension"]))
    return out


def series_members() -> List[Tuple[float, float]]:
    """(chi, varpi) of the series: chi along Table 1's varpi, varpi along Table 1's chi."""
    chi0 = sb.TABLE1["chi"]
    return ([(c, TABLE1_VARPI) for c in SERIES["chi"]]
            + [(chi0, w) for w in SERIES["varpi"] if w != TABLE1_VARPI])


def series_name(chi: float, varpi: float) -> str:
    """The envelope name of a series member, e.g. chi6.67-varpi21.33."""
    return "chi%g-varpi%g" % (chi, varpi)


def series_vars(chi: float, varpi: float) -> Dict[str, float]:
    """Scene variables of a series member: only what differs from Table 1, so the Table 1
    member's tests are the table1 envelope's (same identity, run once)."""
    sigma, m = sb.TABLE1["sigma"], {}
    if chi != sb.TABLE1["chi"]:
        m["chi"] = chi
    if varpi != TABLE1_VARPI:
        m.update(tau=round(varpi * sigma, 6), tausd=round(0.1 * varpi * sigma, 6))
    return m


def max_strain(v: Dict[str, Any], test: str, stress_mpa: Optional[float] = None) -> float:
    """Hard stop well past the peak (engine.hard_stop_strain): 3 x the bond failure strain
    sigma (1 + chi)/Eb and at least 3 % (1 % in tension and extension); in triaxial
    compression also sigma3 / 2 GPa (the peak strain grows with the confinement: 2.4 % at
    100 MPa on the quick Table 1 cylinder)."""
    if test != "triaxial":
        return sb.material_hard_stop(v, 0.01)
    return max(sb.material_hard_stop(v, 0.03), (stress_mpa or 0.0) / 2000.0)


def jobs_for(a: argparse.Namespace) -> List[sb.Job]:
    """Jobs in priority order: every envelope at seed 1, then at seed 2, ..."""
    jobs = []
    for seed in range(1, a.seeds + 1):
        for name, m, conf, ext in envelopes(a):
            v = dict(sb.BASELINE_VARS, **m)
            cyl, disc = sb.Sample(a.scale, seed), sb.Sample(a.scale, seed, shape="disc")
            specs = [("triaxial", cyl, s3) for s3 in conf] + [("extension", cyl, s1) for s1 in ext]
            specs += [("uts", cyl, None)]
            if name in [n for n, _ in a.materials]:
                specs += [("brazilian", disc, None)]
            for test, sample, stress in specs:
                tv = dict(v, maxstrain=max_strain(v, test, stress))
                if stress is not None:
                    tv["confining"] = stress * MPA
                point = {"envelope": name, "seed": seed, "test": test, "stress_mpa": stress}
                label = "%s seed %d %s%s" % (name, seed, test,
                                             "" if stress is None else " %g MPa" % stress)
                jobs.append(sb.Job(test, sample, tv, point=point, label=label))
    return jobs


def describe(job: sb.Job, res: Result) -> str:
    """The progress line of a finished test: its strength, or why it has none."""
    p = point_of(res)
    if job.test == "brazilian" and sb.strength_mpa(res) is not None:
        return "%s: sigma_t %.4g MPa" % (job.label, sb.strength_mpa(res))
    if p is None:
        return "%s: no strength (%s)" % (job.label, sb.failure_reason(res))
    return "%s: sigma3 %.4g MPa, sigma1 %.4g MPa" % (job.label, p.sigma3_pa / MPA, p.sigma1_pa / MPA)


# ----------------------------------------------------------------------------
# Points and fits
# ----------------------------------------------------------------------------

def point_of(res: Result) -> Optional[env.Point]:
    """The test's strength as (sigma3, sigma1) at failure [Pa], or None."""
    if sb.strength_mpa(res) is None:
        return None
    s, t = res["summary"], res["test"]
    seed = res["point"]["seed"]
    if t == "triaxial":
        return env.Point(s["sigma3_mpa"] * MPA, s["sigma1_peak_mpa"] * MPA, t, seed)
    if t == "extension":
        return env.Point(s["sigma3_failure_mpa"] * MPA, s["sigma1_mpa"] * MPA, t, seed)
    if t == "uts":
        return env.Point(-s["uts_mpa"] * MPA, 0.0, t, seed)
    return None


def fit_envelope(points: Sequence[env.Point], uts_pa: Optional[float]
                 ) -> Dict[str, Dict[str, Any]]:
    """Both fits of one envelope's points, or the reason they cannot be made."""
    out = {}
    for name, fit in (("hb", lambda p: env.fit_hoek_brown(p)),
                      ("mc", lambda p: env.fit_mohr_coulomb_cutoff(p, uts_pa))):
        try:
            out[name] = fit(points)
        except ValueError as e:
            out[name] = {"error": str(e)}
    return out


def results_by_envelope(jobs: Sequence[sb.Job], results: Dict[str, Optional[Result]]
                        ) -> Dict[str, List[Result]]:
    """{envelope name: [result, ...]} of the finished tests."""
    out = {}
    for j in jobs:
        res = results.get(j.key)
        if res:
            res = dict(res, point=j.point)
            out.setdefault(j.point["envelope"], []).append(res)
    return out


def envelope_fits(points: Sequence[env.Point]) -> Dict[str, Any]:
    """Points, the pooled fits and the fits per seed of one envelope's points (point_of of
    its results, in the order of its tests)."""
    points = list(points)
    uts = [-p.sigma3_pa for p in points if p.test == "uts"]
    uts_pa = sum(uts) / len(uts) if uts else None
    pooled = fit_envelope(points, uts_pa)
    seeds = {}
    for s in sorted({p.seed for p in points}):
        own = [p for p in points if p.seed == s]
        own_uts = [-p.sigma3_pa for p in own if p.test == "uts"]
        seeds[s] = fit_envelope(own, own_uts[0] if own_uts else uts_pa)
    return {"points": points, "uts_pa": uts_pa, "pooled": pooled, "seeds": seeds,
            "spread": spread_over_seeds(seeds)}


SPREAD_KEYS = (("mc", "phi_deg"), ("mc", "c_pa"), ("mc", "cutoff_pa"), ("mc", "omega"),
               ("mc", "omega_data"),
               ("hb", "sigma_ci_pa"), ("hb", "m_i"))


def spread_over_seeds(seeds: Dict[int, Dict[str, Dict[str, Any]]]
                      ) -> Dict[Tuple[str, str], Tuple[float, Optional[float], int]]:
    """{(fit, key): (mean, sample sd or None, n)} over the seeds whose fit succeeded."""
    out = {}
    for fit, key in SPREAD_KEYS:
        values = [f[fit][key] for f in seeds.values()
                  if key in f.get(fit, {}) and math.isfinite(f[fit][key])]
        if values:
            mean = sum(values) / len(values)
            sd = (math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
                  if len(values) > 1 else None)
            out[(fit, key)] = (mean, sd, len(values))
    return out


# ----------------------------------------------------------------------------
# Rows
# ----------------------------------------------------------------------------

ROW_COLUMNS = ["envelope", "seed", "test", "stress_mpa", "sigma3_mpa", "sigma1_mpa", "bts_mpa",
               "eta_pct_peak", "eta_pct_80", "n_tensile_80", "n_shear_80", "stop_reason",
               "reason", "steps", "wall_s", "cpu_s"]


def test_row(res: Result) -> Dict[str, Any]:
    """The results.csv row (ROW_COLUMNS) of one test."""
    p, s = point_of(res), res.get("summary", {})
    pt = res["point"]
    return {"envelope": pt["envelope"], "seed": pt["seed"], "test": pt["test"],
            "stress_mpa": pt["stress_mpa"],
            "sigma3_mpa": p.sigma3_pa / MPA if p else None,
            "sigma1_mpa": p.sigma1_pa / MPA if p else None,
            "bts_mpa": sb.strength_mpa(res) if pt["test"] == "brazilian" else None,
            "eta_pct_peak": s.get("eta_pct_peak"), "eta_pct_80": s.get("eta_pct_80"),
            "n_tensile_80": s.get("n_tensile_80"), "n_shear_80": s.get("n_shear_80"),
            "stop_reason": res.get("stop", {}).get("stop_reason"),
            "reason": sb.failure_reason(res), "steps": res.get("stop", {}).get("final_step"),
            "wall_s": res.get("wall_s"), "cpu_s": res.get("cpu_s")}


FIT_COLUMNS = ["envelope", "n_points", "phi_deg", "phi_sd_deg", "c_mpa", "cutoff_mpa",
               "corner_sigma1_mpa", "omega", "omega_sd", "cutoff_end_sigma1_mpa", "omega_data",
               "omega_data_sd", "mc_rms_mpa", "sigma_ci_mpa", "m_i",
               "hb_rms_mpa", "uts_mpa", "seeds"]


def fit_row(name: str, f: Dict[str, Any]) -> Dict[str, Any]:
    """The fits.csv row (FIT_COLUMNS) of one envelope's envelope_fits."""
    mc, hb, sp = f["pooled"]["mc"], f["pooled"]["hb"], f["spread"]

    def get(d, key, scale=1.0):
        return d[key] / scale if key in d and d[key] is not None and math.isfinite(d[key]) else None

    return {"envelope": name, "n_points": len(f["points"]), "phi_deg": get(mc, "phi_deg"),
            "phi_sd_deg": (sp.get(("mc", "phi_deg")) or (None, None))[1],
            "c_mpa": get(mc, "c_pa", MPA), "cutoff_mpa": get(mc, "cutoff_pa", MPA),
            "corner_sigma1_mpa": get(mc, "corner_sigma1_pa", MPA), "omega": get(mc, "omega"),
            "omega_sd": (sp.get(("mc", "omega")) or (None, None))[1],
            "cutoff_end_sigma1_mpa": get(mc, "cutoff_end_sigma1_pa", MPA),
            "omega_data": get(mc, "omega_data"),
            "omega_data_sd": (sp.get(("mc", "omega_data")) or (None, None))[1],
            "mc_rms_mpa": get(mc, "rms_pa", MPA), "sigma_ci_mpa": get(hb, "sigma_ci_pa", MPA),
            "m_i": get(hb, "m_i"), "hb_rms_mpa": get(hb, "rms_pa", MPA),
            "uts_mpa": f["uts_pa"] / MPA if f["uts_pa"] else None, "seeds": len(f["seeds"])}


# ----------------------------------------------------------------------------
# The paper's claims (Ma & Huang, sections 4 and 5)
# ----------------------------------------------------------------------------

_PV = paper.paper_values()
CUTOFF_SIGMA1_MPA = paper.paper_value("envelope", "cutoff_end_sigma1_mpa", _PV)  # "sigma1 <= 60 MPa"
PHI_PAPER_DEG = (paper.paper_value("envelope", "phi_low_deg", _PV),
                 paper.paper_value("envelope", "phi_high_deg", _PV))
PHI_MARGIN_DEG = 1.0       # agreement band around the paper's range
PHI_SAME_DEG = 2.0         # "about the same"


def mc_value(fits: Dict[str, Dict[str, Any]], name: str, key: str) -> Optional[float]:
    """A finite value of envelope name's pooled Mohr-Coulomb fit, or None."""
    f = fits.get(name)
    mc = f["pooled"].get("mc", {}) if f else {}
    v = mc.get(key)
    return v if v is not None and math.isfinite(v) else None


def claim_cutoff(fits: Dict[str, Dict[str, Any]], name: str = "table1") -> Tuple[str, str]:
    """(verdict, measured) of the claim that the cut-off holds to sigma1 = 60 MPa."""
    f = fits.get(name)
    if not f or "error" in f["pooled"]["mc"]:
        return "not run", "no Mohr-Coulomb fit of %s" % name
    mc = f["pooled"]["mc"]
    end, T = mc["cutoff_end_sigma1_pa"], mc["cutoff_pa"]
    ext = sorted(p.sigma1_pa / MPA for p in f["points"] if p.test == "extension")
    if not ext:
        return "not run", "no extension test"
    if end is None:
        return ("holds" if ext[-1] >= CUTOFF_SIGMA1_MPA else "not run"), (
            "every extension test (sigma1 up to %g MPa) on the cut-off -%.3g MPa" % (ext[-1], T / MPA))
    verdict = "holds" if end >= CUTOFF_SIGMA1_MPA * MPA else "does not hold"
    return verdict, ("the extension tests leave the cut-off (-sigma3 below 0.85 T, T = %.3g MPa) "
                     "at sigma1 = %.3g MPa (omega_data = %.3g)" % (T / MPA, end / MPA,
                                                                    mc["omega_data"]))


def claim_phi(fits: Dict[str, Dict[str, Any]], name: str = "table1") -> Tuple[str, str]:
    """(verdict, measured) of the claim phi = 35-36 deg on Table 1: over the series' sigma3
    range (its Table 1 member, the range the other phi claims compare) when it ran, with the
    phi over the whole envelope beside it (the envelope curves, so phi falls with the range)."""
    member = series_name(sb.TABLE1["chi"], TABLE1_VARPI)
    main = member if mc_value(fits, member, "phi_deg") is not None else name
    phi = mc_value(fits, main, "phi_deg")
    if phi is None:
        return "not run", "no Mohr-Coulomb fit of %s" % name
    lo, hi = PHI_PAPER_DEG
    ok = lo - PHI_MARGIN_DEG <= phi <= hi + PHI_MARGIN_DEG
    text = "phi = %.1f deg (paper %g-%g deg, band +-%g deg)" % (phi, lo, hi, PHI_MARGIN_DEG)
    whole = mc_value(fits, name, "phi_deg")
    if main != name and whole is not None:
        text = ("phi = %.1f deg over sigma3 %g-%g MPa (paper %g-%g deg, band +-%g deg); "
                "%.1f deg over the %s envelope's sigma3 up to %g MPa"
                % (phi, SERIES["confining"][0], SERIES["confining"][-1], lo, hi,
                   PHI_MARGIN_DEG, whole, name, max_confining_mpa(fits[name])))
    return ("agrees" if ok else "differs"), text


def max_confining_mpa(fit: Dict[str, Any]) -> float:
    """The highest sigma3 of an envelope's triaxial points [MPa]."""
    return max((p.sigma3_pa / MPA for p in fit["points"] if p.test == "triaxial"), default=0.0)


def claim_phi_chi0(fits: Dict[str, Dict[str, Any]]) -> Tuple[str, str]:
    """(verdict, measured) of the claim that phi at chi = 0 is about that at 6.67."""
    a, b = mc_value(fits, "chi0-varpi21.33", "phi_deg"), mc_value(fits, "chi6.67-varpi21.33", "phi_deg")
    if a is None or b is None:
        return "not run", "needs the series envelopes chi 0 and 6.67 at varpi 21.33"
    return ("agrees" if abs(a - b) <= PHI_SAME_DEG else "differs"), (
        "phi = %.1f deg at chi 0 and %.1f deg at chi 6.67 (same within %g deg)" % (a, b, PHI_SAME_DEG))


def claim_increasing(fits: Dict[str, Dict[str, Any]], names: Sequence[str], key: str,
                     what: str) -> Tuple[str, str]:
    """(verdict, measured) of the claim that key rises along the envelopes names."""
    values = [mc_value(fits, n, key) for n in names]
    if any(v is None for v in values):
        return "not run", "needs the series envelopes %s" % ", ".join(names)
    rising = all(x < y for x, y in zip(values, values[1:]))
    return ("agrees" if rising else "differs"), "%s = %s along %s (± the sd over seeds)" % (
        key, ", ".join(with_seed_sd(v, fits[n], key) for v, n in zip(values, names)), what)


def with_seed_sd(value: float, fit: Dict[str, Any], key: str) -> str:
    """A pooled Mohr-Coulomb value with the standard deviation of its per-seed values."""
    sd = (fit["spread"].get(("mc", key)) or (None, None))[1]
    return "%.3g" % value + (" ± %.2g" % sd if sd is not None else "")


def claims(fits: Dict[str, Dict[str, Any]]) -> List[Tuple[str, Tuple[str, str]]]:
    """(claim, (verdict, measured)) of each of the paper's claims."""
    chi_names = ["chi%g-varpi21.33" % c for c in SERIES["chi"]]
    out = [("The tension cut-off holds for sigma1 <= 60 MPa (Table 1)", claim_cutoff(fits)),
           ("phi is about 35-36 deg at chi = 6.67 with varpi >> 20 (Table 1, varpi 21.33)",
            claim_phi(fits)),
           ("phi is about the same at chi = 0", claim_phi_chi0(fits)),
           ("chi raises omega (varpi 21.33)",
            claim_increasing(fits, chi_names, "omega_data", "chi = 0, 6.67, 20"))]
    names = [series_name(sb.TABLE1["chi"], w) for w in SERIES["varpi"]]
    for key in ("phi_deg", "omega_data"):
        out.append(("more shear bond failure (lower varpi) lowers %s (chi 6.67)" % key,
                    claim_increasing(fits, names, key, "varpi = 3.33, 10, 21.33")))
    return out


# ----------------------------------------------------------------------------
# Figures
# ----------------------------------------------------------------------------

def plot_envelope(name: str, f: Dict[str, Any], path: str) -> str:
    """Write the sigma1-sigma3 plot with both fits; return its path."""
    from softbond import plots as spl
    fig, ax = spl.plt.subplots(figsize=(6.4, 4.8))
    for seed in sorted({p.seed for p in f["points"]}):
        pts = [p for p in f["points"] if p.seed == seed]
        ax.plot([p.sigma3_pa / MPA for p in pts], [p.sigma1_pa / MPA for p in pts], "o",
                mfc="none", label="seed %d" % seed)
    s3 = [p.sigma3_pa for p in f["points"]]
    grid = [min(s3) + k * (max(s3) - min(s3)) / 200 for k in range(201)]
    hb, mc = f["pooled"]["hb"], f["pooled"]["mc"]
    if "error" not in hb:
        ax.plot([x / MPA for x in grid],
                [env.hoek_brown_sigma1(x, hb["sigma_ci_pa"], hb["m_i"]) / MPA for x in grid], "-",
                color="tab:red", label="Hoek-Brown: sigma_ci %.4g MPa, m_i %.3g"
                % (hb["sigma_ci_pa"] / MPA, hb["m_i"]))
    if "error" not in mc:
        T, corner = mc["cutoff_pa"], mc["corner_sigma1_pa"]
        xs = [-T] + [x for x in grid if x > -T]
        ax.plot([x / MPA for x in xs], [(mc["ucs_line_pa"] + mc["N"] * x) / MPA for x in xs],
                "--", color="black", label="Mohr-Coulomb: phi %.1f deg, c %.3g MPa"
                % (mc["phi_deg"], mc["c_pa"] / MPA))
        ax.plot([-T / MPA, -T / MPA], [0.0, corner / MPA], ":", color="black",
                label="tension cut-off %.3g MPa, omega %.3g" % (T / MPA, mc["omega"]))
    ax.set_xlabel("sigma3 at failure (MPa, compression positive)")
    ax.set_ylabel("sigma1 at failure (MPa)")
    ax.set_title("Failure envelope: %s" % name)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return spl.save(fig, path)


def plot_mohr(name: str, f: Dict[str, Any], path: str) -> str:
    """Write the Mohr circles and the Mohr-Coulomb line; return the path."""
    from softbond import plots as spl
    mc = f["pooled"]["mc"]
    fig, ax = spl.plt.subplots(figsize=(6.4, 4.0))
    theta = [math.pi * k / 100 for k in range(101)]
    right = 0.0
    seeds = sorted({p.seed for p in f["points"]})
    for k, seed in enumerate(seeds):  # every seed's circles: the line is fitted to all of them
        circles = env.mohr_circles([p for p in f["points"] if p.seed == seed])
        for i, c in enumerate(circles):
            ax.plot([(c["centre_pa"] + c["radius_pa"] * math.cos(t)) / MPA for t in theta],
                    [c["radius_pa"] * math.sin(t) / MPA for t in theta], ("-", ":")[k % 2],
                    color=spl.plt.cm.tab10(k % 10), lw=0.8,
                    label="seed %d" % seed if i == 0 else None)
            right = max(right, c["centre_pa"] + c["radius_pa"])
    if "error" not in mc:
        tan = math.tan(math.radians(mc["phi_deg"]))
        xs = [-mc["cutoff_pa"], right]
        ax.plot([x / MPA for x in xs], [(mc["c_pa"] + x * tan) / MPA for x in xs], "--",
                color="black", label="tau = c + sigma tan phi: c %.3g MPa, phi %.1f deg"
                % (mc["c_pa"] / MPA, mc["phi_deg"]))
    ax.legend(fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlabel("normal stress (MPa)")
    ax.set_ylabel("shear stress (MPa)")
    ax.set_title("Mohr circles at failure (%d seeds): %s" % (len(seeds), name))
    return spl.save(fig, path)


def plot_modes(name: str, results: Sequence[Result], run_dir_of: Callable[[Result], str],
               path: str) -> str:
    """Write the crack-mode shares and dips against confinement; return the path."""
    from softbond import analysis as sp
    from softbond import plots as spl
    rows = sorted((r for r in results if r["point"]["test"] in ("triaxial", "extension")
                   and r.get("summary")), key=lambda r: (r["point"]["test"], r["point"]["stress_mpa"]))
    fig = spl.plt.figure(figsize=(9.6, 4.2))
    ax = fig.add_subplot(1, 2, 1)
    for test, marker in (("triaxial", "o"), ("extension", "s")):
        pts = [(r["point"]["stress_mpa"], r["summary"].get("eta_pct_80")) for r in rows
               if r["point"]["test"] == test and r["summary"].get("eta_pct_80") is not None]
        ax.plot([x for x, _ in pts], [y for _, y in pts], marker, mfc="none",
                label="%s (x: %s)" % (test, "sigma3" if test == "triaxial" else "sigma1"))
    ax.set_xlabel("confining stress (MPa)")
    ax.set_ylabel("shear cracks at 80 % post-peak, eta (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    polar = fig.add_subplot(1, 2, 2, projection="polar")
    groups = []
    colours = spl.plt.cm.viridis
    tri = [r for r in rows if r["point"]["test"] == "triaxial" and r["point"]["seed"] == 1
           and sb.strength_mpa(r) is not None]
    for k, r in enumerate(tri):
        cracks = sp.cracks_up_to(sp.read_cracks(run_dir_of(r)), r["summary"]["step_80"])
        groups.append((sp.orientation_deg(cracks), colours(k / max(1, len(tri) - 1)),
                       "sigma3 %g MPa" % r["point"]["stress_mpa"]))
    if groups:
        spl.rose(polar, groups, normalise=True, title="crack-normal dip, triaxial (seed 1)")
        polar.legend(fontsize=6, loc="upper left", bbox_to_anchor=(0.75, 1.0))
    fig.suptitle("Crack modes and orientations: %s" % name)
    return spl.save(fig, path)


def picture_tests(name: str, rows: Sequence[Dict[str, Any]]) -> List[Tuple[str, int]]:
    """(tag, index into rows) of the tests pictured for envelope name, from results.csv rows:
    the seed-1 triaxial tests with a strength at the lowest (low) and highest (high) sigma3."""
    tri = sorted((k for k, r in enumerate(rows) if r["envelope"] == name
                  and r["test"] == "triaxial" and r["seed"] == 1 and r["sigma1_mpa"] is not None),
                 key=lambda k: rows[k]["stress_mpa"])
    return [("low", tri[0]), ("high", tri[-1])] if len(tri) >= 2 else []


def picture_name(name: str, tag: str) -> str:
    """The file name of the crack picture of envelope name at tag (low | high)."""
    return "cracks_%s_%s.png" % (name, tag)


def render_pictures(name: str, results: Sequence[Result], run_dir_of: Callable[[Result], str],
                    out_dir: str) -> List[Tuple[str, float, str]]:
    """ParaView pictures of the cracks at 80 % post-peak, lowest and highest sigma3 (seed 1)."""
    made = []
    for tag, k in picture_tests(name, [test_row(r) for r in results]):
        png = os.path.join(out_dir, picture_name(name, tag))
        cmd = [os.path.join(sb.REPO, "post", "render-cracks"), run_dir_of(results[k]), png,
               "--at", "80"]
        if subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            made.append((tag, results[k]["point"]["stress_mpa"], picture_name(name, tag)))
    return made


def pictures_of_rows(names: Sequence[str], rows: Sequence[Dict[str, Any]]
                     ) -> Dict[str, List[Tuple[str, float, str]]]:
    """The pictures render_pictures makes for these results.csv rows, as the report lists
    them (not made here: they need the run directories)."""
    return {name: [(tag, rows[k]["stress_mpa"], picture_name(name, tag))
                   for tag, k in picture_tests(name, rows)] for name in names}


# ----------------------------------------------------------------------------
# Report
# ----------------------------------------------------------------------------

def fmt(v: Optional[float], digits: int = 4) -> str:
    """v with digits significant digits; a dash for None."""
    return "–" if v is None else ("%.*g" % (digits, v))


def fits_table(fit_rows: Sequence[Dict[str, Any]]) -> List[str]:
    """The Markdown table of the fits.csv rows."""
    out = ["| envelope | points | φ (deg) | c (MPa) | cut-off T (MPa) | corner σ1* (MPa) | ω = σ1*/UTS | "
           "cut-off ends at σ1 (MPa) | ω from the data | MC rms (MPa) | σci (MPa) | m_i | "
           "HB rms (MPa) | UTS (MPa) | seeds |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in fit_rows:
        phi = fmt(r["phi_deg"], 3) + ("" if r["phi_sd_deg"] is None else " ± %.2g" % r["phi_sd_deg"])
        om = fmt(r["omega"], 3) + ("" if r["omega_sd"] is None else " ± %.2g" % r["omega_sd"])
        omd = fmt(r["omega_data"], 3) + ("" if r["omega_data_sd"] is None else
                                         " ± %.2g" % r["omega_data_sd"])
        out.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %d |" % (
            r["envelope"], r["n_points"], phi, fmt(r["c_mpa"]), fmt(r["cutoff_mpa"]),
            fmt(r["corner_sigma1_mpa"]), om, fmt(r["cutoff_end_sigma1_mpa"]), omd,
            fmt(r["mc_rms_mpa"], 3), fmt(r["sigma_ci_mpa"]),
            fmt(r["m_i"], 3), fmt(r["hb_rms_mpa"], 3), fmt(r["uts_mpa"]), r["seeds"]))
    return out


def residual_lines(name: str, f: Dict[str, Any]) -> List[str]:
    """The report lines of both fits' residuals of one envelope."""
    out = []
    for fit, label in (("hb", "Hoek-Brown (sigma1)"), ("mc", "Mohr-Coulomb with cut-off")):
        d = f["pooled"][fit]
        if "error" in d:
            out.append("- %s, %s: not fitted: %s" % (name, label, d["error"]))
            continue
        cells = ["%s %+.3g" % ("σ3 %.3g" % (p.sigma3_pa / MPA), r / MPA)
                 for p, r in zip(f["points"], d["residuals_pa"])]
        out.append("- %s, %s residuals (MPa): %s" % (name, label, "; ".join(cells)))
    return out


def given_options(a: argparse.Namespace) -> List[str]:
    """The command-line words of the options given beyond the defaults (the materials, as
    paths relative to the repository, and the stress lists), for the report's command."""
    words = sb.material_options(a.material)
    for name in ("confining", "extension"):
        if getattr(a, name):
            words += ["--" + name, getattr(a, name)]
    return words


def report(a: argparse.Namespace, fit_rows: Sequence[Dict[str, Any]],
           fits: Dict[str, Dict[str, Any]], verdicts: Sequence[Tuple[str, Tuple[str, str]]],
           pictures: Dict[str, List[Tuple[str, float, str]]],
           rows: Sequence[Dict[str, Any]]) -> str:
    """The text of REPORT.md."""
    bts = [r for r in rows if r["test"] == "brazilian" and r["bts_mpa"] is not None]
    lines = ["# Failure envelope", "",
             "`%s` (scale %s, seeds 1..%d, %d tests finished, %d without a strength). Fits: "
             "`post/softbond/envelope_fit.py` (Hoek-Brown by Hoek's regression; Mohr-Coulomb with "
             "a tension cut-off, ω = σ1*/UTS where the cut-off meets the line); ± is the "
             "standard deviation of the per-seed fits." % (
                 " ".join([PROG, "--study", a.study, "--scale", a.scale, "--seeds", str(a.seeds)]
                          + given_options(a)),
                 a.scale, a.seeds, len(rows), sum(1 for r in rows if r["reason"])), ""]
    lines += fits_table(fit_rows) + [""]
    lines += ["## The paper's claims", "", "| claim | verdict | measured |", "|---|---|---|"]
    lines += ["| %s | **%s** | %s |" % (c, v, t) for c, (v, t) in verdicts] + [""]
    if bts:
        lines += ["## Brazilian test", ""] + ["- %s seed %d: σt = %.4g MPa" % (
            r["envelope"], r["seed"], r["bts_mpa"]) for r in bts] + [""]
    lines += ["## Residuals", ""]
    for name, f in fits.items():
        lines += residual_lines(name, f)
    lines += ["", "## Figures", ""]
    for name in fits:
        lines += ["- `envelope_%s.png`, `mohr_%s.png`, `modes_%s.png`" % (name, name, name)]
    for name, made in pictures.items():
        for tag, s3, png in made:
            lines.append("- `%s`: cracks at 80 %% post-peak, %s, σ3 = %g MPa" % (png, name, s3))
    failed = [r for r in rows if r["reason"]]
    if failed:
        lines += ["", "## Tests without a strength", ""] + [
            "- %s seed %d %s %s: %s" % (r["envelope"], r["seed"], r["test"],
                                        fmt(r["stress_mpa"]), r["reason"]) for r in failed]
    return "\n".join(lines) + "\n"


def write_outputs(a: argparse.Namespace, study: sb.Study, jobs: Sequence[sb.Job],
                  results: Dict[str, Optional[Result]]) -> List[Dict[str, Any]]:
    """Write results.csv, fits.csv, the figures and REPORT.md; return the rows."""
    by_env = results_by_envelope(jobs, results)
    run_dir_of = lambda r: os.path.join(study.dir, "runs", r["key"])  # noqa: E731
    rows = [test_row(r) for name in by_env for r in by_env[name]]
    sb.write_csv(os.path.join(study.dir, "results.csv"), rows, ROW_COLUMNS)
    fits = {name: envelope_fits(p for p in map(point_of, res) if p is not None)
            for name, res in by_env.items()}
    fit_rows = [fit_row(n, f) for n, f in fits.items()]
    sb.write_csv(os.path.join(study.dir, "fits.csv"), fit_rows, FIT_COLUMNS)
    pictures = {}
    for name, f in fits.items():
        plot_fits(name, f, study.dir)
        plot_modes(name, by_env[name], run_dir_of, os.path.join(study.dir, "modes_%s.png" % name))
        pictures[name] = render_pictures(name, by_env[name], run_dir_of, study.dir)
    write_report(study.dir, report(a, fit_rows, fits, claims(fits), pictures, rows))
    return rows


def plot_fits(name: str, f: Dict[str, Any], out_dir: str) -> None:
    """The sigma1-sigma3 and Mohr plots of one envelope with two points or more."""
    if len(f["points"]) >= 2:
        plot_envelope(name, f, os.path.join(out_dir, "envelope_%s.png" % name))
        plot_mohr(name, f, os.path.join(out_dir, "mohr_%s.png" % name))


def write_report(out_dir: str, text: str) -> None:
    """REPORT.md in out_dir, atomically."""
    tmp = os.path.join(out_dir, "REPORT.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(out_dir, "REPORT.md"))


TESTS_WITH_POINTS = ("triaxial", "extension", "uts")


def points_of_rows(rows: Sequence[Dict[str, Any]]) -> Dict[str, List[env.Point]]:
    """{envelope: [point_of of each test, in row order]} from results.csv rows (test_row):
    every envelope of the rows, with or without points."""
    out = {}
    for r in rows:
        pts = out.setdefault(r["envelope"], [])
        if r["test"] in TESTS_WITH_POINTS and r["sigma1_mpa"] is not None:
            pts.append(env.Point(r["sigma3_mpa"] * MPA, r["sigma1_mpa"] * MPA, r["test"],
                                 r["seed"]))
    return out


def report_from_csv(a: argparse.Namespace, path: str, out_dir: str) -> List[Dict[str, Any]]:
    """REPORT.md and the fit plots in out_dir from a results.csv (test_row rows), without the
    run directories: the envelopes are fitted again from the rows' points, the crack pictures
    are listed as the study renders them (render_pictures) and the crack-mode plots, which
    need the cracks, are not made.  fits.csv is not rewritten: the rows hold 6 significant
    digits, so a fit of them matches the study's to about 5."""
    rows = sb.report_rows(PROG, path, ROW_COLUMNS)
    fits = {name: envelope_fits(points) for name, points in points_of_rows(rows).items()}
    fit_rows = [fit_row(n, f) for n, f in fits.items()]
    os.makedirs(out_dir, exist_ok=True)
    for name, f in fits.items():
        plot_fits(name, f, out_dir)
    write_report(out_dir, report(a, fit_rows, fits, claims(fits),
                                 pictures_of_rows(list(fits), rows), rows))
    return rows


def main(argv: Optional[Sequence[str]]) -> int:
    """Exit code of softbond envelope: 1 when tests are missing after a run, else 0."""
    a = parse_args(argv)
    if a.report_from:
        rows = report_from_csv(a, a.report_from, os.path.abspath(a.out))
        print("%s: %s/REPORT.md from %s (%d tests)" % (PROG, os.path.abspath(a.out),
                                                       a.report_from, len(rows)))
        return 0
    study = sb.open_study(PROG, "envelope", a.out, a.jobs)
    jobs = jobs_for(a)
    results = sb.results_of(study, jobs, a.report_only, describe)
    rows = write_outputs(a, study, jobs, results)
    missing = sum(1 for j in jobs if not results.get(j.key))
    print("%s: %s/REPORT.md, results.csv, fits.csv (%d tests, %d missing)"
          % (PROG, study.dir, len(rows), missing))
    return 1 if missing and not a.report_only else 0

