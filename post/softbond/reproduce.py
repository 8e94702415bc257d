"""softbond reproduce: Ma & Huang's parameter studies (Table 3, Figs. 6-7, 10, 11-13).

  examples/reproduce/run --study table3|fig6|fig11|all [--scale quick|paper|tiny]
      [--seeds N] [--jobs J] [--out DIR] [--material FILE] [--chi LIST] [--varpi LIST]
      [--report-only | --report-from CSV]

Every point is a uniaxial compression and a direct tension test (examples/lab/in.ucs,
in.uts) on a sample made once per genesis seed and scale.  The runs go through the
shared study engine (post/softbond/engine.py): resumable (a finished test is
never run again; a killed study continues where it stopped), one progress line per
finished test.  Outputs under DIR/<study>/: results.csv, REPORT.md and PNG plots that
overlay the paper's values (examples/reproduce/paper_values.csv) on ours.
See examples/reproduce/README.md.
"""

import argparse
import math
import os

from typing import Any, Dict, Tuple

from softbond import engine as sb
from softbond import paper, reproduce_report

PROG = "softbond reproduce"
INF = float("inf")  # varpi -> infinity: shearFailure off
GRIDS = {
    "table3": {"varpi": [10.0],
               "chi": [0.001, 1, 4, 6.67, 10, 11.76, 15, 20, 25, 50, 100]},
    "fig6": {"varpi": [21.33, 10, 6.67, 3.33, 2, 1, 0.33], "chi": [0, 2, 6.67]},
    "fig11": {"varpi": [3.33, 10, 20, INF], "chi": [0, 1, 2, 5, 10, 20, 50, 100]},
}
STUDIES = ("table3", "fig6", "fig11")


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--study", required=True, help="table3 | fig6 | fig11 | all")
    p.add_argument("--scale", default="quick", help="quick | paper | tiny (quick)")
    p.add_argument("--seeds", type=int, default=2, help="genesis seeds 1..N (2)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                   help="tests run side by side (nproc)")
    p.add_argument("--out", default=os.path.join(sb.REPO, "out", "reproduce"),
                   help="output directory (out/reproduce)")
    p.add_argument("--material", help="material snippet (default: Table 1)")
    p.add_argument("--chi", help="comma-separated subset of the study's chi values")
    p.add_argument("--varpi", help="comma-separated subset of the study's varpi values "
                   "(inf = shearFailure off)")
    sb.add_report_options(p, "DIR/STUDY/REPORT.md and its plots")
    a = p.parse_args(argv)
    check_args(a)
    return a


def parse_list(option, text, allowed):
    values = []
    for word in text.split(","):
        try:
            v = float(word)
        except ValueError:
            sb.fail(PROG, "%s %s: %r is not a number" % (option, text, word))
        if not any(same(v, x) for x in allowed):
            sb.fail(PROG, "%s %s: %s is not in the study's grid %s"
                    % (option, text, word, ", ".join(fmt(x) for x in allowed)))
        values.append(v)
    return values


def check_args(a):
    if a.study not in STUDIES + ("all",):
        sb.fail(PROG, "--study %s is not accepted; accepted: %s | all"
                % (a.study, " | ".join(STUDIES)))
    if a.report_from and a.study == "all":
        sb.fail(PROG, "--study all is not accepted with --report-from (one study's "
                "results.csv); accepted: %s" % " | ".join(STUDIES))
    if a.scale not in sb.SCALES:
        sb.fail(PROG, "--scale %s is not accepted; accepted: %s" % (a.scale, " | ".join(sb.SCALES)))
    if a.seeds < 1:
        sb.fail(PROG, "--seeds %d is not accepted; accepted: an integer >= 1" % a.seeds)
    if a.jobs < 1:
        sb.fail(PROG, "--jobs %d is not accepted; accepted: an integer >= 1" % a.jobs)
    try:
        a.material_vars = sb.read_material(a.material) if a.material else {}
    except sb.StudyError as e:
        sb.fail(PROG, str(e))
    studies = STUDIES if a.study == "all" else (a.study,)
    all_chi = sorted({c for s in studies for c in GRIDS[s]["chi"]})
    all_varpi = sorted({w for s in studies for w in GRIDS[s]["varpi"]})
    a.chi_subset = parse_list("--chi", a.chi, all_chi) if a.chi else None
    a.varpi_subset = parse_list("--varpi", a.varpi, all_varpi) if a.varpi else None
    a.studies = studies


def same(a, b):
    return a == b or (math.isfinite(a) and math.isfinite(b) and abs(a - b) <= 1e-9 * max(1, abs(b)))


def fmt(v):
    return "inf" if v == INF else "%g" % v


# ----------------------------------------------------------------------------
# The grid
# ----------------------------------------------------------------------------

def grid(study, a):
    g = GRIDS[study]
    for varpi in g["varpi"]:
        if a.varpi_subset and not any(same(varpi, v) for v in a.varpi_subset):
            continue
        for chi in g["chi"]:
            if a.chi_subset and not any(same(chi, c) for c in a.chi_subset):
                continue
            yield chi, varpi


def scene_vars(chi, varpi, a):
    v = dict(sb.BASELINE_VARS)
    v.update(a.material_vars)
    sigma = float(v.get("sigma", sb.TABLE1["sigma"]))
    v["chi"] = chi
    if varpi == INF:
        v["shearfail"] = "off"
    else:
        v["tau"] = round(varpi * sigma, 6)
        v["tausd"] = round(0.1 * varpi * sigma, 6)
    return v


def max_strains(v: Dict[str, Any]) -> Tuple[float, float]:
    """Hard stops well past the peak for every chi (engine.hard_stop_strain): 3x the bond
    failure strain sigma (1 + chi)/Eb (a chain of bonds each at delta_c) and at least the
    scenes' own defaults (3 % in compression, 1 % in tension)."""
    return sb.material_hard_stop(v, 0.03), sb.material_hard_stop(v, 0.01)


def jobs_for(a):
    """Jobs in priority order: table3 at every seed, then the other studies at
    seed 1, then at seed 2, ... (a study cut short has every point at seed 1)."""
    jobs, seen = [], set()
    order = [(s, seed) for s in a.studies if s == "table3" for seed in range(1, a.seeds + 1)]
    order += [(s, seed) for seed in range(1, a.seeds + 1) for s in a.studies if s != "table3"]
    for study, seed in order:
        for chi, varpi in grid(study, a):
            for job in point_jobs(a, chi, varpi, seed):
                if job.key not in seen:
                    seen.add(job.key)
                    jobs.append(job)
    return jobs


def point_jobs(a, chi, varpi, seed):
    """The UCS and the direct tension test of one grid point."""
    v = scene_vars(chi, varpi, a)
    ms_c, ms_t = max_strains(v)
    point = {"chi": chi, "varpi": varpi, "seed": seed}
    for test, ms in (("ucs", ms_c), ("uts", ms_t)):
        job = sb.Job(test, sb.Sample(a.scale, seed), dict(v, maxstrain=ms), point=point,
                     label="chi=%s varpi=%s seed=%d" % (fmt(chi), fmt(varpi), seed))
        job.studies = [s for s in a.studies if (chi, varpi) in set(grid(s, a))]
        yield job


def describe(job, res):
    s = sb.strength_mpa(res)
    value = "%.4g MPa" % s if s is not None else \
        "no peak (%s)" % res.get("stop", {}).get("stop_reason", "?")
    eta = res.get("summary", {}).get("eta_pct_80")
    return "%s %s %s=%s eta80=%s%%" % ("/".join(job.studies), job.label, job.test, value,
                                      "%.3g" % eta if eta is not None else "-")


# ----------------------------------------------------------------------------
# Reports
# ----------------------------------------------------------------------------

COLUMNS = ["chi", "varpi", "seed", "ucs_mpa", "uts_mpa", "ratio", "young_gpa", "poisson",
           "ucs_peak_strain", "uts_peak_strain", "eta_sc_peak_pct", "eta_sc_80_pct",
           "eta_st_peak_pct", "eta_st_80_pct", "ucs_tensile_80", "ucs_shear_80",
           "uts_tensile_80", "uts_shear_80", "bending_share_ucs", "bending_share_uts",
           "ucs_steps", "uts_steps", "ucs_stop", "uts_stop", "wall_s", "cpu_s", "porosity",
           "coordination", "n_particles", "n_bonds"]


def rows_for(study, a, results_by_key, jobs):
    by_point = {}
    for j in jobs:
        if study in j.studies:
            by_point.setdefault((j.point["chi"], j.point["varpi"], j.point["seed"]), {})[
                j.test] = results_by_key.get(j.key)
    rows = []
    for (chi, varpi, seed), res in sorted(by_point.items()):
        if res.get("ucs") is None and res.get("uts") is None:
            continue
        rows.append(sb.pair_row({"chi": chi, "varpi": varpi, "seed": seed},
                                res.get("ucs"), res.get("uts")))
    return rows


def write_report(study, a, rows, pv, out_dir, wall_total):
    text = reproduce_report.report(study, a, rows, pv, out_dir, wall_total, list(grid(study, a)))
    tmp = os.path.join(out_dir, "REPORT.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(out_dir, "REPORT.md"))


def report_from_csv(a) -> int:
    """REPORT.md and the plots of the one study --study in --out/STUDY/ from the results.csv
    --report-from (rows_for rows); the Fig. 10 rose plots, which need the cracks, are listed
    as the study makes them (reproduce_report.rose_plots), not made."""
    rows = sb.report_rows(PROG, a.report_from, COLUMNS)
    out_dir = os.path.join(os.path.abspath(a.out), a.study)
    os.makedirs(out_dir, exist_ok=True)
    write_report(a.study, a, rows, paper.paper_values(), out_dir,
                 sum(r["wall_s"] or 0.0 for r in rows))
    print("%s: %s/REPORT.md from %s (%d points)" % (PROG, out_dir, a.report_from, len(rows)))
    return 0


def main(argv):
    a = parse_args(argv)
    if a.report_from:
        return report_from_csv(a)
    study = sb.open_study(PROG, "reproduce", a.out, a.jobs)
    jobs = jobs_for(a)
    results = sb.results_of(study, jobs, a.report_only, describe)
    pv = paper.paper_values()
    failed = 0
    for s in a.studies:
        out_dir = os.path.join(study.dir, s)
        os.makedirs(out_dir, exist_ok=True)
        rows = rows_for(s, a, results, jobs)
        sb.write_csv(os.path.join(out_dir, "results.csv"), rows, COLUMNS)
        wall = sum(r["wall_s"] for r in rows)
        write_report(s, a, rows, pv, out_dir, wall)
        missing = sum(1 for j in jobs if s in j.studies and not results.get(j.key))
        failed += missing
        print("%s: %s/results.csv, REPORT.md (%d points, %d tests missing or failed)"
              % (PROG, out_dir, len(rows), missing))
    return 1 if failed and not a.report_only else 0

