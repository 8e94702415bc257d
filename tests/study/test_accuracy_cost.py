"""softbond accuracy-cost: the tiny study (2 knobs x 2 settings on the CI
specimen) end to end, its resumability, and the argument checks of the driver
(presets, knobs, grids)."""

import csv
import os
import re
import subprocess
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUN = [os.path.join(REPO, "bin", "softbond"), "accuracy-cost"]
PRESETS = os.path.join(REPO, "examples", "accuracy-cost", "presets.csv")


def drive(*args):
    return subprocess.run(RUN + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)


def num(text):
    return float(text) if text not in ("", None) else None


class ArgumentChecks(unittest.TestCase):
    def test_unknown_preset_stops_with_the_accepted_ones(self):
        p = drive("--preset", "bogus")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--preset bogus is not accepted; accepted: fast | standard | publication",
                      p.stderr)
        self.assertEqual(p.stdout, "")

    def test_each_preset_prints_its_scene_variables_from_presets_csv(self):
        with open(PRESETS) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([r["name"] for r in rows], ["fast", "standard", "publication"])
        for r in rows:
            p = drive("--preset", r["name"])
            self.assertEqual(p.returncode, 0, p.stderr)
            words = p.stdout.split()
            got = dict(zip(words[1::3], words[2::3]))
            self.assertEqual(words[0::3], ["-var"] * len(got))
            self.assertEqual(float(got["rate"]), float(r["rate_per_s"]))
            self.assertEqual(float(got["alpha"]), float(r["alpha"]))
            # the scenes' dtfac is the fraction of the critical step itself
            self.assertEqual(float(got["dtfac"]), float(r["dt_fraction"]))

    def test_unknown_knob_stops_with_the_knobs_of_the_grid(self):
        p = drive("--tiny", "--knob", "rate,colour")
        self.assertEqual(p.returncode, 2)
        self.assertIn("colour is not accepted; accepted (tiny grid): rate, dtfrac", p.stderr)

    def test_quick_and_tiny_together_and_zero_jobs_stop(self):
        p = drive("--quick", "--tiny")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--quick and --tiny are not accepted together", p.stderr)
        p = drive("--tiny", "--jobs", "0")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--jobs 0 is not accepted; accepted: an integer >= 1", p.stderr)


class TinyStudy(unittest.TestCase):
    """One tiny study (6 LIGGGHTS runs on a 12 mm cylinder) shared by the checks."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "study")
        cls.first = drive("--tiny", "--jobs", "2", "--out", cls.out)
        cls.second = drive("--tiny", "--jobs", "2", "--out", cls.out)
        with open(os.path.join(cls.out, "results.csv")) as f:
            cls.rows = list(csv.DictReader(f))
        with open(os.path.join(cls.out, "RESULTS.md")) as f:
            cls.md = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def row(self, knob, value, test):
        for r in self.rows:
            if r["knob"] == knob and r["value"] == value and r["test"] == test:
                return r
        self.fail("no row %s=%s %s in results.csv" % (knob, value, test))

    def test_every_run_finishes_past_its_peak_with_one_progress_line_each(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout[-3000:] + self.first.stderr)
        self.assertEqual(len(re.findall(r"^\[\d/6\] accuracy-cost ", self.first.stdout, re.M)), 6)
        self.assertEqual(len(self.rows), 6)
        for r in self.rows:
            self.assertEqual(r["stop_reason"], "post_peak", r)
            self.assertGreater(num(r["strength_mpa"]), 0.0, r)

    def test_a_second_call_runs_nothing(self):
        self.assertEqual(self.second.returncode, 0, self.second.stderr)
        self.assertIn("6 tests, 6 already done, 0 to run", self.second.stdout)
        self.assertNotIn("[1/6]", self.second.stdout)

    def test_time_step_fractions_are_read_back_in_the_ratio_asked(self):
        for test in ("ucs", "uts"):
            ref = num(self.row("reference", "-", test)["dt_fraction"])
            fine = num(self.row("dtfrac", "0.9", test)["dt_fraction"])
            # same sample, so the printed critical step is the same; the log
            # prints 6 significant digits
            self.assertAlmostEqual(fine / ref, 0.9 / 0.46, delta=1e-4)
            self.assertGreater(ref, 0.3)
            self.assertLess(ref, 0.5)

    def test_report_errors_and_speed_ups_are_those_of_results_csv(self):
        for knob, value in (("rate", "16"), ("dtfrac", "0.9")):
            for test in ("ucs", "uts"):
                r, ref = self.row(knob, value, test), self.row("reference", "-", test)
                err = 100 * (num(r["strength_mpa"]) - num(ref["strength_mpa"])) / num(
                    ref["strength_mpa"])
                speed = num(ref["cpu_s"]) / num(r["cpu_s"])
                line = [l for l in self.md.splitlines()
                        if l.startswith("| %s | %s |" % (value, test))]
                self.assertEqual(len(line), 1, self.md)
                cells = [c.strip() for c in line[0].strip("|").split("|")]
                self.assertTrue(cells[2].startswith("%+.2f" % err), (cells, err))
                self.assertEqual(cells[-1], "%.2f" % speed)

    def test_fewer_steps_at_the_higher_rate_and_the_larger_step(self):
        for test in ("ucs", "uts"):
            ref = int(self.row("reference", "-", test)["steps"])
            self.assertLess(int(self.row("rate", "16", test)["steps"]), ref)
            self.assertLess(int(self.row("dtfrac", "0.9", test)["steps"]), ref)

    def test_one_error_against_cost_picture_per_quantity(self):
        pngs = sorted(f for f in os.listdir(self.out) if f.endswith(".png"))
        self.assertEqual(len(pngs), 7, pngs)
        for p in pngs:
            with open(os.path.join(self.out, p), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertIn("(%s)" % p, self.md)


if __name__ == "__main__":
    unittest.main()
