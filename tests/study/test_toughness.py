"""softbond toughness at tiny scale (an SCB half disc of D = 24 mm and a notched beam of
W = 8 mm, Table 1): both reach a peak and stop past it, the K_IC of each row is the formula of
its method applied to the row's peak load and the test's geometry (recomputed here), the
report and pictures are written, a rerun runs nothing, bad arguments stop naming them."""

import csv
import json
import math
import os
import unittest

from study_helpers import assert_refused, run_driver, temp_dir

DRIVER = "bin/softbond toughness"
ARGS = ["--scale", "tiny", "--material", "table1", "--seeds", "1"]


def scb_kic(p, r, b, a, s):
    """ISRM SCB (Kuruppu et al. 2014), written out independently of post/."""
    beta, sr = a / r, s / r
    y = -1.297 + 9.516 * sr - (0.47 + 16.457 * sr) * beta + (1.071 + 34.401 * sr) * beta ** 2
    return y * p * math.sqrt(math.pi * a) / (2 * r * b)


def beam_kic(p, span, b, w, a):
    """ASTM E399 three-point bend, S = 4 W, written out independently of post/."""
    x = a / w
    f = 3 * math.sqrt(x) * (1.99 - x * (1 - x) * (2.15 - 3.93 * x + 2.7 * x * x)) / (
        2 * (1 + 2 * x) * (1 - x) ** 1.5)
    return p * span / (b * w ** 1.5) * f


class ToughnessStudyOnTinySpecimens(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = temp_dir("toughness-tiny-")
        cls.rc, cls.text = run_driver(DRIVER, ARGS + ["--out", cls.out])

    def rows(self):
        with open(os.path.join(self.out, "results.csv")) as f:
            return list(csv.DictReader(f))

    def test_both_tests_stop_post_peak_with_a_toughness(self):
        self.assertEqual(self.rc, 0, self.text)
        rows = self.rows()
        self.assertEqual(sorted(r["test"] for r in rows), ["beam", "scb"])
        for r in rows:
            self.assertEqual(r["stop_reason"], "post_peak", r)
            self.assertGreater(float(r["kic_mpa_sqrt_m"]), 0.0, r)
        with open(os.path.join(self.out, "REPORT.md")) as f:
            self.assertIn("| table1 | scb | small (24 mm) |", f.read())

    def test_kic_is_the_method_formula_of_the_peak_load(self):
        runs = os.path.join(self.out, "runs")
        for key in os.listdir(runs):
            if not os.path.isfile(os.path.join(runs, key, "summary.json")):
                continue
            t = json.load(open(os.path.join(runs, key, "test.json")))
            s = json.load(open(os.path.join(runs, key, "summary.json")))
            if t["test"] == "scb":
                want = scb_kic(s["peak_load_n"], t["radius_m"], t["thickness_m"], t["notch_m"],
                               t["half_span_m"])
            else:
                want = beam_kic(s["peak_load_n"], t["span_m"], t["thickness_m"], t["height_m"],
                                t["notch_m"])
            # same formula, other implementation: round-off only
            self.assertAlmostEqual(s["kic_pa_sqrt_m"] / want, 1.0, delta=1e-12, msg=t["test"])
            self.assertGreater(t["notch_bonds_cut"], 0)

    def test_post_peak_stop_waits_for_a_crack_grown_from_the_notch_tip(self):
        runs = os.path.join(self.out, "runs")
        for key in os.listdir(runs):
            stop_path = os.path.join(runs, key, "stop.json")
            if not os.path.isfile(stop_path):
                continue
            t = json.load(open(os.path.join(runs, key, "test.json")))
            stop = json.load(open(stop_path))
            xlo, xhi, zlo, zhi = t["tip_zone_m"]
            self.assertGreater(zlo, t["notch_tip_m"][2], t["test"])  # ahead of the tip
            self.assertLess(xlo, t["notch_tip_m"][0])
            self.assertGreater(xhi, t["notch_tip_m"][0])
            with open(os.path.join(runs, key, "cracks.csv")) as f:
                rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
            inside = [r for r in rows if int(r["phase"]) == 1 and xlo <= float(r["x_m"]) <= xhi
                      and zlo <= float(r["z_m"]) <= zhi]
            self.assertEqual(stop["zone"]["cracks_required"], 1, t["test"])
            self.assertGreaterEqual(stop["zone"]["cracks"], 1, t["test"])
            # counted by the fix at the stop, here from the crack table: the same rows
            self.assertEqual(stop["zone"]["cracks"], len(inside), t["test"])

    def test_rerun_runs_nothing(self):
        rc, text = run_driver(DRIVER, ARGS + ["--out", self.out])
        self.assertEqual(rc, 0, text)
        self.assertIn("2 tests, 2 already done, 0 to run", text)

    def test_bad_arguments_stop_naming_them(self):
        assert_refused(self, DRIVER, ((["--tests", "scb,cube"], "--tests scb,cube: cube is not accepted"),
                                            (["--scale", "huge"], "--scale huge is not accepted"),
                                            (["--scale", "tiny", "--sizes", "large"], "--sizes large: large"),
                                            (["--notch", "0.95"], "--notch 0.95 is outside"),
                                            (["--seeds", "0"], "--seeds 0")), timeout=60)


if __name__ == "__main__":
    unittest.main()
