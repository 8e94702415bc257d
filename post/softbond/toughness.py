"""softbond toughness: mode-I fracture toughness K_IC of the bonded-particle material.

  examples/toughness/run [--tests scb,beam] [--scale quick|tiny] [--sizes small,large]
      [--seeds N] [--jobs J]
      [--material FILE|table1 ...] [--notch A] [--out DIR]
      [--report-only | --report-from CSV [--envelope-results CSV]]

For each material (default: Table 1 and examples/calibrate/berea-quick.in), specimen size
and genesis seed: the ISRM semi-circular bend test (examples/lab/in.scb, half discs of
diameter D = 36 and 54 mm, thickness D/2) and the notched beam in three-point bending
(examples/lab/in.beam, height W = 10 and 15 mm, thickness W, length 5 W, span 4 W; --scale
tiny: one size, D = 24 mm and W = 8 mm), with a
straight notch of depth --notch x R (SCB) or x W (beam), default 0.5.  K_IC comes from the
peak load by the formula of each method (post/softbond/fracture.py; doc/fracture_toughness.md),
with the fracture process zone from the micro-cracks up to the peak.  Outputs in DIR (default
out/toughness): results.csv, REPORT.md (K_IC per material, test and size, the size effect as
the ratio of the large to the small specimen, the process zone, Irwin's length
(K_IC / UTS)^2 with the UTS of the envelope study when it is there), and cracks_*.png
(ParaView pictures of the crack path at the stop).  Resumable (post/softbond/engine.py).
"""

from softbond import repo
import argparse
import csv
import math
import os
import subprocess
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

from softbond import engine as sb
from softbond import fracture as kt

PROG = "softbond toughness"
CALIBRATED = os.path.join(sb.REPO, "examples", "calibrate", "berea-quick.in")
# Specimens [m] per scale: SCB disc diameter (thickness D/2), beam height (thickness W,
# length 5 W); tiny: the CI size, one size only; series: geometrically similar in the plane
# of loading (x1 to x8: 1 to 8 times D = 72 mm or W = 10 mm) at the one thickness
# SERIES_THICKNESS, for the size effect law (fracture.size_effect_fit).  The series' SCB starts
# at 72 mm: a 36 mm half disc 10 mm thick (600 spheres) jams under the loader (its peak at 1.5 %
# loader displacement / R, three times that of the 72 mm disc, and K_IC 5.5 MPa m^0.5).
SIZES = {"quick": {"scb": {"small": 0.036, "large": 0.054}, "beam": {"small": 0.010, "large": 0.015}},
         "tiny": {"scb": {"small": 0.024}, "beam": {"small": 0.008}},
         "series": {"scb": {"x1": 0.072, "x2": 0.144, "x4": 0.288, "x8": 0.576},
                    "beam": {"x1": 0.010, "x2": 0.020, "x4": 0.040, "x8": 0.080}}}
DEFAULT_SIZES = {"quick": "small,large", "tiny": "small", "series": "x1,x2,x4"}
SERIES_THICKNESS = 0.010  # [m]: about 4.7 mean particle diameters
TESTS = ("scb", "beam")


