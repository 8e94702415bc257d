"""softbond attribution: what makes our Berea specimen softer and its
UCS/UTS lower than Ma & Huang's?  One factor at a time, from the quick baseline.

  softbond attribution [--seeds N] [--jobs J] [--out DIR] [--only FACTOR,...]
      [--scale quick|tiny|paper] [--report-only | --report-from CSV] [--list]

Every setting is a uniaxial compression and a direct tension test (Table 1
parameters, chi = 6.67, tau/sigma = 21.33) on the quick cylinder (D 24 mm, H 48 mm; --scale
tiny: D 12 mm, for tests of the driver) unless the factor changes the specimen.  For each run it reports E, nu, UCS, UTS and
their ratio, the porosity, ball-ball and bonded coordination the sample reached,
and the share of bending in the failure stretch of the broken bonds,
beta R|theta| / (delta_n + beta R|theta|) at the break (Eq. 1), in compression and
in tension.  Runs go through the shared study engine (resumable, one progress line
per finished test).  Writes DIR/attribution/results.csv and STUDY.md
(examples/genesis/STUDY.md is the committed copy).
"""

from softbond import repo
import argparse
import csv
import math
import os
import sys

from typing import List, Optional, Tuple

from softbond import engine as sb

PROG = "softbond attribution"
MEAN_DIAMETER = 0.8e-3 + 1.328e-3  # mean particle diameter of U[0.8, 1.328] mm radii [m]


def setting(factor, label, sample=None, both=None, ucs=None, uts=None, seeds=None, note=""):
    return {"factor": factor, "label": label, "sample": sample or {}, "both": both or {},
            "ucs": ucs or {}, "uts": uts or {}, "seeds": seeds, "note": note}


def size(d_over_dm):
    d = round(d_over_dm * MEAN_DIAMETER, 4)
    return {"diameter": d, "height": 2 * d}


# The grid, cheapest and most informative first.  `sample`: make-sample options
# (and diameter/height); `both`/`ucs`/`uts`: scene variables.
SETTINGS = [
    setting("baseline", "Table 1, quick specimen"),
    setting("moment factor", "beta = 0.5", both={"mcf": 0.5}),
    setting("moment factor", "beta = 0.7", both={"mcf": 0.7}),
    setting("moment factor", "beta = 0.9", both={"mcf": 0.9}),
    setting("bond gap", "gap 4e-2", both={"gap": 4e-2}),
    setting("bond gap + moment factor", "gap 4e-2, beta = 0.5", both={"gap": 4e-2, "mcf": 0.5}),
    setting("porosity", "porosity 0.36 (porosity servo)", seeds=1,
            sample={"servo": "porosity", "porosity": 0.36, "residual_limit": 1e12}),
    setting("moment factor", "beta = 0", both={"mcf": 0.0}),
    setting("moments", "moments off", both={"moments": "off"}),
    setting("friction spring", "history/objective (turns with the pair's spin)",
            both={"friction": "history/objective"}),
    setting("bond gap", "gap 1e-2", both={"gap": 1e-2}),
    setting("bond gap", "gap 1e-3", both={"gap": 1e-3}),
    setting("radius range", "U[0.8, 1.66] mm", sample={"rmax": 1.66e-3}),
    setting("locked-in stress", "sigma0 0.1 MPa", sample={"sigma0": 0.1e6}),
    setting("damping", "alpha 0.3", both={"alpha": 0.3}),
    setting("damping", "alpha 0.1", both={"alpha": 0.1}),
    setting("damping", "alpha 0.9", both={"alpha": 0.9}),
    setting("platen friction", "platen mu = 0.5", ucs={"platenfric": 1}),
    setting("grips", "grip 1 Rmax", uts={"tg": 1.328e-3}),
    setting("grips", "grip 4 Rmax", uts={"tg": 4 * 1.328e-3}),
    setting("grips", "grips held laterally", uts={"griplateral": 1}),
    setting("carving", "carved from a 6 mm wider vessel", sample={"carve": 0.006}),
    setting("size", "D/d = 19 (paper)", sample=size(19), seeds=1),
    setting("locked-in stress", "sigma0 10 MPa", sample={"sigma0": 10e6, "residual_limit": 1e12}),
    setting("size", "D/d = 25", sample=size(25), seeds=1),
]


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, default=2, help="genesis seeds 1..N (2)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="tests side by side")
    p.add_argument("--out", default=os.path.join(sb.REPO, "out"), help="output root (out)")
    p.add_argument("--only", help="comma-separated factors to run (see --list)")
    p.add_argument("--scale", default="quick", help="specimen: quick | tiny | paper (quick)")
    p.add_argument("--extra", action="append", default=[],
                   help="an extra setting FACTOR:LABEL:sample|both|ucs|uts:NAME=VALUE[,...] "
                        "(repeatable), e.g. 'genesis:friction 0.3:sample:expand_friction=0.3'")
    sb.add_report_options(p, "DIR/attribution/STUDY.md")
    p.add_argument("--list", action="store_true", help="list the factors and settings")
    a = p.parse_args(argv)
    if a.seeds < 1:
        sb.fail(PROG, "--seeds %d is not accepted; accepted: an integer >= 1" % a.seeds)
    if a.jobs < 1:
        sb.fail(PROG, "--jobs %d is not accepted; accepted: an integer >= 1" % a.jobs)
    if a.scale not in sb.SCALES:
        sb.fail(PROG, "--scale %s is not accepted; accepted: %s" % (a.scale, " | ".join(sb.SCALES)))
    a.settings = SETTINGS + [parse_extra(e) for e in a.extra]
    factors = sorted({s["factor"] for s in a.settings})
    if a.only:
        wanted = a.only.split(",")
        for w in wanted:
            if w not in factors:
                sb.fail(PROG, "--only %s: unknown factor %r; accepted: %s"
                        % (a.only, w, ", ".join(factors)))
        a.settings = [s for s in a.settings if s["factor"] in wanted or s["factor"] == "baseline"]
    return a


