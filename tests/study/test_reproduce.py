"""softbond reproduce on a tiny specimen (D 12 mm, ~330 spheres, one seed):
the paper's qualitative findings must not regress, bad arguments must stop
before any run, and a finished study must resume without running anything."""

import os
import unittest

from study_helpers import num, read_rows, run_driver, temp_dir

DRIVER = "bin/softbond reproduce"


def point(rows, chi, varpi):
    for r in rows:
        if float(r["chi"]) == chi and float(r["varpi"]) == varpi:
            return r
    raise AssertionError("no row for chi %g varpi %g in %s" % (chi, varpi, rows))


class ReproduceQualitativeBehaviour(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = temp_dir("reproduce-tiny-")
        common = ["--scale", "tiny", "--seeds", "1", "--jobs", "2", "--out", cls.out]
        cls.t3 = run_driver(DRIVER, ["--study", "table3", "--chi", "0.001,20"] + common)
        cls.f6 = run_driver(DRIVER, ["--study", "fig6", "--chi", "6.67",
                                     "--varpi", "0.33,10,21.33"] + common)

    def test_runs_finish_and_write_reports(self):
        for rc, text in (self.t3, self.f6):
            self.assertEqual(rc, 0, text)
        for study in ("table3", "fig6"):
            for name in ("results.csv", "REPORT.md"):
                self.assertTrue(os.path.isfile(os.path.join(self.out, study, name)))

    def test_softening_raises_the_strength_ratio(self):
        # Table 3: 18.63 / 5.08 = 3.7; the tiny specimen gave 4.0 when this test was
        # written.  2x keeps a margin for the tiny specimen's scatter and still fails
        # if softening stops raising UCS more than UTS.
        rows = read_rows(os.path.join(self.out, "table3", "results.csv"))
        r0 = num(point(rows, 0.001, 10.0), "ratio")
        r20 = num(point(rows, 20.0, 10.0), "ratio")
        self.assertIsNotNone(r0)
        self.assertIsNotNone(r20)
        self.assertGreater(r20, 2.0 * r0)

    def test_weak_shear_bonds_break_in_shear(self):
        # Fig. 7: at varpi = 0.33 all micro-cracks are shear; 90 % leaves room for
        # the few bonds of a tiny specimen that reach Eq. 1 first.
        rows = read_rows(os.path.join(self.out, "fig6", "results.csv"))
        r = point(rows, 6.67, 0.33)
        for key in ("eta_sc_80_pct", "eta_st_80_pct"):
            self.assertGreaterEqual(num(r, key), 90.0, key)

    def test_tensile_strength_does_not_depend_on_strong_shear_bonds(self):
        # Fig. 11b: UTS does not depend on varpi once varpi >= 10 (no shear cracks in
        # tension); 5 % is the required bound (both runs share sample and bond seeds,
        # so only the shear strengths differ).
        rows = read_rows(os.path.join(self.out, "fig6", "results.csv"))
        a = num(point(rows, 6.67, 10.0), "uts_mpa")
        b = num(point(rows, 6.67, 21.33), "uts_mpa")
        self.assertLess(abs(a - b) / b, 0.05)

    def test_a_finished_study_resumes_without_running(self):
        rc, text = run_driver(DRIVER, ["--study", "table3", "--chi", "0.001,20", "--scale",
                                       "tiny", "--seeds", "1", "--out", self.out])
        self.assertEqual(rc, 0, text)
        self.assertIn("4 tests, 4 already done, 0 to run", text)


class ReproduceBadArguments(unittest.TestCase):
    def check(self, args, words):
        rc, text = run_driver(DRIVER, args, timeout=60)
        self.assertEqual(rc, 2, text)
        for w in words:
            self.assertIn(w, text)
        self.assertNotIn("making sample", text)

    def test_unknown_study(self):
        self.check(["--study", "fig99"], ["--study fig99", "table3 | fig6 | fig11 | all"])

    def test_negative_chi(self):
        self.check(["--study", "table3", "--chi", "-1"], ["--chi -1", "not in the study's grid"])

    def test_missing_material_file(self):
        self.check(["--study", "table3", "--material", "/nonexistent.in"],
                   ["--material /nonexistent.in", "no such file"])

    def test_zero_jobs(self):
        self.check(["--study", "table3", "--jobs", "0"], ["--jobs 0", ">= 1"])


if __name__ == "__main__":
    unittest.main()
