"""post/analyze-run on synthetic runs of every test: the quantities, labels
and summary.json keys each test reports, and its errors and options."""

import json
import math
import os
import struct
import subprocess
import tempfile
import unittest

import synthetic_runs as syn

ANALYZE = os.path.join(syn.POST, "analyze-run")
ANGLES = [0.0, 10.0, 45.0, 90.0, 30.0, 60.0, 89.9, 5.0, 5.0]
BENDING = [0.1, 0.2, 0.6, 0.3, 0.9, 0.7, 0.4, 0.5, 0.2]
# Cracks up to the peak step 30000 are the first four (bending 0.1, 0.2,
# 0.6, 0.3), up to the 80 % row 33000 the first seven.
BENDING_MEAN_PEAK = 0.3
BENDING_MEAN_80 = 3.2 / 7
BENDING_DOMINATED_PCT_80 = 300.0 / 7  # 0.6, 0.9, 0.7 of 7 exceed 0.5

# Interpolation and least squares on exactly piecewise-linear data: only
# float64 rounding (~1e-15 relative) separates results from the closed form.
REL = 1e-9


def analyze(run_dir, *options):
    return subprocess.run([ANALYZE, run_dir, *options], capture_output=True,
                          text=True)


def summary_of(directory):
    with open(os.path.join(directory, "summary.json")) as handle:
        return json.load(handle)