def parse_args(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The checked options of softbond toughness."""
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--tests", default="scb,beam", help="scb,beam (both)")
    p.add_argument("--sizes", help="small,large (both; tiny: small; series: x1,x2,x4 of "
                                   "x1,x2,x4,x8)")
    p.add_argument("--scale", default="quick", help="quick | tiny | series (quick)")
    p.add_argument("--seeds", type=int, default=1, help="genesis seeds 1..N (1)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="tests side by side")
    p.add_argument("--material", action="append", help="material snippet or table1 (repeatable)")
    p.add_argument("--notch", type=float, default=0.5, help="notch depth / R or W (0.5)")
    p.add_argument("--out", default=os.path.join(sb.REPO, "out", "toughness"),
                   help="output directory (out/toughness)")
    sb.add_report_options(p, "DIR/REPORT.md")
    p.add_argument("--envelope-results", metavar="CSV",
                   help="the envelope study's results.csv, for Irwin's length "
                        "(default: envelope/results.csv beside --out)")
    a = p.parse_args(argv)
    check_args(a)
    return a


def subset(option: str, text: str, allowed: Sequence[str]) -> List[str]:
    """The comma-separated words of an option; exit 2 unless each is allowed."""
    words = text.split(",")
    bad = [w for w in words if w not in allowed]
    if bad or not words:
        sb.fail(PROG, "%s %s: %s is not accepted; accepted: %s"
                % (option, text, bad[0] if bad else "''", ",".join(allowed)))
    return words


def check_args(a: argparse.Namespace) -> None:
    """Exit 2 on a bad option; add test_list, size_list and materials to a."""
    a.test_list = subset("--tests", a.tests, TESTS)
    if a.scale not in SIZES:
        sb.fail(PROG, "--scale %s is not accepted; accepted: %s" % (a.scale, " | ".join(SIZES)))
    allowed = tuple(SIZES[a.scale]["scb"])
    a.sizes = a.sizes or DEFAULT_SIZES[a.scale]
    a.size_list = subset("--sizes", a.sizes, allowed)
    for name in ("seeds", "jobs"):
        if getattr(a, name) < 1:
            sb.fail(PROG, "--%s %d is not accepted; accepted: an integer >= 1"
                    % (name, getattr(a, name)))
    if not 0.2 <= a.notch <= 0.8:
        sb.fail(PROG, "--notch %g is outside the accepted range [0.2, 0.8] (the SCB fit's a/R)"
                % a.notch)
    try:
        a.materials = sb.read_materials(a.material or ["table1", CALIBRATED])
    except sb.StudyError as e:
        sb.fail(PROG, str(e))


def sample_of(test: str, size_m: float, seed: int, thickness_m: Optional[float] = None
              ) -> sb.Sample:
    """The specimen of a test: an SCB disc of diameter size_m (thickness size_m / 2) or a beam
    of height size_m (thickness size_m), or both of thickness thickness_m if given."""
    if test == "scb":
        if thickness_m is None:
            return sb.Sample("quick", seed, shape="disc", diameter=size_m)
        return sb.Sample("quick", seed, shape="disc", diameter=size_m, thickness=thickness_m)
    return sb.Sample("quick", seed, shape="prism", width=5 * size_m,
                     depth=size_m if thickness_m is None else thickness_m, height=size_m)


def jobs_for(a: argparse.Namespace) -> List[sb.Job]:
    """The jobs of every seed, material, test and size."""
    jobs = []
    for seed in range(1, a.seeds + 1):
        for name, m in a.materials:
            for test in a.test_list:
                for size in a.size_list:
                    v = dict(sb.BASELINE_VARS, **m)
                    v["notchratio"] = a.notch
                    size_m = SIZES[a.scale][test][size]
                    point = {"material": name, "test": test, "size": size, "size_m": size_m,
                             "seed": seed}
                    thickness = SERIES_THICKNESS if a.scale == "series" else None
                    jobs.append(sb.Job(test, sample_of(test, size_m, seed, thickness), v,
                                       point=point, label="%s %s %s seed %d"
                                       % (name, test, size, seed)))
    return jobs


def describe(job: sb.Job, res: Dict[str, Any]) -> str:
    """The progress line of a finished test: its K_IC, or why it has none."""
    s = res.get("summary", {})
    if s.get("kic_mpa_sqrt_m") is None or not sb.reached_post_peak(res):
        return "%s: no K_IC (%s)" % (job.label, sb.failure_reason(res))
    return "%s: K_IC %.4g MPa m^0.5 (P %.4g N)" % (job.label, s["kic_mpa_sqrt_m"],
                                                   s["peak_load_n"])


COLUMNS = ["material", "test", "size", "size_m", "seed", "kic_mpa_sqrt_m", "peak_load_n",
           "notch_m", "ligament_m", "fpz_length_m", "fpz_width_m", "fpz_cracks",
           "n_tensile_80", "n_shear_80", "n_particles", "n_bonds", "stop_reason", "reason",
           "wall_s", "cpu_s"]


def row_of(job: sb.Job, res: Dict[str, Any]) -> Dict[str, Any]:
    """The results.csv row (COLUMNS) of one test."""
    s, t = res.get("summary", {}), res.get("test_json", {})
    ok = sb.reached_post_peak(res) and s.get("kic_mpa_sqrt_m") is not None
    row = dict(job.point)
    for k in ("kic_mpa_sqrt_m", "peak_load_n", "notch_m", "ligament_m", "fpz_length_m",
              "fpz_width_m", "fpz_cracks", "n_tensile_80", "n_shear_80"):
        row[k] = s.get(k) if ok else None
    row.update({"n_particles": t.get("n_particles"), "n_bonds": t.get("n_bonds"),
                "stop_reason": res.get("stop", {}).get("stop_reason"),
                "reason": sb.failure_reason(res), "wall_s": res.get("wall_s"),
                "cpu_s": res.get("cpu_s")})
    return row


def mean(values: Sequence[Optional[float]]) -> Optional[float]:
    """The mean of the values that are not None; None if there are none."""
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def envelope_uts(path: str) -> Dict[str, float]:
    """{material: mean UTS [Pa]} from an envelope study's results.csv, if there is one."""
    if not os.path.isfile(path):
        return {}
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["test"] == "uts" and r["sigma3_mpa"]]
    out = {}
    for r in rows:
        out.setdefault(r["envelope"], []).append(-float(r["sigma3_mpa"]) * 1e6)
    return {k: sum(v) / len(v) for k, v in out.items()}


