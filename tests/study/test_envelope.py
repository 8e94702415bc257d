"""softbond envelope at tiny scale: three tests of the Table 1 material (triaxial at
sigma3 = 0 and 10 MPa, direct tension), the outputs it promises, resumption and bad arguments.
The fitted values of a 3-point envelope on a 330-sphere specimen are not a result; they are
checked only for being the fit of the points the tests gave (the fit module has its own
tests on synthetic envelopes, tests/post/test_envelope_fit.py)."""

import csv
import os
import unittest

from study_helpers import assert_refused, run_driver, temp_dir

DRIVER = "bin/softbond envelope"
ARGS = ["--scale", "tiny", "--seeds", "1", "--material", "table1", "--confining", "0,10",
        "--extension", "5"]


class EnvelopeStudyOnATinySpecimen(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = temp_dir("envelope-tiny-")
        cls.rc, cls.text = run_driver(DRIVER, ARGS + ["--out", cls.out])

    def read(self, name):
        with open(os.path.join(self.out, name)) as f:
            return list(csv.DictReader(f))

    def test_every_test_ran_and_the_outputs_exist(self):
        self.assertEqual(self.rc, 0, self.text)
        rows = self.read("results.csv")
        self.assertEqual(sorted((r["test"], r["stress_mpa"]) for r in rows),
                         [("brazilian", ""), ("extension", "5"), ("triaxial", "0"),
                          ("triaxial", "10"), ("uts", "")])
        for name in ("REPORT.md", "fits.csv", "envelope_table1.png", "mohr_table1.png",
                     "modes_table1.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, name)), 0, name)

    def test_the_mohr_coulomb_line_goes_through_the_two_compression_points(self):
        rows = {(r["test"], r["stress_mpa"]): r for r in self.read("results.csv")}
        fit = self.read("fits.csv")[0]
        s1_0 = float(rows[("triaxial", "0")]["sigma1_mpa"])
        s1_10 = float(rows[("triaxial", "10")]["sigma1_mpa"])
        # two points off the cut-off: the line is exact; N = (s1_10 - s1_0) / 10 MPa
        n = (s1_10 - s1_0) / 10.0
        c = s1_0 / (2 * n ** 0.5)
        self.assertAlmostEqual(float(fit["c_mpa"]) / c, 1.0, delta=1e-3)  # CSV holds 6+ digits
        uts = float(rows[("uts", "")]["sigma3_mpa"])
        self.assertAlmostEqual(float(fit["uts_mpa"]), -uts, delta=1e-6 * abs(uts))

    def test_report_names_the_claims_with_verdicts(self):
        with open(os.path.join(self.out, "REPORT.md")) as f:
            text = f.read()
        self.assertIn("The tension cut-off holds for sigma1 <= 60 MPa", text)
        self.assertIn("**not run** | needs the series envelopes", text)

    def test_rerun_runs_nothing_and_report_only_rewrites_the_same_results(self):
        rc, text = run_driver(DRIVER, ARGS + ["--out", self.out])
        self.assertEqual(rc, 0, text)
        self.assertIn("5 tests, 5 already done, 0 to run", text)
        before = open(os.path.join(self.out, "results.csv")).read()
        rc, text = run_driver(DRIVER, ARGS + ["--out", self.out, "--report-only"])
        self.assertEqual(rc, 0, text)
        self.assertEqual(open(os.path.join(self.out, "results.csv")).read(), before)

    def test_bad_arguments_stop_naming_them(self):
        assert_refused(self, DRIVER, ((["--study", "x"], "--study x is not accepted"),
                                            (["--confining", "0,abc"], "--confining 0,abc"),
                                            (["--extension", "-5"], "-5 is outside the accepted range"),
                                            (["--seeds", "0"], "--seeds 0"),
                                            (["--material", "/nonexistent.in"], "no such file")), timeout=60)


if __name__ == "__main__":
    unittest.main()
