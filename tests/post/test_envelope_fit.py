"""post/softbond/envelope_fit.py against synthetic envelopes with known parameters.

Noise-free points must return their parameters to round-off (relative 1e-9: a least-squares
solve of a handful of points of size 1e8 Pa); with a seeded noise of 1 MPa (about 1 % of the
strengths) the parameters must come back within the bound the noise allows, stated per test."""

import math
import random
import unittest

from softbond import envelope_fit as env
from softbond.envelope_fit import Point

MPA = 1e6


def hoek_brown_points(sigma_ci, m_i, sigma3s, noise=0.0, seed=0):
    rng = random.Random(seed)
    return [Point(s3, env.hoek_brown_sigma1(s3, sigma_ci, m_i) + rng.gauss(0.0, noise), "t", seed)
            for s3 in sigma3s]


def mohr_coulomb_points(c0, phi_deg, cutoff, sigma3s, sigma1s_ext, noise=0.0, seed=0):
    """Compression points on the line, extension points on the cut-off (sigma1 below the
    corner) or on the line (above it), and the direct-tension point."""
    n = (1 + math.sin(math.radians(phi_deg))) / (1 - math.sin(math.radians(phi_deg)))
    rng = random.Random(seed)
    pts = [Point(s3, c0 + n * s3 + rng.gauss(0.0, noise), "triaxial", seed) for s3 in sigma3s]
    corner = c0 - n * cutoff
    for s1 in sigma1s_ext:
        s3 = -cutoff if s1 < corner else (s1 - c0) / n
        pts.append(Point(s3 + rng.gauss(0.0, noise), s1, "extension", seed))
    pts.append(Point(-cutoff + rng.gauss(0.0, noise), 0.0, "uts", seed))
    return pts


class HoekBrown(unittest.TestCase):
    def test_exact_points_return_their_parameters(self):
        pts = hoek_brown_points(70 * MPA, 12.0, [s * MPA for s in (-4, 0, 5, 10, 20, 40, 60)])
        fit = env.fit_hoek_brown(pts)
        self.assertAlmostEqual(fit["sigma_ci_pa"] / (70 * MPA), 1.0, delta=1e-9)
        self.assertAlmostEqual(fit["m_i"] / 12.0, 1.0, delta=1e-9)
        self.assertLess(fit["rms_pa"], 1e-3)
        self.assertAlmostEqual(fit["tensile_pa"], 70 * MPA / 12.0, delta=1.0)

    def test_noisy_points_return_their_parameters_within_the_noise(self):
        # 1 MPa noise on sigma1 of seven points spread to 100 MPa: sigma_ci and m_i within
        # 5 % (measured over noise seeds 1-200: at most 4.4 %, standard deviation 1.1 %)
        for seed in range(1, 6):
            pts = hoek_brown_points(70 * MPA, 12.0, [s * MPA for s in (0, 5, 10, 20, 40, 60, 100)],
                                    noise=1 * MPA, seed=seed)
            fit = env.fit_hoek_brown(pts)
            self.assertAlmostEqual(fit["sigma_ci_pa"] / (70 * MPA), 1.0, delta=0.05)
            self.assertAlmostEqual(fit["m_i"] / 12.0, 1.0, delta=0.05)
            self.assertLess(fit["rms_pa"], 3 * MPA)

    def test_one_confinement_is_refused_naming_the_count(self):
        with self.assertRaisesRegex(ValueError, "2 or more distinct sigma3, got 1"):
            env.fit_hoek_brown([Point(0.0, 70 * MPA), Point(0.0, 71 * MPA)])


