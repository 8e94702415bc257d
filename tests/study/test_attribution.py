"""softbond attribution at tiny scale: the baseline and the damping factor (4 settings, a UCS
and a direct tension test each, one seed), the rows and the report it promises, and bad
arguments.  The values on a 330-sphere specimen are not results; they are checked for being
in the ranges the definitions allow."""

import csv
import os
import unittest

from study_helpers import num, run_driver, temp_dir

DRIVER = "bin/softbond attribution"
ARGS = ["--scale", "tiny", "--seeds", "1", "--only", "damping", "--jobs", "2"]


class AttributionOnATinySpecimen(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = temp_dir("attribution-tiny-")
        cls.rc, cls.text = run_driver(DRIVER, ARGS + ["--out", cls.out])
        path = os.path.join(cls.out, "attribution", "results.csv")
        cls.rows = list(csv.DictReader(open(path))) if os.path.isfile(path) else []

    def test_the_baseline_and_every_damping_setting_have_a_row(self):
        self.assertEqual(self.rc, 0, self.text)
        self.assertEqual(sorted(r["setting"] for r in self.rows),
                         ["Table 1; quick specimen", "alpha 0.1", "alpha 0.3", "alpha 0.9"])  # CSV: , -> ;

    def test_each_row_has_both_strengths_and_its_ratio(self):
        for r in self.rows:
            with self.subTest(setting=r["setting"]):
                ucs, uts = num(r, "ucs_mpa"), num(r, "uts_mpa")
                self.assertGreater(ucs, 0.0)
                self.assertGreater(uts, 0.0)
                # results.csv holds 6 significant digits (engine.write_csv): the ratio and the
                # two strengths are each rounded by up to 5e-6 of themselves, 1.5e-5 together.
                self.assertAlmostEqual(num(r, "ratio"), ucs / uts, delta=1.5e-5 * ucs / uts)

    def test_the_bending_shares_are_shares(self):
        for r in self.rows:
            for key in ("bend_mean_ucs", "bend_mean_uts", "bend_dominated_ucs"):
                v = num(r, key)
                if v is not None:
                    self.assertTrue(0.0 <= v <= 1.0, (r["setting"], key, v))

    def test_the_report_is_written(self):
        path = os.path.join(self.out, "attribution", "STUDY.md")
        self.assertGreater(os.path.getsize(path), 0)

    def test_a_second_call_runs_nothing(self):
        rc, text = run_driver(DRIVER, ARGS + ["--out", self.out])
        self.assertEqual(rc, 0, text)
        self.assertIn("8 tests, 8 already done, 0 to run", text)


class AttributionArguments(unittest.TestCase):
    def test_bad_arguments_are_named(self):
        for args, named in ((["--seeds", "0"], "--seeds 0"), (["--jobs", "0"], "--jobs 0"),
                            (["--only", "dampin"], "unknown factor 'dampin'"),
                            (["--scale", "huge"], "--scale huge"),
                            (["--extra", "a:b:c"], "--extra a:b:c")):
            with self.subTest(args=args):
                rc, text = run_driver(DRIVER, args + ["--out", temp_dir("attribution-bad-")],
                                      timeout=60)
                self.assertEqual(rc, 2, text)
                self.assertIn(named, text)


if __name__ == "__main__":
    unittest.main()
