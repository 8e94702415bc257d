"""Unit tests of post/softbond/analysis.py on synthetic curves and cracks."""

import math
import os
import tempfile
import unittest

import numpy as np

import synthetic_runs as syn
from softbond import analysis as sp

# Relative tolerance for values computed by interpolation or least squares
# on exactly piecewise-linear data: only float64 rounding separates them from
# the closed-form answer, which is ~1e-15 relative; 1e-9 leaves ample margin.
REL = 1e-9


def breakpoint_curve():
    """The synthetic curve sampled only at its breakpoints."""
    return {"step": np.arange(5) * 1000.0,
            "strain_axial": np.array(syn.STRAIN_BREAKS),
            "stress_axial_pa": np.array(syn.STRESS_BREAKS_MPA) * 1e6,
            "strain_lateral": np.array(syn.LATERAL_BREAKS)}


def crack_arrays(events, angles_deg=None):
    angles_deg = angles_deg or [0.0] * len(events)
    normals = np.array([syn.normal_at_angle(a) for a in angles_deg])
    return {"step": np.array([e[0] for e in events], dtype=float),
            "mode": np.array([e[1] for e in events], dtype=float),
            "nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]}


class CloseMixin:
    def assertClose(self, actual, expected, rel=REL):
        self.assertTrue(math.isclose(actual, expected, rel_tol=rel),
                        f"{actual!r} != {expected!r} (rel {rel})")


class PeakAndEightyPercentTest(CloseMixin, unittest.TestCase):
    def test_peak_returns_stress_strain_and_row_of_maximum(self):
        stress, strain, index = sp.peak(syn.curve_columns())
        self.assertClose(stress, syn.PEAK_MPA * 1e6)
        self.assertClose(strain, syn.PEAK_STRAIN)
        self.assertEqual(index, 30)

    def test_peak_takes_first_row_of_a_plateau(self):
        curve = {"step": np.arange(4.0), "strain_axial": np.arange(4.0),
                 "stress_axial_pa": np.array([0.0, 5.0, 5.0, 1.0])}
        self.assertEqual(sp.peak(curve)[2], 1)

    def test_point_80_interpolates_strain_between_rows(self):
        point = sp.point_80_post_peak(syn.curve_columns())
        self.assertTrue(point.reached)
        self.assertClose(point.strain, syn.STRAIN_80)
        self.assertClose(point.stress, 0.8 * syn.PEAK_MPA * 1e6)

    def test_point_80_step_is_first_row_at_or_below_80pct(self):
        point = sp.point_80_post_peak(syn.curve_columns())
        self.assertEqual(point.index, 33)
        self.assertEqual(point.step, syn.STEP_80)

    def test_point_80_on_a_row_is_that_row(self):
        curve = {"step": np.arange(4.0) * 10, "strain_axial": np.arange(4.0),
                 "stress_axial_pa": np.array([0.0, 10.0, 8.0, 1.0])}
        point = sp.point_80_post_peak(curve)
        self.assertEqual((point.index, point.step, point.strain),
                         (2, 20.0, 2.0))

    def test_point_80_of_a_negative_peak_is_eighty_percent_of_the_rise(self):
        # confined extension past the corner: -sigma3 rises from -80 to a peak of -3.55 MPa;
        # the level is -80 + 0.8 x 76.45 = -18.84 MPa, crossed between the rows at -12 and -20
        mpa = 1e6
        curve = {"step": np.arange(6.0), "strain_axial": np.arange(6.0),
                 "stress_axial_pa": np.array([-80, -40, -3.55, -12, -20, -30]) * mpa}
        point = sp.point_80_post_peak(curve)
        self.assertTrue(point.reached)
        self.assertEqual(point.index, 4)
        self.assertAlmostEqual(point.stress, -18.84 * mpa, delta=1e-6)

    def test_point_80_falls_back_to_last_row_when_never_reached(self):
        curve = {"step": np.arange(4.0), "strain_axial": np.arange(4.0),
                 "stress_axial_pa": np.array([0.0, 10.0, 9.0, 8.5])}
        point = sp.point_80_post_peak(curve)
        self.assertFalse(point.reached)
        self.assertEqual((point.index, point.stress), (3, 8.5))


class ElasticConstantsTest(CloseMixin, unittest.TestCase):
    def test_young_secant_is_half_peak_over_its_strain(self):
        secant, _ = sp.young_modulus(syn.curve_columns())
        self.assertClose(secant / 1e9, syn.YOUNG_SECANT_GPA)

    def test_young_secant_interpolates_between_sparse_rows(self):
        self.assertClose(sp.young_secant(breakpoint_curve()) / 1e9,
                         syn.YOUNG_SECANT_GPA)

    def test_young_fit_is_slope_over_20_to_50pct_of_peak(self):
        _, fit = sp.young_modulus(syn.curve_columns())
        self.assertClose(fit / 1e9, syn.YOUNG_FIT_GPA)

    def test_young_fit_is_nan_with_fewer_than_two_rows_in_window(self):
        self.assertTrue(math.isnan(sp.young_fit(breakpoint_curve())))

    def test_young_fit_ignores_post_peak_rows_in_window(self):
        curve = syn.curve_columns()
        tail = {"step": [1e6, 1e6 + 1], "strain_axial": [0.02, 0.03],
                "stress_axial_pa": [40e6, 30e6], "strain_lateral": [0, 0],
                "time_s": [0, 0]}
        longer = {k: np.concatenate([curve[k], tail[k]]) for k in curve}
        self.assertClose(sp.young_fit(longer) / 1e9, syn.YOUNG_FIT_GPA)

    def test_poisson_compression_is_lateral_over_axial(self):
        nu_secant, nu_fit = sp.poisson(syn.curve_columns(), {"test": "ucs"})
        self.assertClose(nu_secant, syn.POISSON_SECANT)
        self.assertClose(nu_fit, syn.POISSON_FIT)

    def test_poisson_tension_negates_lateral_over_axial(self):
        curve = syn.curve_columns(lateral_sign=-1.0)
        nu_secant, nu_fit = sp.poisson(curve, {"test": "uts"})
        self.assertClose(nu_secant, syn.POISSON_SECANT)
        self.assertClose(nu_fit, syn.POISSON_FIT)

    def test_poisson_sign_follows_axial_positive_override(self):
        curve = syn.curve_columns(lateral_sign=-1.0)
        test = {"test": "ucs", "axial_positive": "extension"}
        self.assertClose(sp.poisson(curve, test)[0], syn.POISSON_SECANT)

    def test_poisson_is_none_without_lateral_column(self):
        curve = syn.curve_columns()
        del curve["strain_lateral"]
        self.assertEqual(sp.poisson(curve, {"test": "ucs"}), (None, None))

    def test_poisson_is_none_when_lateral_is_all_nan(self):
        curve = syn.curve_columns()
        curve["strain_lateral"][:] = math.nan
        self.assertEqual(sp.poisson(curve, {"test": "ucs"}), (None, None))


class CrackStatisticsTest(CloseMixin, unittest.TestCase):
    def test_crack_counts_include_crack_at_exactly_the_step(self):
        cracks = crack_arrays([(100, 1), (200, 2), (201, 2)])
        self.assertEqual(sp.crack_counts(cracks, 200), (1, 1))

    def test_crack_counts_ignore_modes_other_than_1_and_2(self):
        cracks = crack_arrays([(100, 1), (100, 0), (100, 3)])
        self.assertEqual(sp.crack_counts(cracks, 100), (1, 0))

    def test_eta_is_shear_percentage_of_all_cracks(self):
        self.assertClose(sp.eta_pct(3, 1), 25.0)
        self.assertEqual(sp.eta_pct(0, 5), 100.0)

    def test_eta_is_none_without_cracks(self):
        self.assertIsNone(sp.eta_pct(0, 0))

    def test_eta_counts_only_cracks_up_to_80pct_point(self):
        run = sp.Run("memory", {"test": "ucs"}, syn.curve_columns(),
                     crack_arrays(syn.CRACK_EVENTS))
        summary = sp.summarize(run)
        self.assertEqual((summary["n_tensile_80"], summary["n_shear_80"]),
                         (syn.N_TENSILE_80, syn.N_SHEAR_80))
        self.assertClose(summary["eta_pct_80"], syn.ETA_80)

    def test_eta_at_peak_counts_cracks_up_to_peak_step(self):
        run = sp.Run("memory", {"test": "ucs"}, syn.curve_columns(),
                     crack_arrays(syn.CRACK_EVENTS))
        summary = sp.summarize(run)
        self.assertEqual((summary["n_tensile_peak"], summary["n_shear_peak"]),
                         (syn.N_TENSILE_PEAK, syn.N_SHEAR_PEAK))
        self.assertClose(summary["eta_pct_peak"], syn.ETA_PEAK)

    def test_orientation_is_angle_between_normal_and_horizontal_plane(self):
        cracks = {"nx": np.array([1.0, 0.0, 0.0, 3.0, 0.5]),
                  "ny": np.array([0.0, 0.0, 0.0, 0.0, 0.0]),
                  "nz": np.array([0.0, 1.0, -1.0, 3.0, math.sqrt(3) / 2])}
        angles = sp.orientation_deg(cracks)
        # 1e-9 deg: angles are rounded to ANGLE_DECIMALS = 9 places.
        np.testing.assert_allclose(angles, [0.0, 90.0, 90.0, 45.0, 60.0],
                                   atol=1e-9)

    def test_histogram_puts_edges_in_upper_bin_and_90_in_last(self):
        angles = [0.0, 9.99, 10.0, 45.0, 80.0, 89.9, 90.0]
        cracks = crack_arrays([(1, 1)] * len(angles), angles)
        edges, tensile, shear = sp.orientation_histogram(
            sp.orientation_deg(cracks), cracks["mode"])
        np.testing.assert_array_equal(edges, np.arange(0, 91, 10))
        np.testing.assert_array_equal(tensile, [2, 1, 0, 0, 1, 0, 0, 0, 3])
        np.testing.assert_array_equal(shear, np.zeros(9))

    def test_histogram_separates_tensile_and_shear(self):
        cracks = crack_arrays([(1, 1), (1, 2), (1, 2)], [5.0, 5.0, 85.0])
        _, tensile, shear = sp.orientation_histogram(
            sp.orientation_deg(cracks), cracks["mode"])
        self.assertEqual((tensile[0], shear[0], shear[8]), (1, 1, 1))
        self.assertEqual((tensile.sum(), shear.sum()), (1, 2))


class LoadRunTest(CloseMixin, unittest.TestCase):
    def test_load_run_identifies_columns_by_name_in_any_order(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = sp.load_run(syn.write_run(tmp))
        self.assertClose(sp.peak(run.curve)[0], syn.PEAK_MPA * 1e6)
        self.assertEqual(len(run.cracks["step"]), len(syn.CRACK_EVENTS))
        self.assertEqual(run.test["test"], "ucs")

    def test_load_run_without_cracks_file_has_no_cracks(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp)
            os.remove(os.path.join(tmp, "cracks.csv"))
            summary = sp.summarize(sp.load_run(tmp))
        self.assertEqual(summary["n_tensile_80"] + summary["n_shear_80"], 0)
        self.assertIsNone(summary["eta_pct_80"])

    def test_load_run_reads_nan_lateral_strain_as_missing(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp)
            path = os.path.join(tmp, "stress_strain.csv")
            with open(path) as handle:
                lines = handle.read().splitlines()
            rows = [lines[0]] + ["nan" + line[line.index(","):]
                                 for line in lines[1:]]
            with open(path, "w") as handle:
                handle.write("\n".join(rows) + "\n")
            summary = sp.summarize(sp.load_run(tmp))
        self.assertIsNone(summary["poisson"])

    def test_read_columns_reads_empty_and_nan_fields_as_nan(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "c.csv")
            with open(path, "w") as handle:
                handle.write("step,strain_lateral\n1,\n2,nan\n3,0.5\n")
            columns = sp.read_columns(path)
        np.testing.assert_array_equal(columns["step"], [1, 2, 3])
        np.testing.assert_array_equal(columns["strain_lateral"],
                                      [math.nan, math.nan, 0.5])

    def test_read_columns_skips_a_comment_block_before_the_header(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "stress_strain.csv")
            with open(path, "w") as handle:
                handle.write("# scene ucs\n# units SI\nstep,stress_axial_pa\n"
                             "0,0.0\n200,1.5e6\n")
            columns = sp.read_columns(path)
        self.assertEqual(list(columns["step"]), [0.0, 200.0])
        self.assertEqual(list(columns["stress_axial_pa"]), [0.0, 1.5e6])

    def test_header_only_cracks_file_has_no_cracks(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp, events=[])
            run = sp.load_run(tmp)
        self.assertEqual(len(run.cracks["mode"]), 0)
        self.assertEqual(sp.crack_counts(run.cracks, 1e9), (0, 0))

    def test_summary_has_exactly_one_strength_key_per_test(self):
        expected = {"ucs": "ucs_mpa", "triaxial": "ucs_mpa",
                    "extension": "ucs_mpa", "uts": "uts_mpa",
                    "brazilian": "uts_mpa"}
        for test, key in expected.items():
            run = sp.Run("memory", {"test": test}, syn.curve_columns(),
                         crack_arrays([(1, 1)]))
            summary = sp.summarize(run)
            other = "uts_mpa" if key == "ucs_mpa" else "ucs_mpa"
            self.assertIn(key, summary, test)
            self.assertNotIn(other, summary, test)


class TestAwareTest(CloseMixin, unittest.TestCase):
    def test_brazilian_stress_is_2p_over_pi_d_t_from_the_load(self):
        curve = dict(syn.curve_columns(), load_n=np.array([0.0, 1000.0]))
        run = sp.Run("memory", {"test": "brazilian", "diameter_m": 0.05,
                                "thickness_m": 0.025}, curve, {})
        self.assertClose(sp.brazilian_stress(run)[1],
                         2 * 1000.0 / (math.pi * 0.05 * 0.025))

    def test_brazilian_stress_without_load_is_the_stress_column(self):
        curve = syn.curve_columns()
        run = sp.Run("memory", {"test": "brazilian"}, curve, {})
        self.assertIs(sp.brazilian_stress(run), curve["stress_axial_pa"])

    def test_volumetric_strain_is_axial_minus_twice_lateral_expansion(self):
        curve = {"strain_axial": np.array([0.01]),
                 "strain_lateral": np.array([0.002])}
        self.assertClose(sp.volumetric_strain(curve, {"test": "ucs"})[0],
                         0.006)
        curve["strain_lateral"] = np.array([-0.002])
        self.assertClose(sp.volumetric_strain(curve, {"test": "uts"})[0],
                         0.006)

    def test_azimuth_treats_opposite_normals_as_one(self):
        cracks = {"nx": np.array([1.0, -1.0, 0.0, -1.0]),
                  "ny": np.array([1.0, -1.0, -1.0, 0.0]),
                  "nz": np.zeros(4)}
        np.testing.assert_allclose(sp.azimuth_deg(cracks),
                                   [45.0, 45.0, 90.0, 0.0], atol=1e-12)

    def test_unknown_test_name_is_a_run_error_listing_known_tests(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp, test="UCS")
            with self.assertRaisesRegex(sp.RunError,
                                        "known tests: ucs, uts, triaxial"):
                sp.load_run(tmp)


if __name__ == "__main__":
    unittest.main()