class AnalyzedRuns(unittest.TestCase):
    """One analyze-run per test kind, shared by the tests of the class."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.results, cls.summaries = {}, {}
        for test in ("triaxial", "extension", "brazilian"):
            run_dir = syn.write_run(os.path.join(cls.tmp.name, test),
                                    test=test, angles_deg=ANGLES,
                                    bending=BENDING)
            cls.results[test] = analyze(run_dir)
            cls.summaries[test] = summary_of(run_dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertClose(self, actual, expected):
        self.assertTrue(math.isclose(actual, expected, rel_tol=REL,
                                     abs_tol=1e-12),
                        f"{actual!r} != {expected!r}")

    def test_every_test_kind_exits_zero(self):
        for test, result in self.results.items():
            self.assertEqual(result.returncode, 0, f"{test}: {result.stderr}")

    def test_triaxial_reports_sigma1_sigma3_and_deviator(self):
        summary = self.summaries["triaxial"]
        self.assertClose(summary["sigma1_peak_mpa"], syn.PEAK_MPA + 5.0)
        self.assertClose(summary["sigma3_mpa"], syn.SIGMA3_PA / 1e6)
        self.assertClose(summary["deviator_peak_mpa"], syn.PEAK_MPA)
        out = self.results["triaxial"].stdout
        self.assertIn("sigma1 = 105.000 MPa at sigma3 = 5.000 MPa", out)
        self.assertNotIn("UCS", out)

    def test_triaxial_modulus_is_seating_corrected_deviator_secant(self):
        summary = self.summaries["triaxial"]
        self.assertClose(summary["young_gpa"], syn.TRIAXIAL_YOUNG_GPA)
        self.assertClose(summary["seating_strain"],
                         syn.TRIAXIAL_SEATING_STRAIN)
        self.assertClose(summary["poisson"], syn.TRIAXIAL_POISSON)
        self.assertClose(summary["poisson_fit"], syn.POISSON_FIT)

    def test_extension_reports_sigma3_at_failure(self):
        summary = self.summaries["extension"]
        self.assertClose(summary["sigma3_failure_mpa"],
                         syn.EXTENSION_SIGMA3_MPA)
        self.assertClose(summary["sigma1_mpa"], syn.SIGMA1_PA / 1e6)
        self.assertClose(summary["strain_80"], syn.EXTENSION_STRAIN_80)
        self.assertIn("failure: sigma3 = -80.000 MPa",
                      self.results["extension"].stdout)

    def test_extension_modulus_is_secant_of_the_rise_from_minus_sigma1(self):
        summary = self.summaries["extension"]
        self.assertClose(summary["young_gpa"], syn.YOUNG_SECANT_GPA)
        self.assertClose(summary["young_fit_gpa"], syn.YOUNG_FIT_GPA)

    def test_brazilian_reports_bts_and_no_elastic_constants(self):
        summary = self.summaries["brazilian"]
        self.assertClose(summary["bts_mpa"], syn.BTS_MPA)
        for key in ("young_gpa", "young_fit_gpa", "poisson", "poisson_fit"):
            self.assertNotIn(key, summary)
        out = self.results["brazilian"].stdout
        self.assertIn("BTS sigma_t = 2P/(pi D t) = 10.000 MPa", out)
        self.assertNotIn("UTS", out)
        self.assertNotIn("  E:", out)

    def test_bending_share_at_peak_and_80pct(self):
        for test, summary in self.summaries.items():
            if test == "extension":
                continue  # its 80 % row is 32000: six cracks
            self.assertClose(summary["bending_share_mean_peak"],
                             BENDING_MEAN_PEAK)
            self.assertClose(summary["bending_share_mean_80"],
                             BENDING_MEAN_80)
            self.assertClose(summary["bending_dominated_pct_80"],
                             BENDING_DOMINATED_PCT_80)
            self.assertIn("bending share at 80 %: mean 0.457",
                          self.results[test].stdout)

    def test_bending_share_csv_is_the_distribution_at_peak_and_80pct(self):
        path = os.path.join(self.tmp.name, "triaxial", "bending_share.csv")
        with open(path) as handle:
            rows = [line.strip().split(",") for line in handle]
        self.assertEqual(rows[0], ["bin_lo", "bin_hi", "n_peak", "n_80"])
        # Peak: 0.1, 0.2, 0.6, 0.3; 80 %: also 0.9, 0.7, 0.4. Bins are
        # [lo, hi), so 0.1 falls in the second bin (0.1-0.2).
        self.assertEqual([int(r[2]) for r in rows[1:]],
                         [0, 1, 1, 1, 0, 0, 1, 0, 0, 0])
        self.assertEqual([int(r[3]) for r in rows[1:]],
                         [0, 1, 1, 1, 1, 0, 1, 1, 0, 1])

    def test_writes_rose_diagrams(self):
        path = os.path.join(self.tmp.name, "triaxial", "crack_rose.png")
        with open(path, "rb") as handle:
            self.assertEqual(handle.read(8), b"\x89PNG\r\n\x1a\n")


class WrongInputTest(unittest.TestCase):
    def assert_one_line_error(self, result, *phrases):
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        errors = [line for line in result.stderr.splitlines()
                  if "error" in line]
        self.assertEqual(len(errors), 1, result.stderr)
        for phrase in phrases:
            self.assertIn(phrase, errors[0])

    def test_unknown_test_name_stops_with_the_known_ones(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = analyze(syn.write_run(tmp, test="shear-box"))
        self.assert_one_line_error(
            result, "'shear-box'",
            "ucs, uts, triaxial, extension, brazilian")

    def test_missing_directory(self):
        result = analyze("/nonexistent/run")
        self.assert_one_line_error(result, "not a directory")

    def test_directory_that_is_not_a_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "sample.data"), "w") as handle:
                handle.write("LIGGGHTS data file\n")
            result = analyze(tmp)
        self.assert_one_line_error(result, "no test.json")

    def test_empty_and_header_only_stress_files(self):
        for content, phrase in (("", "no header row"),
                                ("step,strain_axial,stress_axial_pa\n",
                                 "no data rows")):
            with tempfile.TemporaryDirectory() as tmp:
                syn.write_run(tmp)
                with open(os.path.join(tmp, "stress_strain.csv"), "w") as f:
                    f.write(content)
                self.assert_one_line_error(analyze(tmp), phrase)

    def test_mostly_negative_stress_warns(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = analyze(syn.write_run(tmp, stress_scale=-1.0))
            summary = summary_of(tmp)
        self.assertIn("WARNING: stress_axial_pa is negative in 38 of 39 rows",
                      result.stdout)
        self.assertIn("peak is the first row", result.stderr)
        self.assertEqual(len(summary["warnings"]), 2)

    def test_bad_dpi_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = analyze(syn.write_run(tmp), "--dpi", "0")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--dpi: must be a positive integer, got 0",
                      result.stderr)


def png_size(path):
    with open(path, "rb") as handle:
        header = handle.read(24)
    return struct.unpack(">II", header[16:24])


class OptionsTest(unittest.TestCase):
    def test_out_dir_format_and_dpi(self):
        with tempfile.TemporaryDirectory() as tmp:
            run_dir = syn.write_run(os.path.join(tmp, "run"))
            out = os.path.join(tmp, "new", "place")
            result = analyze(run_dir, "--out", out, "--format", "svg")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertFalse(os.path.exists(os.path.join(run_dir,
                                                         "summary.json")))
            self.assertEqual(summary_of(out)["ucs_mpa"], syn.PEAK_MPA)
            for name in ("stress_strain", "cracks_vs_strain",
                         "crack_orientation", "crack_rose"):
                with open(os.path.join(out, name + ".svg")) as handle:
                    self.assertIn("<svg", handle.read(2000), name)
            result = analyze(run_dir, "--out", out, "--format", "pdf")
            with open(os.path.join(out, "crack_rose.pdf"), "rb") as handle:
                self.assertEqual(handle.read(5), b"%PDF-")
            analyze(run_dir, "--out", out, "--dpi", "50")
            # 6.4 x 4.8 in at 50 dpi; the rose figure is 10 x 5 in.
            self.assertEqual(png_size(os.path.join(out, "stress_strain.png")),
                             (320, 240))
            self.assertEqual(png_size(os.path.join(out, "crack_rose.png")),
                             (500, 250))

    def test_comment_line_after_header_gives_the_same_summary(self):
        with tempfile.TemporaryDirectory() as tmp:
            plain = syn.write_run(os.path.join(tmp, "plain"))
            old = syn.write_run(os.path.join(tmp, "old"), comment_line=True)
            analyze(plain)
            analyze(old)
            self.assertEqual(summary_of(plain), summary_of(old))

    def test_no_bending_keys_without_the_column(self):
        with tempfile.TemporaryDirectory() as tmp:
            analyze(syn.write_run(tmp))
            summary = summary_of(tmp)
        self.assertFalse([k for k in summary if k.startswith("bending")])


if __name__ == "__main__":
    unittest.main()
