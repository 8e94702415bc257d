"""softbond calibrate on a tiny specimen (D 12 mm, ~330 spheres, seed 1).

Reachable target: the E, nu, UTS and UCS/UTS that the tiny specimen gave with
E_c = Ebar_c = 26 GPa, kappa = 3, sigma_c = 18 MPa, chi = 4 (measured once, pinned
below to the printed digits), so a parameter set that meets them exists; the
calibration starts from Table 1 (20 GPa, 4, 15 MPa, 6.67) and must meet every target
within 3 % in at most 12 runs.  A granite-like target (E 50 GPa, nu 0.25, UCS 150 MPa,
UTS 9 MPa) must be met from the defaults as well.  Unreachable target: nu = 0.49, beyond what a
bonded packing of spheres gives for kn/ks <= 10."""

import json
import os
import unittest

from study_helpers import assert_refused, run_driver, temp_dir

DRIVER = "bin/softbond calibrate"
REACHABLE = ["--E", "15.05e9", "--nu", "0.2953", "--uts", "6.965e6", "--ratio", "8.10"]
GRANITE = ["--E", "50e9", "--nu", "0.25", "--ucs", "150e6", "--uts", "9e6"]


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

    def test_granite_like_target_converges_from_the_defaults(self):
        # A stiff rock with nu = 0.25 needs kappa near 1.8, where the rotational critical step
        # is the shorter one: the scenes take the time step from it (dtfac x the model's
        # critical step), so no run is stopped by the time-step guard on the way.
        out = temp_dir("calibrate-granite-")
        rc, text = run_driver(DRIVER, GRANITE + ["--scale", "tiny", "--budget", "12",
                                                 "--out", out])
        self.assertEqual(rc, 0, text)
        doc = json.load(open(os.path.join(out, "calibration.json")))
        self.assertEqual(doc["status"], "converged")
        self.assertLessEqual(doc["runs"][doc["best_run"] - 1]["worst"], 0.03)
        head = open(os.path.join(out, "material.in")).readline()
        self.assertIn("every target within 3.0 %", head)

    def test_unconverged_material_file_says_so_and_start_lines_reach_every_test(self):
        out = temp_dir("calibrate-budget-")
        start = os.path.join(out, "start.in")
        with open(start, "w") as f:
            f.write("variable Ec index 30e9\nvariable dtfac index 0.3\nvariable alpha index 0.6\n")
        rc, text = run_driver(DRIVER, GRANITE + ["--scale", "tiny", "--budget", "1",
                                                 "--start", start, "--out", out])
        self.assertEqual(rc, 1, text)
        self.assertIn("budget exhausted", text)
        snippet = open(os.path.join(out, "material.in")).read()
        self.assertIn("NOT converged", snippet.splitlines()[0])
        self.assertNotIn("every target within", snippet)
        self.assertRegex(snippet, r"(?m)^variable dtfac +index 0.3$")
        runs = os.path.join(out, "runs")
        tests = [json.load(open(os.path.join(runs, k, "test.json"))) for k in os.listdir(runs)]
        self.assertEqual(sorted(t["test"] for t in tests), ["ucs", "uts"])
        for t in tests:
            self.assertEqual((t["dtfac"], t["damping_alpha"], t["Ec_pa"]), (0.3, 0.6, 30e9))

    def test_a_failed_test_is_reported_with_its_own_error(self):
        out = temp_dir("calibrate-guard-")
        start = os.path.join(out, "start.in")
        with open(start, "w") as f:
            f.write("variable dtfac index 0.7\nvariable dtsafety index 0.5\n")
        rc, text = run_driver(DRIVER, GRANITE + ["--scale", "tiny", "--budget", "3",
                                                 "--start", start, "--out", out])
        self.assertEqual(rc, 1, text)
        self.assertIn("stopped at run 1: ucs: ERROR: cohesion softbond: timestep", text)
        self.assertIn("exceeds dtSafety = 0.5", text)
        self.assertIn("NOT", open(os.path.join(out, "material.in")).readline())

    def test_bad_arguments_stop_before_any_run(self):
        assert_refused(self, DRIVER, ((["--E", "1"], "--E 1 is outside"),
                                            (["--ucs", "80e6"], "--ucs alone"),
                                            (["--E", "17e9", "--budget", "0"], "--budget 0"),
                                            (["--E", "17e9", "--start", "/nonexistent.in"], "no such file")), timeout=60)


if __name__ == "__main__":
    unittest.main()