def fmt(v: Optional[float], template: str = "%.4g") -> str:
    """v formatted by template; a dash for None."""
    return "–" if v is None else template % v


def table(rows: Sequence[Dict[str, Any]], uts: Dict[str, float]
          ) -> Tuple[List[str], Dict[Tuple[str, str, str], List[Dict[str, Any]]]]:
    """(Markdown table lines, rows grouped by (material, test, size))."""
    out = ["| material | test | size | K_IC (MPa m^0.5) | P_max (N) | process zone: length, width (mm), cracks | (K_IC/UTS)^2 (mm) | seeds |",
           "|---|---|---|---|---|---|---|---|"]
    groups = {}
    for r in rows:
        groups.setdefault((r["material"], r["test"], r["size"]), []).append(r)
    for (m, t, size), g in sorted(groups.items()):
        k = mean([r["kic_mpa_sqrt_m"] for r in g])
        lch = kt.characteristic_length(k * 1e6, uts[m]) * 1e3 if k and m in uts else None
        out.append("| %s | %s | %s (%g mm) | %s | %s | %s, %s, %s | %s | %d |" % (
            m, t, size, 1e3 * g[0]["size_m"], fmt(k), fmt(mean([r["peak_load_n"] for r in g])),
            fmt((mean([r["fpz_length_m"] for r in g]) or 0) * 1e3, "%.3g"),
            fmt((mean([r["fpz_width_m"] for r in g]) or 0) * 1e3, "%.3g"),
            fmt(mean([r["fpz_cracks"] for r in g]), "%.3g"), fmt(lch, "%.3g"),
            sum(1 for r in g if r["kic_mpa_sqrt_m"] is not None)))
    return out, groups