def parse_extra(text):
    parts = text.split(":", 3)
    if len(parts) != 4 or parts[2] not in ("sample", "both", "ucs", "uts"):
        sb.fail(PROG, "--extra %s: expected FACTOR:LABEL:sample|both|ucs|uts:NAME=VALUE[,...]"
                % text)
    values = {}
    for item in parts[3].split(","):
        if "=" not in item:
            sb.fail(PROG, "--extra %s: %r is not NAME=VALUE" % (text, item))
        k, v = item.split("=", 1)
        values[k] = float(v) if sb._is_number(v) else v
    return setting(parts[0], parts[1], **{parts[2]: values})


def jobs_for(a):
    jobs = []
    for seed in range(1, a.seeds + 1):
        for s in a.settings:
            if s["seeds"] is not None and seed > s["seeds"]:
                continue
            sample = sb.Sample(a.scale, seed, **s["sample"])
            base = dict(sb.BASELINE_VARS)
            base.update(s["both"])
            point = {"factor": s["factor"], "setting": s["label"], "seed": seed}
            for test in ("ucs", "uts"):
                v = dict(base, **s[test])
                job = sb.Job(test, sample, v, point=point,
                             label="%s: %s seed=%d" % (s["factor"], s["label"], seed))
                jobs.append(job)
    return jobs


def describe(job, res):
    s = sb.strength_mpa(res)
    e = res.get("summary", {}).get("young_gpa")
    return "%s %s=%s%s" % (job.label, job.test, "%.4g MPa" % s if s else "no peak",
                           " E=%.3g GPa" % e if (e and job.test == "ucs") else "")


# ----------------------------------------------------------------------------
# Bending fraction of the failure stretch (Eq. 1), from cracks.csv
# ----------------------------------------------------------------------------

def stretch_bending_fractions(run_dir: str, step_limit: Optional[float],
                              beta: float) -> List[float]:
    """beta R|theta| / (delta_n + beta R|theta|) of each tensile crack up to a step: the
    bending part of the failure stretch as Eq. 1 weighs it (with the scene's beta, signed
    delta_n).  Not the crack table's `bending_share` (analysis.py), which has no beta, takes
    |delta_n| and counts every crack."""
    out = []
    path = os.path.join(run_dir, "cracks.csv")
    if not os.path.isfile(path):
        return out
    with open(path) as f:
        for r in csv.DictReader(row for row in f if not row.startswith("#")):
            if step_limit is not None and float(r["step"]) > step_limit:
                continue
            if int(float(r["mode"])) != 1:
                continue
            bend = beta * float(r["radius_m"]) * abs(float(r["theta_rad"]))
            total = float(r["delta_n_m"]) + bend
            if total > 0:
                out.append(bend / total)
    return out


