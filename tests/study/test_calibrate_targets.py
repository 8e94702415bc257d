"""softbond calibrate's optional targets --kic and --phi (post/softbond/calibrate_targets.py).

- Bad arguments stop before any run, naming the option, the value and the accepted range.
- The update on synthetic responses with known exponents (no LIGGGHTS): every quantity a
  power law of the parameters (the ratio linear in ln chi).  With the exponents of the priors
  (K_IC = c sigma chi^0.3 f^-2.1 and UTS ~ f^-0.5, the measured ones; phi = c mu^0.15 or
  c varpi^0.17) the first Newton step is exact: run 2 meets every target, with --kic the four
  others at f = 1 and run 3 K_IC by one radius step.  With LEFM's K_IC = c sigma chi^0.3
  f^0.5, of the opposite sign, that radius step goes the wrong way and the secant of runs 2
  and 3 turns it: the targets are met at run 4.  The radius factor moves by at most 1.2 per
  run.  A K_IC that needs particles far smaller (or larger) than the radius range allows
  stops at run 1 naming the target, the radius range and the particle count it would take.
- Without --kic and --phi the update is the four-parameter one (same parameters, same jobs).
- A tiny end-to-end run with --kic, --phi and --budget 1 runs its five tests and writes K_IC
  and phi into calibration.json, the report and material.in.
"""

import argparse
import json
import math
import os
import unittest

from study_helpers import assert_refused, run_driver, temp_dir

from softbond import calibrate as cal
from softbond import calibrate_targets as extra

DRIVER = "bin/softbond"
LEFM_RUNS = 4   # runs to meet K ~ f^0.5 from the prior -2.1 (module docstring)
BASE = ["--E", "17.27e9", "--nu", "0.30", "--ucs", "87.16e6", "--uts", "6.90e6"]


def synthetic(p, kic_exponent=-2.1, particles=1000):
    """Measurements of a model whose responses are exact power laws of the parameters."""
    e = 15.0 * (p["Ec"] / 20e9) * (p["kappa"] / 4.0) ** -0.2
    uts = 7.0 * (p["sigma"] / 15e6) * (p["chi"] / 6.67) ** 0.3 * p.get("radius", 1.0) ** -0.5
    m = {"E": e, "nu": 0.3 * (p["kappa"] / 4.0) ** 0.35, "uts": uts,
         "ratio": 12.0 + 3.0 * math.log(p["chi"] / 6.67), "peak_strain": 0.006,
         "wall_s": 0.0, "cpu_s": 0.0, "why": {}}
    m["ucs"] = m["ratio"] * uts
    if "radius" in p:
        m["kic"] = 1.0 * (p["sigma"] / 15e6) * (p["chi"] / 6.67) ** 0.3 * p["radius"] ** kic_exponent
        m["kic_particles"] = particles
    if "friction" in p:
        m["phi"] = 30.0 * (p["friction"] / 0.5) ** 0.15
    if "varpi" in p:
        m["phi"] = 30.0 * (p["varpi"] / 21.33) ** 0.17
    return m


def radius_for(kic_mpa, exponent):
    """The radius factor that meets kic_mpa at the UTS target (6.9 of the synthetic 7 MPa):
    there sigma chi^0.3 = (6.9 / 7) f^0.5, so K = (6.9 / 7) f^(exponent + 0.5)."""
    return (kic_mpa / (6.9 / 7.0)) ** (1.0 / (exponent + 0.5))


def calibrate_synthetic(argv, model, budget=12):
    """The loop of calibrate.main on a synthetic model: (status, runs)."""
    a = cal.parse_args(argv)
    params, history = extra.start_params(a, cal.start_params(a)), []
    for run in range(1, budget + 1):
        m = model(params)
        err = cal.distance(a.targets, m)
        worst = max(abs(v) for v in err.values())
        history.append({"run": run, "params": dict(params), "measured": m, "error": err,
                        "worst": worst})
        if worst <= a.tol:
            return "converged", history
        why = extra.unreachable(a, history) or cal.unreachable(a, history)
        if why:
            return "unreachable: " + why, history
        params = extra.next_params(a, history, cal.next_params)
    return "budget exhausted", history


