"""End-to-end test of post/analyze-run on a synthetic run directory."""

import csv
import json
import math
import os
import subprocess
import tempfile
import unittest

import synthetic_runs as syn

ANALYZE = os.path.join(syn.POST, "analyze-run")   # the wrapper of `softbond analyze`
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PLOTS = ("stress_strain.png", "cracks_vs_strain.png", "crack_orientation.png")

# Angles of the CRACK_EVENTS normals. The first seven cracks are up to the
# 80 % point: tensile at 0, 10, 90, 30 deg and shear at 45, 60, 89.9 deg.
ANGLES = [0.0, 10.0, 45.0, 90.0, 30.0, 60.0, 89.9, 5.0, 5.0]
EXPECTED_TENSILE_BINS = [1, 1, 0, 1, 0, 0, 0, 0, 1]
EXPECTED_SHEAR_BINS = [0, 0, 0, 0, 1, 0, 1, 0, 1]

# Relative tolerance: summary values come from interpolation and least
# squares on exactly piecewise-linear data, written to JSON with repr(), so
# only float64 rounding (~1e-15) separates them from the closed form.
REL = 1e-9


def run_analyze(run_dir):
    return subprocess.run([ANALYZE, run_dir], capture_output=True, text=True,
                          check=True)


def read_summary(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as handle:
        return json.load(handle)


class AnalyzeRunTest(unittest.TestCase):
    def assertClose(self, actual, expected):
        self.assertTrue(math.isclose(actual, expected, rel_tol=REL),
                        f"{actual!r} != {expected!r}")

    def test_summary_json_has_expected_numbers(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_analyze(syn.write_run(tmp, angles_deg=ANGLES))
            summary = read_summary(tmp)
        self.assertEqual(summary["test"], "ucs")
        self.assertNotIn("uts_mpa", summary)
        for key, expected in (("ucs_mpa", syn.PEAK_MPA),
                              ("peak_strain", syn.PEAK_STRAIN),
                              ("young_gpa", syn.YOUNG_SECANT_GPA),
                              ("young_fit_gpa", syn.YOUNG_FIT_GPA),
                              ("poisson", syn.POISSON_SECANT),
                              ("strain_80", syn.STRAIN_80),
                              ("stress_80_mpa", 0.8 * syn.PEAK_MPA),
                              ("eta_pct_peak", syn.ETA_PEAK),
                              ("eta_pct_80", syn.ETA_80)):
            self.assertClose(summary[key], expected)
        self.assertEqual([summary[k] for k in ("n_tensile_peak",
                                               "n_shear_peak",
                                               "n_tensile_80", "n_shear_80")],
                         [syn.N_TENSILE_PEAK, syn.N_SHEAR_PEAK,
                          syn.N_TENSILE_80, syn.N_SHEAR_80])
        self.assertIs(summary["reached_80_post_peak"], True)

    def test_writes_non_empty_png_plots(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_analyze(syn.write_run(tmp, angles_deg=ANGLES))
            for name in PLOTS:
                with open(os.path.join(tmp, name), "rb") as handle:
                    content = handle.read()
                self.assertTrue(content.startswith(PNG_MAGIC), name)
                self.assertGreater(len(content), 1000, name)

    def test_orientation_csv_bins_cracks_up_to_80pct_point(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_analyze(syn.write_run(tmp, angles_deg=ANGLES))
            with open(os.path.join(tmp, "crack_orientation.csv")) as handle:
                rows = list(csv.DictReader(handle))
        self.assertEqual([(r["bin_lo_deg"], r["bin_hi_deg"]) for r in rows],
                         [(str(lo), str(lo + 10)) for lo in range(0, 90, 10)])
        self.assertEqual([int(r["n_tensile"]) for r in rows],
                         EXPECTED_TENSILE_BINS)
        self.assertEqual([int(r["n_shear"]) for r in rows],
                         EXPECTED_SHEAR_BINS)

    def test_uts_run_reports_uts_and_positive_poisson(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_analyze(syn.write_run(tmp, test="uts", stress_scale=0.1))
            summary = read_summary(tmp)
        self.assertNotIn("ucs_mpa", summary)
        self.assertClose(summary["uts_mpa"], 0.1 * syn.PEAK_MPA)
        self.assertClose(summary["poisson"], syn.POISSON_SECANT)

    def test_missing_lateral_strain_gives_null_poisson(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_analyze(syn.write_run(tmp, with_lateral=False))
            summary = read_summary(tmp)
        self.assertIsNone(summary["poisson"])

    def test_run_that_never_reaches_80pct_uses_last_row_and_says_so(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp)
            path = os.path.join(tmp, "stress_strain.csv")
            with open(path) as handle:
                lines = handle.read().splitlines()
            with open(path, "w") as handle:
                handle.write("\n".join(lines[:33]) + "\n")
            result = run_analyze(tmp)
            summary = read_summary(tmp)
        self.assertIs(summary["reached_80_post_peak"], False)
        self.assertIn("never dropped to 80 %", result.stdout)
        # Rows 0..31 remain; the last is strain 0.0062, 92 MPa.
        self.assertClose(summary["strain_80"], 0.0062)
        self.assertClose(summary["stress_80_mpa"], 92.0)

    def test_prints_human_readable_summary(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = run_analyze(syn.write_run(tmp))
        self.assertIn("UCS = 100.000 MPa", result.stdout)
        self.assertIn("eta = 42.86 %", result.stdout)


if __name__ == "__main__":
    unittest.main()
