"""The study reports' text, pinned: each report function run on small synthetic results must
write exactly the text in tests/post/pinned/ (a refactoring of the reports keeps them).

The date, the commit and the machine line are fixed or masked; everything else is the
report as the study writes it.  `write_pins()` rewrites the pinned files (after a deliberate
change of a report)."""

import contextlib
import io
import json
import os
import tempfile
import time
import types
import unittest
from unittest import mock

from softbond import accuracy_cost, accuracy_report, attribution_report, reproduce
from softbond import paper, reproduce_report, table2, table3
from softbond import engine as sb

PINNED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pinned")
FIXED_TIME = time.gmtime(0)


def fixed_clock():
    """The reports' date and commit, fixed."""
    stack = contextlib.ExitStack()
    stack.enter_context(mock.patch("time.gmtime", return_value=FIXED_TIME))
    stack.enter_context(mock.patch.object(sb, "git_commit", return_value="0000000"))
    return stack


def finished(summary, steps=1000, wall=10.0, cpu=9.0):
    """A synthetic result.json of a test that stopped past its peak."""
    s = dict(summary, reached_80_post_peak=True)
    return {"stop": {"stop_reason": "post_peak", "final_step": steps}, "summary": s,
            "wall_s": wall, "cpu_s": cpu, "sample": {"porosity": 0.36, "coordination": 5.1,
                                                     "n_particles": 1900},
            "test_json": {"n_bonds": 4800}}


def reproduce_rows(study, seeds=(1, 2)):
    """pair_row rows of every grid point of a reproduce study, values smooth in chi, varpi."""
    a = reproduce_args(seeds)
    rows = []
    for chi, varpi in reproduce.grid(study, a):
        w = 50.0 if varpi == float("inf") else varpi
        for seed in seeds:
            f = 1.0 + 0.02 * (seed - 1)
            ucs = finished({"ucs_mpa": f * (20 + 8 * chi ** 0.8) * w / (w + 2),
                            "young_gpa": 9.5 + 0.1 * chi, "poisson": 0.2, "peak_strain": 0.004,
                            "eta_pct_80": min(100.0, 30.0 / w + 0.3 * chi),
                            "eta_pct_peak": 1.0, "n_tensile_80": 300, "n_shear_80": 20,
                            "bending_share_mean_peak": 0.4})
            uts = finished({"uts_mpa": f * (3 + 0.3 * chi) * (1 - 0.3 / (w + 1)),
                            "peak_strain": 0.001, "eta_pct_80": min(100.0, 10.0 / w),
                            "eta_pct_peak": 0.0, "n_tensile_80": 100, "n_shear_80": 1,
                            "bending_share_mean_peak": 0.3})
            rows.append(sb.pair_row({"chi": chi, "varpi": varpi, "seed": seed}, ucs, uts))
    return a, rows


def reproduce_args(seeds):
    return types.SimpleNamespace(scale="quick", seeds=len(seeds), material=None,
                                 varpi_subset=None, chi_subset=None)


def reproduce_text(study, out_dir):
    a, rows = reproduce_rows(study)
    pv = paper.paper_values()
    with fixed_clock():
        text = reproduce_report.report(study, a, rows, pv, out_dir, 1234.0,
                                       list(reproduce.grid(study, a)))
    sb.write_csv(os.path.join(out_dir, "results.csv"), rows, reproduce.COLUMNS)
    with open(os.path.join(out_dir, "results.csv")) as f:
        return text + "\n---- results.csv\n" + f.read()


def accuracy_jobs_and_results(run_dir):
    """Jobs (one per grid point) and results of a quick accuracy-cost grid, synthetic."""
    points = [("reference", "-"), ("noise", "seeds"), ("rate", 1), ("dtfrac", 0.9)]
    points += [("preset", n) for n in accuracy_cost.PRESET_ORDER]
    points += [("candidate", "rate %g, dt %g" % c) for c in accuracy_cost.CANDIDATES[:2]]
    points += [("berea option", n) for n in accuracy_cost.BEREA_OPTIONS]
    jobs, results = [], {}
    for k, (knob, value) in enumerate(points):
        for test in ("ucs", "uts"):
            key = "%s-%02d" % (test, k)
            p = {"knob": knob, "value": value, "gseed": 1 + k % 2, "bseed": 4711}
            jobs.append(types.SimpleNamespace(test=test, key=key, np=1, points=[p]))
            base = 40.0 if test == "ucs" else 4.0
            res = finished({"%s_mpa" % test: base * (1 + 0.01 * k), "young_gpa": 10 + 0.1 * k,
                            "poisson": 0.2, "peak_strain": 0.004 + 1e-4 * k,
                            "eta_pct_80": 1.0 + k, "n_tensile_80": 100 + k, "n_shear_80": k},
                           steps=1000 * (k + 1), cpu=100.0 / (k + 1), wall=120.0 / (k + 1))
            res["run_dir"] = run_dir
            res["test_json"]["timestep_s"] = 1e-7
            res["sample"].update(radius_mean_m=1e-3, diameter_m=0.024)
            res["load_start"], res["load_end"] = 1.0, 2.0
            results[key] = res
    return jobs, results