class BadArgumentsAreRejected(unittest.TestCase):
    def test_each_bad_option_is_named_with_its_value(self):
        cases = ((["--kic=-1e6"], "--kic -1e+06 is outside the accepted range"),
                 (["--phi", "0"], "--phi 0 is outside the accepted range (0, 90)"),
                 (["--phi", "95"], "--phi 95 is outside the accepted range (0, 90)"),
                 (["--kic", "1e6", "--kic-test", "brazil"],
                  "--kic-test brazil is not accepted; accepted: scb | beam"),
                 (["--phi", "30", "--phi-by", "kappa"],
                  "--phi-by kappa is not accepted; accepted: varpi | mu"),
                 (["--phi", "30", "--phi-confining", "0"], "--phi-confining 0: needs"),
                 (["--phi", "30", "--phi-confining", "10,x"], "--phi-confining 10,x"),
                 (["--kic", "1e6", "--kic-size", "0.001"], "--kic-size 0.001 is outside"))
        assert_refused(self, DRIVER, [(["calibrate"] + BASE + a, w) for a, w in cases],
                       "softbond calibrate: error: ", timeout=60)


class UpdateOnSyntheticResponses(unittest.TestCase):
    # The parameters are rounded to 4 significant digits after every step (calibrate.sig4), so
    # an exact step still leaves relative errors up to about 1e-3; the tolerance is above that.
    EXACT = ["--tol", "0.002"]

    def test_kic_with_the_prior_exponent_is_met_by_the_first_radius_step(self):
        # run 2 meets the four other targets at f = 1 (one exact Newton step), run 3 K_IC by
        # one radius step along the prior slope at a fixed UTS, -1.6
        status, runs = calibrate_synthetic(BASE + ["--kic", "1.1e6"] + self.EXACT, synthetic)
        self.assertEqual((status, len(runs)), ("converged", 3))
        self.assertEqual(runs[1]["params"]["radius"], 1.0)
        self.assertAlmostEqual(runs[-1]["params"]["radius"] / radius_for(1.1, -2.1), 1.0,
                               delta=2e-3)

    def test_phi_by_mu_with_the_prior_exponent_is_met_by_the_first_step(self):
        status, runs = calibrate_synthetic(BASE + ["--phi", "29", "--phi-by", "mu"] +
                                           self.EXACT, synthetic)
        self.assertEqual((status, len(runs)), ("converged", 2))
        want = 0.5 * (29.0 / 30.0) ** (1 / 0.15)
        self.assertAlmostEqual(runs[-1]["params"]["friction"] / want, 1.0, delta=2e-3)

    def test_phi_by_varpi_with_the_prior_exponent_is_met_by_the_first_step(self):
        status, runs = calibrate_synthetic(BASE + ["--phi", "29"] + self.EXACT, synthetic)
        self.assertEqual((status, len(runs)), ("converged", 2))
        want = 21.33 * (29.0 / 30.0) ** (1 / 0.17)
        self.assertAlmostEqual(runs[-1]["params"]["varpi"] / want, 1.0, delta=2e-3)
        self.assertNotIn("friction", runs[-1]["params"])

    def test_the_lefm_exponent_against_the_measured_prior_is_found_by_the_secant(self):
        # K = c sigma chi^0.3 f^0.5 exactly (LEFM), so K ~ f^1 at a fixed UTS against the
        # prior's -1.6: the first radius step (run 3) goes the wrong way, the secant of runs 2
        # and 3 is exact and run 4 meets K_IC
        status, runs = calibrate_synthetic(BASE + ["--kic", "1.1e6"],
                                           lambda p: synthetic(p, kic_exponent=0.5))
        self.assertEqual((status, len(runs)), ("converged", LEFM_RUNS))
        self.assertLess(runs[2]["params"]["radius"], 1.0)
        self.assertAlmostEqual(runs[-1]["params"]["radius"] / radius_for(1.1, 0.5), 1.0,
                               delta=0.03 / 1.0)   # K within --tol 3 %, K ~ f^1 at the UTS

    def test_the_radius_factor_moves_by_at_most_1_2_per_run(self):
        self.assertEqual(extra.limit_steps({"radius": 1.0}, {"radius": 0.3, "Ec": 1.0}),
                         {"radius": 0.8333, "Ec": 1.0})
        self.assertEqual(extra.limit_steps({"radius": 1.0}, {"radius": 1.1}), {"radius": 1.1})
        self.assertEqual(extra.limit_steps({"Ec": 1.0}, {"Ec": 5.0}), {"Ec": 5.0})

    def test_kic_needing_much_smaller_particles_stops_with_the_count(self):
        status, runs = calibrate_synthetic(BASE + ["--kic", "10e6"], synthetic)
        self.assertEqual(len(runs), 1)
        self.assertIn("target kic = 10 MPa m^0.5 cannot be reached", status)
        self.assertIn("outside the accepted radius factor [0.5, 1.5]", status)
        # at run 1 (K = 1 MPa m^0.5) along the prior slope at a fixed UTS, -1.6
        factor = 10.0 ** (1 / -1.6)
        self.assertIn("needs particles %.3g x the default radius" % factor, status)
        self.assertIn("about %s particles" % "{:,}".format(int(round(1000 / factor ** 3))), status)

    def test_kic_needing_much_larger_particles_stops_as_well(self):
        status, runs = calibrate_synthetic(BASE + ["--kic", "0.2e6"], synthetic)
        self.assertEqual(len(runs), 1)
        self.assertIn("needs particles %.3g x the default radius" % 0.2 ** (1 / -1.6), status)

    def test_without_the_new_targets_the_update_is_the_four_parameter_one(self):
        a = cal.parse_args(BASE)
        self.assertEqual(sorted(extra.start_params(a, cal.start_params(a))),
                         ["Ec", "chi", "kappa", "sigma"])
        self.assertEqual(extra.jobs(a, cal.start_params(a), {}, extra.cylinder(a, {})), [])
        self.assertEqual(extra.cylinder(a, cal.start_params(a)).spec["options"], {})
        p = cal.start_params(a)
        self.assertEqual([n for n, _, _ in cal.active(a, [{"params": p, "measured": synthetic(
            dict(p, radius=1.0, friction=0.5))}])], ["Ec", "kappa", "sigma", "chi"])