def size_effect(groups: Dict[Tuple[str, str, str], List[Dict[str, Any]]]) -> List[str]:
    """The report lines of the mean K_IC of each larger size over that of the smallest, per
    material and test, and the size effect law where there are three sizes or more."""
    out = []
    for (m, t) in sorted({(m, t) for m, t, _ in groups}):
        sized = sorted(((g[0]["size_m"], size, mean([r["kic_mpa_sqrt_m"] for r in g]))
                        for (gm, gt, size), g in groups.items() if (gm, gt) == (m, t)))
        small_m, small, k_small = sized[0]
        for size_m, size, k in sized[1:]:
            if k and k_small:
                out.append("- %s, %s: K_IC(%s) / K_IC(%s) = %.3f (sizes %g and %g mm)" % (
                    m, t, size, small, k / k_small, 1e3 * size_m, 1e3 * small_m))
        if len(sized) >= 3:
            out += size_effect_law(m, t, [r for (gm, gt, _), g in sorted(groups.items())
                                          if (gm, gt) == (m, t) for r in g])
    return out


def size_effect_law(material: str, test: str, rows: Sequence[Dict[str, Any]]) -> List[str]:
    """The report lines of Bazant's size effect law fitted to every test of a material and
    test (all seeds), and to each seed alone (K_inf as mean +- sd over the seeds)."""
    done = [r for r in rows if r["kic_mpa_sqrt_m"] is not None]
    if len({r["size_m"] for r in done}) < 3:
        return ["- %s, %s: size effect law needs K_IC at 3 sizes or more" % (material, test)]
    fit = kt.size_effect_fit([r["size_m"] for r in done], [r["kic_mpa_sqrt_m"] for r in done])
    if fit["k_inf"] is None:
        return ["- %s, %s: size effect law: no asymptote (K_IC grows as sqrt(size) or faster: "
                "every specimen is within the process zone's size)" % (material, test)]
    per_seed = []
    for seed in sorted({r["seed"] for r in done}):
        mine = [r for r in done if r["seed"] == seed]
        if len({r["size_m"] for r in mine}) >= 2:
            f = kt.size_effect_fit([r["size_m"] for r in mine],
                                   [r["kic_mpa_sqrt_m"] for r in mine])
            if f["k_inf"] is not None:
                per_seed.append(f["k_inf"])
    spread = ""
    if len(per_seed) >= 2:
        m = sum(per_seed) / len(per_seed)
        sd = math.sqrt(sum((v - m) ** 2 for v in per_seed) / (len(per_seed) - 1))
        spread = "; per seed %.3g +- %.2g (%d seeds)" % (m, sd, len(per_seed))
    return ["- %s, %s: size effect law K^2 = K_inf^2 D / (D + D0): K_inf = %.3g MPa m^0.5, "
            "D0 = %.3g mm, RMS misfit %.1f %% (%d tests)%s"
            % (material, test, fit["k_inf"], 1e3 * fit["d0_m"], 100 * fit["rms_rel"], len(done),
               spread)]


def pictured(row: Dict[str, Any]) -> bool:
    """Whether the study renders the crack path of a results.csv row's test: seed 1, stopped
    past its peak (no failure reason)."""
    return row["seed"] == 1 and row["reason"] is None


def picture_name(row: Dict[str, Any]) -> str:
    """The file name of the crack picture of a results.csv row's test."""
    return "cracks_%s_%s_%s.png" % (row["material"], row["test"], row["size"])


def pictures(a: argparse.Namespace, study: sb.Study, jobs: Sequence[sb.Job],
             results: Dict[str, Optional[Dict[str, Any]]]) -> List[str]:
    """Render the crack path of each seed-1 test; return the PNG names made."""
    made = []
    for j in jobs:
        res = results.get(j.key)
        if not res or not pictured(row_of(j, res)):
            continue
        png = os.path.join(study.dir, picture_name(row_of(j, res)))
        cmd = [os.path.join(sb.REPO, "post", "render-cracks"),
               os.path.join(study.dir, "runs", j.key), png, "--at", "stop", "--view", "front",
               "--no-outline"]  # looking along the disc axis / the beam thickness (y)
        if subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            made.append(os.path.basename(png))
    return made