def accuracy_text(out_dir):
    with open(os.path.join(out_dir, "log.lammps"), "w") as f:
        f.write("softbond: critical time step 2e-07 s (...); timestep 1e-07 s = 0.5 of it\n")
    jobs, results = accuracy_jobs_and_results(out_dir)
    a = types.SimpleNamespace(mode="quick", knobs=["rate", "dtfrac"],
                              grid={"rate": ([2, 1], 2), "dtfrac": ([0.46, 0.9], 0.46)})
    with fixed_clock():
        missing = accuracy_report.write(a, jobs, results, out_dir, accuracy_report.PresetRows(
            accuracy_cost.PRESETS, accuracy_cost.PRESET_ORDER, accuracy_cost.CANDIDATES,
            tuple(accuracy_cost.BEREA_OPTIONS)))
    with open(os.path.join(out_dir, "RESULTS.md")) as f:
        text = "\n".join("Machine: (masked)" if ln.startswith("Machine: ") else ln
                         for ln in f.read().split("\n"))
    with open(os.path.join(out_dir, "results.csv")) as f:
        return "missing %d\n%s\n---- results.csv\n%s" % (missing, text, f.read())


def attribution_text(out_dir):
    rows = []
    for k, (factor, setting) in enumerate([("baseline", "Table 1, quick specimen"),
                                           ("damping", "alpha 0.3"), ("moments", "mcf 0")]):
        for seed in (1, 2):
            rows.append({"factor": factor, "setting": setting, "seed": seed,
                         "young_gpa": 10.0 + k + 0.1 * seed, "poisson": 0.2, "ucs_mpa": 40.0 + k,
                         "uts_mpa": 4.0 + 0.1 * seed, "ratio": (40.0 + k) / (4.0 + 0.1 * seed),
                         "ucs_peak_strain": 0.004, "porosity": 0.3612, "coordination": 5.1,
                         "z_bonded": 4.9, "bend_mean_ucs": 0.2 + 0.1 * k,
                         "bend_dominated_ucs": 0.1, "bend_mean_uts": None if k == 2 else 0.3})
    a = types.SimpleNamespace()
    no_notes = mock.patch.object(attribution_report, "NOTES", os.path.join(out_dir, "none"))
    with fixed_clock(), no_notes:
        return attribution_report.report(a, rows, out_dir)


def table2_text(out_dir):
    dirs = []
    for name, s in (("quick", {"ucs_mpa": 60.0, "uts_mpa": 6.5, "ratio": 9.23, "young_gpa": 12.0,
                               "poisson": 0.21}),
                    ("paper-size", {"ucs_mpa": 90.0, "uts_mpa": None, "ratio": None,
                                    "young_gpa": 17.0, "poisson": 0.3})):
        d = os.path.join(out_dir, name)
        os.makedirs(d)
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(s, f)
        dirs.append(d)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        table2.main(dirs)
    return out.getvalue()


def table3_text(out_dir):
    from collections import defaultdict
    groups = defaultdict(lambda: defaultdict(list))
    for chi in (1.0, 6.67, None):
        for seed in (1, 2):
            groups[(10.0, chi)]["ucs"].append({"ucs_mpa": 40.0 + (chi or 0) + seed,
                                               "eta_pct_80": 1.5 * seed})
            if chi != 1.0 or seed == 1:
                groups[(10.0, chi)]["uts"].append({"uts_mpa": 4.0 + 0.1 * seed, "eta_pct_80": 0.0})
    groups[(None, 2.0)]["ucs"].append({"ucs_mpa": 33.0, "eta_pct_80": None})
    with contextlib.redirect_stderr(io.StringIO()):
        rows = table3.build_rows(groups)
    path = os.path.join(out_dir, "t3.csv")
    table3.write_csv(rows, path)
    with open(path) as f:
        return table3.markdown(rows) + "\n---- csv\n" + f.read()


REPORTS = {
    "reproduce_table3.txt": lambda d: reproduce_text("table3", d),
    "reproduce_fig6.txt": lambda d: reproduce_text("fig6", d),
    "reproduce_fig11.txt": lambda d: reproduce_text("fig11", d),
    "accuracy_cost.txt": accuracy_text,
    "attribution.txt": attribution_text,
    "table2.txt": table2_text,
    "table3.txt": table3_text,
}


def write_pins():
    """Rewrite every pinned file from the current reports."""
    os.makedirs(PINNED, exist_ok=True)
    for name, make in REPORTS.items():
        with tempfile.TemporaryDirectory() as d:
            text = make(d)
        with open(os.path.join(PINNED, name), "w") as f:
            f.write(text)


class ReportsWriteThePinnedText(unittest.TestCase):
    def check(self, name):
        with tempfile.TemporaryDirectory() as d:
            text = REPORTS[name](d)
        with open(os.path.join(PINNED, name)) as f:
            self.assertEqual(text, f.read())

    def test_reproduce_table3_report_and_results(self):
        self.check("reproduce_table3.txt")

    def test_reproduce_fig6_report_and_results(self):
        self.check("reproduce_fig6.txt")

    def test_reproduce_fig11_report_and_results(self):
        self.check("reproduce_fig11.txt")

    def test_accuracy_cost_results_md_and_csv(self):
        self.check("accuracy_cost.txt")

    def test_attribution_study_md(self):
        self.check("attribution.txt")

    def test_table2_beside_two_runs(self):
        self.check("table2.txt")

    def test_table3_markdown_and_csv(self):
        self.check("table3.txt")


if __name__ == "__main__":
    unittest.main()