class TinyRunWithKicAndPhi(unittest.TestCase):
    def test_one_run_writes_the_kic_and_phi_columns(self):
        # One run: UCS, UTS, the SCB (D = 24 mm) and triaxial tests at 5 and 10 MPa, all on
        # the default radii (f = 1) and mu = 0.5 of the start.
        out = temp_dir("calibrate-kic-phi-")
        rc, text = run_driver(DRIVER, ["calibrate"] + BASE + [
            "--kic", "1.5e6", "--phi", "35", "--phi-by", "mu", "--scale", "tiny", "--budget", "1",
            "--out", out])
        self.assertEqual(rc, 1, text)
        self.assertIn("budget exhausted", text)
        doc = json.load(open(os.path.join(out, "calibration.json")))
        run = doc["runs"][0]
        self.assertEqual((run["params"]["radius"], run["params"]["friction"]), (1.0, 0.5))
        self.assertGreater(run["measured"]["kic"], 0.0)
        self.assertTrue(0.0 < run["measured"]["phi"] < 90.0, run["measured"])
        self.assertEqual((doc["kic_test"], doc["kic_size_m"]), ("scb", 0.024))
        self.assertEqual((doc["phi_by"], doc["phi_confining_mpa"]), ("mu", [5.0, 10.0]))
        report = open(os.path.join(out, "REPORT.md")).read()
        self.assertIn("| radius factor f | μ | E | nu | ucs | uts | ratio | kic | phi |", report)
        snippet = open(os.path.join(out, "material.in")).read()
        self.assertIn("kic %.4g" % run["measured"]["kic"], snippet)
        self.assertIn("phi %.4g" % run["measured"]["phi"], snippet)
        self.assertRegex(snippet, r"(?m)^variable mu +index 0.5$")
        runs = os.path.join(out, "runs")
        self.assertEqual(sorted(k.split("-")[0] for k in os.listdir(runs)),
                         ["scb", "triaxial", "triaxial", "ucs", "uts"])


if __name__ == "__main__":
    unittest.main()
