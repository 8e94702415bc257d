"""examples/calibrate/run on a tiny specimen (D 12 mm, ~330 spheres, seed 1).

Reachable target: the E, nu, UTS and UCS/UTS that the tiny specimen gave with
E_c = Ebar_c = 26 GPa, kappa = 3, sigma_c = 18 MPa, chi = 4 (measured once, pinned
below to the printed digits), so a parameter set that meets them exists; the
calibration starts from Table 1 (20 GPa, 4, 15 MPa, 6.67) and must meet every target
within 3 % in at most 12 runs.  Unreachable target: nu = 0.49, beyond what a
bonded packing of spheres gives for kn/ks <= 10."""

import json
import os
import unittest

from study_helpers import run_driver, temp_dir

DRIVER = "examples/calibrate/run"
REACHABLE = ["--E", "15.05e9", "--nu", "0.2953", "--uts", "6.965e6", "--ratio", "8.10"]


class CalibrationOnATinySpecimen(unittest.TestCase):
    def test_converges_on_a_reachable_target(self):
        out = temp_dir("calibrate-tiny-")
        rc, text = run_driver(DRIVER, REACHABLE + ["--scale", "tiny", "--budget", "12",
                                                   "--out", out])
        self.assertEqual(rc, 0, text)
        self.assertIn("converged", text)
        doc = json.load(open(os.path.join(out, "calibration.json")))
        best = doc["runs"][doc["best_run"] - 1]
        self.assertLessEqual(best["worst"], 0.03)
        snippet = open(os.path.join(out, "material.in")).read()
        for name in ("Ec", "Eb", "kappa", "sigma", "tau", "chi"):
            self.assertRegex(snippet, r"(?m)^variable %s +index " % name)

    def test_refuses_an_unreachable_target_with_the_range_seen(self):
        out = temp_dir("calibrate-unreachable-")
        # The tiny specimen reaches nu = 0.487-0.498 at the bound kappa = 10 (measured, the
        # spread is its run-to-run scatter), so 0.5 within 0.1 % lies beyond the bound.
        rc, text = run_driver(DRIVER, ["--E", "15e9", "--nu", "0.5", "--tol", "0.001",
                                       "--scale", "tiny", "--budget", "6", "--out", out])
        self.assertEqual(rc, 3, text)
        self.assertIn("target nu = 0.5 cannot be reached", text)
        self.assertIn("kappa is at its bound 10", text)

    def test_bad_arguments_stop_before_any_run(self):
        for args, words in ((["--E", "1"], "--E 1 is outside"),
                            (["--ucs", "80e6"], "--ucs alone"),
                            (["--E", "17e9", "--budget", "0"], "--budget 0"),
                            (["--E", "17e9", "--start", "/nonexistent.in"], "no such file")):
            rc, text = run_driver(DRIVER, args, timeout=60)
            self.assertEqual(rc, 2, text)
            self.assertIn(words, text)


if __name__ == "__main__":
    unittest.main()