def fraction_stats(values: List[float]) -> Tuple[Optional[float], Optional[float], Optional[float]]:
    """(mean, median, share above 0.5) of the fractions; Nones without any."""
    if not values:
        return None, None, None
    v = sorted(values)
    mean = sum(v) / len(v)
    dominated = sum(1 for x in v if x > 0.5) / len(v)
    return mean, v[len(v) // 2], dominated


def row_for(point, ucs, uts, settings_by_label, study_dir):
    row = sb.pair_row(point, ucs, uts)
    s = settings_by_label[point["setting"]]
    beta = float(s["both"].get("mcf", 1.0))
    for test, res in (("ucs", ucs), ("uts", uts)):
        if not res or "summary" not in res:
            continue
        run_dir = os.path.join(study_dir, "runs", res["key"])
        peak = res["summary"].get("peak_step")
        m, med, dom = fraction_stats(stretch_bending_fractions(run_dir, peak, beta))
        row["bend_mean_%s" % test] = m
        row["bend_median_%s" % test] = med
        row["bend_dominated_%s" % test] = dom
    tj = (ucs or uts or {}).get("test_json", {})
    smp = (ucs or uts or {}).get("sample", {})
    if tj.get("n_bonds") and tj.get("n_particles"):
        row["z_bonded"] = 2.0 * tj["n_bonds"] / tj["n_particles"]
    row["locked_in_mpa"] = (smp.get("locked_in_stress_pa") or 0) / 1e6
    row["residual_mpa"] = (smp.get("residual_stress_pa") or 0) / 1e6 or None
    row["factor"], row["setting"] = point["factor"], point["setting"]
    return row


COLUMNS = ["factor", "setting", "seed", "young_gpa", "poisson", "ucs_mpa", "uts_mpa", "ratio",
           "ucs_peak_strain", "uts_peak_strain", "porosity", "coordination", "z_bonded",
           "n_particles", "n_bonds", "locked_in_mpa", "bend_mean_ucs", "bend_median_ucs",
           "bend_dominated_ucs", "bend_mean_uts", "bend_median_uts", "bend_dominated_uts",
           "ucs_tensile_80", "uts_tensile_80", "ucs_stop", "uts_stop", "wall_s", "cpu_s"]


def report_from_csv(a) -> int:
    """STUDY.md in --out/attribution/ from the results.csv --report-from (row_for rows)."""
    from softbond import attribution_report
    rows = sb.report_rows(PROG, a.report_from, COLUMNS)
    out_dir = os.path.join(os.path.abspath(a.out), "attribution")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "STUDY.md"), "w") as f:
        f.write(attribution_report.report(a, rows, out_dir))
    print("%s: %s/STUDY.md from %s (%d runs)" % (PROG, out_dir, a.report_from, len(rows)))
    return 0


def main(argv):
    a = parse_args(argv)
    if a.list:
        for s in a.settings:
            print("%-18s %s" % (s["factor"], s["label"]))
        return 0
    if a.report_from:
        return report_from_csv(a)
    study = sb.open_study(PROG, "attribution", os.path.join(a.out, "attribution"), a.jobs)
    jobs = jobs_for(a)
    results = sb.results_of(study, jobs, a.report_only, describe)
    by_label = {s["label"]: s for s in a.settings}
    pairs = {}
    for j in jobs:
        pairs.setdefault((j.point["setting"], j.point["seed"]), [j.point, {}])[1][j.test] = \
            results.get(j.key)
    rows = [row_for(p, r.get("ucs"), r.get("uts"), by_label, study.dir) for p, r in pairs.values()
            if r.get("ucs") or r.get("uts")]
    sb.write_csv(os.path.join(study.dir, "results.csv"), rows, COLUMNS)
    from softbond import attribution_report
    text = attribution_report.report(a, rows, study.dir)
    with open(os.path.join(study.dir, "STUDY.md"), "w") as f:
        f.write(text)
    print("%s: %s/results.csv and STUDY.md (%d of %d runs)"
          % (PROG, study.dir, len(rows), len(pairs)))
    return 0