def report(a: argparse.Namespace, rows: Sequence[Dict[str, Any]], uts: Dict[str, float],
           made: Sequence[str]) -> str:
    """The text of REPORT.md."""
    lines = ["# Mode-I fracture toughness", "",
             "`%s --tests %s --scale %s --sizes %s --seeds %d --notch %g`. K_IC from the peak load: SCB by "
             "the ISRM suggested method, the notched beam by ASTM E399's geometry factor "
             "(post/softbond/fracture.py). The process zone: the loading cracks up to the peak "
             "ahead of the notch tip within half the ligament of the notch plane (length: 90th "
             "percentile ahead of the tip; width: 5-95 %% range across). Irwin's length uses the "
             "UTS of the envelope study (out/envelope/results.csv) where it is there."
             % (" ".join([PROG] + sb.material_options(a.material)), a.tests, a.scale, a.sizes,
                a.seeds, a.notch), ""]
    if a.scale == "series":
        lines += ["Series: every specimen %g mm thick; SCB D = 72 mm x1 to x8, beam W = 10 mm "
                  "x1 to x8 (length 5 W, span 4 W)." % (1e3 * SERIES_THICKNESS), ""]
    body, groups = table(rows, uts)
    lines += body + ["", "## Size effect", ""] + (size_effect(groups) or ["- needs both sizes"])
    failed = [r for r in rows if r["kic_mpa_sqrt_m"] is None]
    if failed:
        lines += ["", "## Tests without K_IC", ""] + [
            "- %s %s %s seed %d: %s" % (r["material"], r["test"], r["size"], r["seed"],
                                        r["reason"]) for r in failed]
    if made:
        lines += ["", "## Crack paths (ParaView, at the stop)", ""] + ["- `%s`" % m for m in made]
    return "\n".join(lines) + "\n"


def envelope_results(a: argparse.Namespace) -> str:
    """The envelope study's results.csv that Irwin's length takes the UTS from."""
    return a.envelope_results or os.path.join(os.path.dirname(os.path.abspath(a.out)),
                                              "envelope", "results.csv")


def report_from_csv(a: argparse.Namespace) -> int:
    """REPORT.md in --out from the results.csv --report-from; the crack pictures are listed as
    the study renders them (pictures), not made: they need the run directories."""
    rows = sb.report_rows(PROG, a.report_from, COLUMNS)
    os.makedirs(a.out, exist_ok=True)
    made = [picture_name(r) for r in rows if pictured(r)]
    with open(os.path.join(a.out, "REPORT.md"), "w") as f:
        f.write(report(a, rows, envelope_uts(envelope_results(a)), made))
    print("%s: %s/REPORT.md from %s (%d tests)" % (PROG, a.out, a.report_from, len(rows)))
    return 0


def main(argv: Optional[Sequence[str]]) -> int:
    """Exit code of softbond toughness: 1 when tests are missing after a run, else 0."""
    a = parse_args(argv)
    if a.report_from:
        return report_from_csv(a)
    study = sb.open_study(PROG, "toughness", a.out, a.jobs)
    jobs = jobs_for(a)
    results = sb.results_of(study, jobs, a.report_only, describe)
    rows = [row_of(j, results[j.key]) for j in jobs if results.get(j.key)]
    sb.write_csv(os.path.join(study.dir, "results.csv"), rows, COLUMNS)
    uts = envelope_uts(envelope_results(a))
    with open(os.path.join(study.dir, "REPORT.md"), "w") as f:
        f.write(report(a, rows, uts, pictures(a, study, jobs, results)))
    missing = sum(1 for j in jobs if not results.get(j.key))
    print("%s: %s/REPORT.md, results.csv (%d tests, %d missing)"
          % (PROG, study.dir, len(rows), missing))
    return 1 if missing and not a.report_only else 0