class MohrCoulombWithCutoff(unittest.TestCase):
    SIGMA3 = [s * MPA for s in (0, 5, 10, 20, 40)]
    EXT = [s * MPA for s in (5, 10, 20, 40, 60, 80)]

    def test_exact_points_return_phi_c_cutoff_and_omega(self):
        c0, phi, cutoff = 70 * MPA, 35.0, 7.5 * MPA
        fit = env.fit_mohr_coulomb_cutoff(
            mohr_coulomb_points(c0, phi, cutoff, self.SIGMA3, self.EXT), uts_pa=cutoff)
        n = (1 + math.sin(math.radians(phi))) / (1 - math.sin(math.radians(phi)))
        self.assertAlmostEqual(fit["phi_deg"], phi, delta=1e-8)
        self.assertAlmostEqual(fit["c_pa"] / (c0 / (2 * math.sqrt(n))), 1.0, delta=1e-9)
        self.assertAlmostEqual(fit["cutoff_pa"] / cutoff, 1.0, delta=1e-9)
        corner = c0 - n * cutoff  # 70 - 3.69 x 7.5 = 42.3 MPa
        self.assertAlmostEqual(fit["corner_sigma1_pa"] / corner, 1.0, delta=1e-9)
        self.assertAlmostEqual(fit["omega"], corner / cutoff, delta=1e-8)
        # extension points at sigma1 = 5-40 MPa and the UTS point on the cut-off; 60 MPa is on
        # the line in tension (between the branches), 80 MPa on the line in compression
        self.assertEqual(fit["on_cutoff"], [False] * 5 + [True] * 4 + [False] * 2 + [True])
        self.assertEqual(fit["branch"][9:11], ["between", "line"])
        self.assertLess(fit["rms_pa"], 1e-3)
        # the extension points leave the cut-off between sigma1 = 40 MPa (on it) and 60 MPa
        # (sigma3 = -2.71 MPa): where -sigma3 falls to 0.85 T = 6.375 MPa, by interpolation
        s3_60 = (60 * MPA - c0) / n
        t = (7.5 * MPA - 6.375 * MPA) / (7.5 * MPA + s3_60)
        self.assertAlmostEqual(fit["cutoff_end_sigma1_pa"], 40 * MPA + t * 20 * MPA, delta=1e-3)
        self.assertAlmostEqual(fit["omega_data"], fit["cutoff_end_sigma1_pa"] / cutoff, delta=1e-12)

    def test_noisy_points_return_phi_within_a_degree(self):
        # 1 MPa noise on five compression points to 40 MPa: phi within 1 degree (measured
        # over noise seeds 1-200: standard deviation 0.16 degree, 99 % within 0.71); the
        # cut-off, the mean of the noisy tension points inside its 15 % band (a noise of 13 %
        # of T moves points in and out of the band), within 20 % for seeds 1-5 (at most 11 %;
        # over seeds 1-200 the standard deviation is 8 % and 99 % lie within 35 %)
        for seed in range(1, 6):
            pts = mohr_coulomb_points(70 * MPA, 35.0, 7.5 * MPA, self.SIGMA3, self.EXT,
                                      noise=1 * MPA, seed=seed)
            fit = env.fit_mohr_coulomb_cutoff(pts)
            self.assertAlmostEqual(fit["phi_deg"], 35.0, delta=1.0)
            self.assertAlmostEqual(fit["cutoff_pa"] / (7.5 * MPA), 1.0, delta=0.2)
            self.assertGreater(fit["phi_se_deg"], 0.0)

    def test_two_seeds_leave_the_cutoff_where_their_mean_does(self):
        # seeds at the same lateral stresses: on the cut-off (T = 7.5 MPa) at 10 MPa, at 20 MPa
        # one seed on it (-7.0) and one off it (-5.9); their mean -6.45 is above 0.85 T =
        # 6.375, at 40 MPa both are off (mean -3.4): the end lies between 20 and 40 MPa
        pts = [Point(-7.4e6, 10e6, "extension", 1), Point(-7.5e6, 10e6, "extension", 2),
               Point(-7.0e6, 20e6, "extension", 1), Point(-5.9e6, 20e6, "extension", 2),
               Point(-3.9e6, 40e6, "extension", 1), Point(-2.9e6, 40e6, "extension", 2)]
        t = (6.45e6 - 6.375e6) / (6.45e6 - 3.4e6)
        end = env.cutoff_end_sigma1(pts, 7.5e6)
        self.assertAlmostEqual(end, 20e6 + t * 20e6, delta=1e-6)  # exact arithmetic, Pa

    def test_without_tension_points_the_cutoff_is_the_given_uts(self):
        pts = [p for p in mohr_coulomb_points(70 * MPA, 35.0, 7.5 * MPA, self.SIGMA3, [])
               if p.sigma3_pa >= 0]
        fit = env.fit_mohr_coulomb_cutoff(pts, uts_pa=8 * MPA)
        self.assertEqual(fit["cutoff_pa"], 8 * MPA)
        self.assertAlmostEqual(fit["omega"], fit["corner_sigma1_pa"] / (8 * MPA), delta=1e-12)

    def test_no_friction_is_refused(self):
        with self.assertRaisesRegex(ValueError, "not above 1"):
            env.fit_mohr_coulomb_cutoff([Point(0.0, 70 * MPA), Point(10 * MPA, 75 * MPA)])


class OverSeedsAndCircles(unittest.TestCase):
    def test_mean_and_sd_over_seeds_are_those_of_the_per_seed_fits(self):
        pts = []
        for seed, sci in ((1, 68 * MPA), (2, 72 * MPA)):
            pts += hoek_brown_points(sci, 12.0, [s * MPA for s in (0, 10, 20, 40)], seed=seed)
        out = env.fit_over_seeds(pts, env.fit_hoek_brown, ["sigma_ci_pa", "m_i"])
        self.assertAlmostEqual(out["sigma_ci_pa"]["mean"] / (70 * MPA), 1.0, delta=1e-9)
        self.assertAlmostEqual(out["sigma_ci_pa"]["sd"] / (math.sqrt(8) * MPA), 1.0, delta=1e-8)
        self.assertEqual(sorted(out["m_i"]["per_seed"]), [1, 2])

    def test_mohr_circle_of_a_point(self):
        (c,) = env.mohr_circles([Point(10 * MPA, 110 * MPA)])
        self.assertEqual((c["centre_pa"], c["radius_pa"]), (60 * MPA, 50 * MPA))


if __name__ == "__main__":
    unittest.main()
