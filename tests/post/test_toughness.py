"""post/softbond/fracture.py: the K_IC formulas against tabulated and hand-worked values,
their ranges, and the process-zone measure on synthetic crack clouds."""

import math
import unittest

import numpy as np

from softbond import fracture as kt


class NotchedBeam(unittest.TestCase):
    def test_geometry_factor_matches_the_astm_e399_table(self):
        # ASTM E399's table of f(a/W) for S/W = 4, to 3 digits (so within 0.005):
        # 0.45 -> 2.29, 0.50 -> 2.66, 0.55 -> 3.14
        self.assertAlmostEqual(kt.senb_geometry_factor(0.5), 2.66, delta=0.005)
        self.assertAlmostEqual(kt.senb_geometry_factor(0.55), 3.14, delta=0.005)
        self.assertAlmostEqual(kt.senb_geometry_factor(0.45), 2.29, delta=0.005)

    def test_toughness_is_load_times_span_over_b_w_to_the_3_2_times_f(self):
        p, s, b, w, a = 1000.0, 0.16, 0.02, 0.04, 0.02
        expected = p * s / (b * w ** 1.5) * kt.senb_geometry_factor(0.5)
        self.assertEqual(kt.senb_toughness(p, s, b, w, a), expected)

    def test_span_other_than_four_heights_is_refused(self):
        with self.assertRaisesRegex(ValueError, "SENB span/height = 3 is outside"):
            kt.senb_toughness(1000.0, 0.12, 0.02, 0.04, 0.02)


class SemiCircularBend(unittest.TestCase):
    def test_geometry_factor_is_the_isrm_polynomial(self):
        # beta = 0.5, s/R = 0.8 by hand: -1.297 + 7.6128 - 13.6356 x 0.5 + 28.5918 x 0.25
        self.assertAlmostEqual(kt.scb_geometry_factor(0.5, 0.8),
                               -1.297 + 7.6128 - 6.8178 + 7.14795, delta=1e-12)

    def test_toughness_of_a_test(self):
        p, r, b, a, s = 2000.0, 0.025, 0.02, 0.0125, 0.02
        y = kt.scb_geometry_factor(0.5, 0.8)
        self.assertAlmostEqual(kt.scb_toughness(p, r, b, a, s),
                               y * p * math.sqrt(math.pi * a) / (2 * r * b), delta=1e-6)

    def test_geometry_outside_the_fit_is_refused(self):
        with self.assertRaisesRegex(ValueError, "SCB s/R = 0.4 is outside the accepted range"):
            kt.scb_geometry_factor(0.5, 0.4)
        with self.assertRaisesRegex(ValueError, "SCB a/R = 0.9"):
            kt.scb_geometry_factor(0.9, 0.8)


class ProcessZone(unittest.TestCase):
    def test_length_and_width_of_a_uniform_band_ahead_of_the_tip(self):
        # cracks uniform in 0..10 mm ahead of the tip and +-1 mm across: the 90th percentile
        # ahead is 9 mm and the 5-95 % range across 1.8 mm, to the sampling error of 20,000
        # points (about 0.1 mm)
        rng = np.random.default_rng(7)
        n = 20000
        pos = np.column_stack([rng.uniform(-1e-3, 1e-3, n), np.zeros(n),
                               rng.uniform(0.0, 10e-3, n)])
        behind = np.array([[0.0, 0.0, -5e-3], [5e-3, 0.0, 5e-3]])  # behind the tip; off the band
        zone = kt.process_zone(np.vstack([pos, behind]), [0, 0, 0], [0, 0, 1], [1, 0, 0], 2e-3)
        self.assertEqual(zone["count"], n)
        self.assertAlmostEqual(zone["length_m"], 9e-3, delta=1e-4)
        self.assertAlmostEqual(zone["width_m"], 1.8e-3, delta=1e-4)

    def test_no_crack_ahead_is_no_zone(self):
        zone = kt.process_zone(np.array([[0.0, 0.0, -1e-3]]), [0, 0, 0], [0, 0, 1], [1, 0, 0], 1e-3)
        self.assertEqual(zone, {"length_m": 0.0, "width_m": 0.0, "count": 0})


if __name__ == "__main__":
    unittest.main()


class SizeEffectLaw(unittest.TestCase):
    def test_fit_recovers_k_inf_and_d0_of_exact_points(self):
        k_inf, d0 = 2.0e6, 0.03
        sizes = [0.01, 0.02, 0.04, 0.08]
        k = [k_inf * math.sqrt(d / (d + d0)) for d in sizes]
        fit = kt.size_effect_fit(sizes, k)
        # exact points of the law: least squares in 1/D returns them to round-off
        self.assertAlmostEqual(fit["k_inf"] / k_inf, 1.0, delta=1e-12)
        self.assertAlmostEqual(fit["d0_m"] / d0, 1.0, delta=1e-10)
        self.assertLess(fit["rms_rel"], 1e-12)

    def test_fit_of_noisy_points_reports_the_scatter(self):
        k_inf, d0 = 1.5e6, 0.02
        sizes = [0.01, 0.01, 0.02, 0.02, 0.04, 0.04]
        noise = [1.05, 0.95, 1.04, 0.96, 1.03, 0.97]
        k = [k_inf * math.sqrt(d / (d + d0)) * n for d, n in zip(sizes, noise)]
        fit = kt.size_effect_fit(sizes, k)
        # +-3 to 5 % symmetric noise per size moves K_inf by a few percent, not more
        self.assertAlmostEqual(fit["k_inf"] / k_inf, 1.0, delta=0.05)
        self.assertGreater(fit["rms_rel"], 0.02)
        self.assertLess(fit["rms_rel"], 0.06)

    def test_toughness_growing_as_sqrt_size_or_faster_has_no_asymptote(self):
        sizes = [0.01, 0.02, 0.04]
        for power in (0.5, 0.7):  # intercept zero (to round-off) and negative
            fit = kt.size_effect_fit(sizes, [d ** power * 1e7 for d in sizes])
            self.assertIsNone(fit["k_inf"], power)
            self.assertIsNone(fit["d0_m"], power)

    def test_one_size_is_refused(self):
        with self.assertRaisesRegex(ValueError, "needs >= 2 distinct sizes"):
            kt.size_effect_fit([0.01, 0.01], [1e6, 1.1e6])


class SeriesSpecimens(unittest.TestCase):
    def test_series_specimens_share_one_thickness(self):
        from softbond import toughness
        disc = toughness.sample_of("scb", 0.144, 1, toughness.SERIES_THICKNESS).make_args()
        beam = toughness.sample_of("beam", 0.040, 1, toughness.SERIES_THICKNESS).make_args()
        self.assertEqual(disc[disc.index("--thickness") + 1], repr(toughness.SERIES_THICKNESS))
        self.assertEqual(beam[beam.index("--depth") + 1], repr(toughness.SERIES_THICKNESS))
        self.assertEqual(beam[beam.index("--width") + 1], repr(5 * 0.040))

    def test_quick_specimens_keep_thickness_half_the_diameter(self):
        from softbond import toughness
        disc = toughness.sample_of("scb", 0.036, 1).make_args()
        self.assertEqual(disc[disc.index("--thickness") + 1], repr(0.5 * 0.036))
