"""post/softbond/paraview/crack_state.py: which step a crack picture shows, and the
outline, scale bar and framing drawn around it (no ParaView needed)."""

import json
import os
import sys
import tempfile
import unittest

import numpy as np

import synthetic_runs as syn

from softbond.paraview import crack_state as cs

# Geometry tests: sums and products of a few doubles, exact to ~1e-16 m;
# 1e-12 m is far below any visible difference.
ABS = 1e-12


class ResolveStepTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.run = syn.write_run(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def write_stop(self, content):
        with open(os.path.join(self.run, "stop.json"), "w") as handle:
            json.dump(content, handle)

    def test_states_from_the_curve_without_stop_json(self):
        self.assertEqual(cs.resolve_step(self.run, "peak")[0], syn.PEAK_STEP)
        self.assertEqual(cs.resolve_step(self.run, "80"),
                         (syn.STEP_80, "80 % post-peak, step 33000"))
        self.assertEqual(cs.resolve_step(self.run, "stop")[0], 38000)

    def test_stop_json_frames_come_first(self):
        self.write_stop({"final_step": 37000,
                         "frames": {"peak": 29000, "post80": 32000,
                                    "stop": 36000}})
        self.assertEqual([cs.resolve_step(self.run, at)[0]
                          for at in ("peak", "80", "stop")],
                         [29000, 32000, 36000])

    def test_stop_without_frames_is_the_final_step(self):
        self.write_stop({"final_step": 37000})
        self.assertEqual(cs.resolve_step(self.run, "stop")[0], 37000)
        self.assertEqual(cs.resolve_step(self.run, "80")[0], syn.STEP_80)

    def test_a_step_number_is_itself(self):
        self.assertEqual(cs.resolve_step(self.run, cs.parse_at("1234")),
                         (1234, "step 1234"))

    def test_no_curve_stop_falls_back_to_last_frame_others_fail(self):
        os.remove(os.path.join(self.run, "stress_strain.csv"))
        self.assertEqual(cs.resolve_step(self.run, "stop", 5000)[0], 5000)
        with self.assertRaisesRegex(cs.StateError, "give --at STEP"):
            cs.resolve_step(self.run, "peak", 5000)

    def test_parse_at_refuses_other_words_and_negative_steps(self):
        for text in ("middle", "-5", "80%"):
            with self.assertRaisesRegex(cs.StateError, "--at"):
                cs.parse_at(text)


class CrackSetTest(unittest.TestCase):
    def test_csv_cracks_are_the_rows_up_to_the_step(self):
        with tempfile.TemporaryDirectory() as tmp:
            syn.write_run(tmp)
            cracks = cs.csv_cracks(tmp, syn.STEP_80)
            none = cs.csv_cracks(os.path.join(tmp, "nowhere"), 1)
        self.assertEqual(cs.mode_counts(cracks["mode"]),
                         {1: syn.N_TENSILE_80, 2: syn.N_SHEAR_80})
        self.assertIsNone(none)

    def test_frame_at_or_before(self):
        frames = [(0, "a"), (1000, "b"), (2000, "c")]
        self.assertEqual(cs.at_or_before(frames, 1999), (1000, "b"))
        self.assertEqual(cs.at_or_before(frames, 2000), (2000, "c"))
        self.assertEqual(cs.at_or_before(frames[1:], 10), (1000, "b"))
        self.assertIsNone(cs.at_or_before([], 10))


class GeometryTest(unittest.TestCase):
    def test_scale_bar_length_is_round_and_about_a_quarter(self):
        self.assertEqual([cs.nice_length(s) for s in (0.024, 0.05, 0.009)],
                         [5e-3, 1e-2, 2e-3])
        self.assertEqual(cs.length_text(5e-3), "5 mm")

    def test_outline_of_a_cylinder_seen_from_the_front(self):
        lines = cs.outline_polylines((0, 0, 0.1), (0, 0, 1), 0.02, 0.04,
                                     view_dir=(0, -1, 0))
        # Two end circles of radius 0.01 at z = 0.08 and 0.12, and two
        # generators on the silhouette at x = -0.01 and +0.01.
        self.assertEqual(len(lines), 4)
        for ring, z in zip(lines[:2], (0.08, 0.12)):
            np.testing.assert_allclose(np.hypot(ring[:, 0], ring[:, 1]), 0.01,
                                       atol=ABS)
            np.testing.assert_allclose(ring[:, 2], z, atol=ABS)
        np.testing.assert_allclose(sorted(l[0, 0] for l in lines[2:]),
                                   [-0.01, 0.01], atol=ABS)

    def test_outline_seen_along_the_axis_has_no_generators(self):
        lines = cs.outline_polylines((0, 0, 0), (0, 0, 1), 0.02, 0.04,
                                     view_dir=(0, 0, 1))
        self.assertEqual(len(lines), 2)

    def test_brazilian_disc_axis_is_y_and_size_from_test_json(self):
        test = {"test": "brazilian", "diameter_m": 0.05, "thickness_m": 0.02}
        centre, axis, diameter, length = cs.specimen_shape(
            test, None, [0, 2, 0, 0, 0, 0])
        self.assertEqual((tuple(centre), axis, diameter, length),
                         ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.05, 0.02))

    def test_particle_bounds_give_the_current_specimen(self):
        shape = cs.specimen_shape({"test": "ucs", "diameter_m": 1.0},
                                  [-1, 1, -2, 2, 0, 3])
        self.assertEqual(shape, ([0.0, 0.0, 1.5], (0.0, 0.0, 1.0), 4, 3))

    def test_framing_holds_all_points_with_headroom(self):
        right, up = cs.view_basis((0, -1, 0), (0, 0, 1))
        np.testing.assert_allclose([right, up], [[1, 0, 0], [0, 0, 1]],
                                   atol=ABS)
        points = [(-1, 0, 0), (1, 0, 4)]
        cx, cy, half = cs.fit_parallel(points, right, up, aspect=1.0)
        # Height 4 plus 8 % below and 16 % above: half = 0.5 * 4.96.
        self.assertAlmostEqual(half, 2.48, delta=ABS)
        self.assertAlmostEqual(cy, 0.5 * (-0.32 + 4.64), delta=ABS)
        self.assertAlmostEqual(cx, 0.0, delta=ABS)

    def test_auto_size_is_as_wide_as_the_specimen_needs(self):
        right, up = cs.view_basis((0, -1, 0), (0, 0, 1))
        tall = cs.auto_size([(-1, 0, 0), (1, 0, 4)], right, up)
        square = cs.auto_size([(-1, 0, 0), (1, 0, 2)], right, up, reserve=150)
        wide = cs.auto_size([(-4, 0, 0), (4, 0, 1)], right, up)
        self.assertEqual(tall, (cs.AUTO_MIN_WIDTH, cs.AUTO_HEIGHT))
        # Width 2 * 1.08 over a visible height of 2 * 1.24, times 900 px,
        # plus 150 px on either side: 2 * round(391.9 + 150) = 1084.
        self.assertEqual(square, (1084, cs.AUTO_HEIGHT))
        # 8 * 1.08 / 1.24 * 900 = 6271 px is capped.
        self.assertEqual(wide, (cs.AUTO_MAX_WIDTH, cs.AUTO_HEIGHT))


if __name__ == "__main__":
    unittest.main()
