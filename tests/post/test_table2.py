"""softbond table2: Ma & Huang's Table 2 beside run summaries, each difference computed
from the printed paper value and the run's value."""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLKIT = os.path.join(REPO, "bin", "softbond")
RUN = {"ucs_mpa": 80.0, "uts_mpa": 7.0, "ratio": 80.0 / 7.0, "young_gpa": 17.0, "poisson": 0.31}


def table2(*args):
    proc = subprocess.run([TOOLKIT, "table2"] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, timeout=60)
    return proc.returncode, proc.stdout, proc.stderr


class Table2(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="table2-")
        self.run_dir = os.path.join(self.tmp, "mine")
        os.makedirs(self.run_dir)
        with open(os.path.join(self.run_dir, "summary.json"), "w") as f:
            json.dump(RUN, f)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_each_row_gives_the_paper_value_the_run_value_and_their_difference(self):
        rc, out, err = table2(self.run_dir)
        self.assertEqual(rc, 0, err)
        self.assertIn("mine", out.splitlines()[1])
        rows = {line[:10].strip(): line[10:].split() for line in out.splitlines()[2:]}
        self.assertEqual(set(rows), {"UCS (MPa)", "UTS (MPa)", "UCS/UTS", "E (GPa)", "nu"})
        for label, key in (("UCS (MPa)", "ucs_mpa"), ("UTS (MPa)", "uts_mpa"),
                           ("UCS/UTS", "ratio"), ("E (GPa)", "young_gpa"), ("nu", "poisson")):
            paper, ours, diff = rows[label]
            self.assertAlmostEqual(float(ours), RUN[key], delta=0.051)  # printed to 1-3 digits
            # the printed difference comes from the unrounded paper value: recomputed from
            # the printed one it may differ by its rounding (half a unit of its last digit)
            # propagated, plus the 0.05 % rounding of the printed difference itself
            half_unit = 0.5 * 10.0 ** -len(paper.split(".")[1])
            bound = 0.05 + 100.0 * RUN[key] * half_unit / float(paper) ** 2
            expected = 100.0 * (RUN[key] / float(paper) - 1.0)
            self.assertAlmostEqual(float(diff.rstrip("%")), expected, delta=bound)

    def test_a_run_without_a_strength_shows_a_dash(self):
        with open(os.path.join(self.run_dir, "summary.json"), "w") as f:
            json.dump(dict(RUN, ucs_mpa=None, ratio=None), f)
        rc, out, _ = table2(self.run_dir)
        self.assertEqual(rc, 0)
        ucs = [line for line in out.splitlines() if line.startswith("UCS (MPa)")][0]
        self.assertIn("-", ucs.split()[-1])

    def test_a_directory_without_a_summary_is_named_and_refused(self):
        rc, _, err = table2(os.path.join(self.tmp, "nope"))
        self.assertEqual(rc, 2)
        self.assertIn("nope/summary.json", err)

    def test_no_run_directory_prints_the_usage_and_exits_2(self):
        rc, out, _ = table2()
        self.assertEqual(rc, 2)
        self.assertIn("RUN_DIR", out)


if __name__ == "__main__":
    unittest.main()
