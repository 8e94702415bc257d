"""post/render-cracks draws the state the statistics use (--at), with the
cracks of cracks.csv up to that step, and warns when a VTK frame lags.

The run directory: the synthetic curve and crack events of
synthetic_runs.py (80 % point at step 33000: 4 tensile + 3 shear cracks;
peak row 30000), tensile cracks at x < 0 and shear cracks at x > 0 inside
a 9 x 3 x 9 mm particle block, and VTK crack frames that lag behind
cracks.csv (step 0: none, step 20000: the first two tensile cracks).
Needs pvbatch, like test_render_cracks.py.
"""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import synthetic_runs as syn
import test_render_cracks as trc

W, H = 640, 480


def positions():
    """Tensile cracks in the left half, shear cracks in the right half."""
    left = iter([(-3e-3, 0, -2.5e-3), (-2e-3, 0, 0), (-3e-3, 0, 2.5e-3),
                 (-1.5e-3, 0, 2e-3), (-2e-3, 0, -1e-3)])
    right = iter([(3e-3, 0, -2.5e-3), (2e-3, 0, 0), (3e-3, 0, 2.5e-3),
                  (1.5e-3, 0, -1e-3)])
    return [next(left) if mode == 1 else next(right)
            for _, mode in syn.CRACK_EVENTS]


def vtk_crack(position, mode, step):
    return dict(pos=position, normal=(0.0, 1.0, 0.0), mode=mode,
                radius=5e-4, step=step)


def make_run(root):
    places = positions()
    syn.write_run(root, positions=places)
    first_two = [vtk_crack(places[k], 1, syn.CRACK_EVENTS[k][0])
                 for k in range(2)]
    trc.write_crack_vtp(os.path.join(root, "cracks_000000.vtp"), [],
                        with_verts=False)
    trc.write_crack_vtp(os.path.join(root, "cracks_020000.vtp"), first_two)
    trc.write_pvd(os.path.join(root, "cracks.pvd"),
                  [(0.0, "cracks_000000.vtp"), (2e-4, "cracks_020000.vtp")])
    os.makedirs(os.path.join(root, "particles"))
    trc.write_legacy_particles(
        os.path.join(root, "particles", "particles_0.vtk"),
        trc.specimen_particles())
    return root


@unittest.skipUnless(trc.HAVE_PVBATCH, "pvbatch (ParaView) not installed")
class RenderStateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="test_render_state_")
        cls.run_dir = make_run(os.path.join(cls.tmp, "run"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def render(self, name, *extra, expect=0):
        out = os.path.join(self.tmp, name)
        cmd = [trc.LAUNCHER, self.run_dir, out, "--size", f"{W}x{H}",
               "--view", "front", "--no-legend", *extra]
        result = subprocess.run(cmd, capture_output=True, text=True,
                                timeout=300)
        self.assertEqual(result.returncode, expect, result.stderr)
        return out, result

    def test_default_draws_the_80pct_state_from_cracks_csv(self):
        out, result = self.render("default.png")
        self.assertIn("cracks.csv step 33000 (tensile: 4, shear: 3)",
                      result.stdout)
        self.assertNotIn("WARNING", result.stderr)
        _, _, rows = trc.read_png(out)
        blue = [x for x, _, p in trc.pixels(rows) if trc.is_blue(p)]
        green = [x for x, _, p in trc.pixels(rows) if trc.is_green(p)]
        # 4 tensile / 3 shear discs of radius 0.5 mm seen at 60 deg in a
        # frame ~10 mm high: each covers several hundred pixels; 100 per
        # mode is a safe lower bound. The VTK frame holds no shear crack,
        # so green pixels prove the picture comes from cracks.csv.
        self.assertGreater(len(blue), 100)
        self.assertGreater(len(green), 100)
        # Tensile cracks are at x < 0 (left half), shear at x > 0; allow 2 %
        # stray anti-aliased pixels.
        self.assertGreater(sum(x < W / 2 for x in blue), 0.98 * len(blue))
        self.assertGreater(sum(x > W / 2 for x in green), 0.98 * len(green))

    def test_vtk_source_warns_that_the_frame_lags(self):
        out, result = self.render("vtk.png", "--cracks", "vtk")
        self.assertIn("cracks_020000.vtp step 33000 (tensile: 2, shear: 0)",
                      result.stdout)
        self.assertIn("WARNING: frame cracks_020000.vtp (step 20000) holds 2 "
                      "cracks, cracks.csv has 7 at step 33000", result.stderr)

    def test_stop_json_frames_choose_the_peak_step(self):
        with open(os.path.join(self.run_dir, "stop.json"), "w") as handle:
            json.dump({"test": "ucs", "final_step": 38000,
                       "frames": {"peak": 25000, "post80": 33000,
                                  "stop": 38000}}, handle)
        try:
            _, result = self.render("peak.png", "--at", "peak")
        finally:
            os.remove(os.path.join(self.run_dir, "stop.json"))
        # Cracks up to step 25000: two tensile, one shear (the curve's own
        # peak row, 30000, would give three tensile).
        self.assertIn("cracks.csv step 25000 (tensile: 2, shear: 1)",
                      result.stdout)

    def test_unknown_state_is_refused(self):
        _, result = self.render("bad.png", "--at", "middle", expect=2)
        self.assertIn("--at 'middle': accepted peak, 80, stop or a step "
                      "number", result.stderr)
        self.assertNotIn("Traceback", result.stderr)


if __name__ == "__main__":
    unittest.main()


class NotchLine(unittest.TestCase):
    def test_notch_runs_from_the_mouth_to_the_tip(self):
        from softbond.paraview import crack_state as cs
        line = cs.notch_polyline({"notch_tip_m": [0.0, 0.0, 0.004], "notch_direction": [0, 0, 1],
                                  "notch_m": 0.005})
        np.testing.assert_allclose(line[0], [0.0, 0.0, -0.001], atol=1e-15)
        np.testing.assert_allclose(line[1], [0.0, 0.0, 0.004], atol=1e-15)

    def test_specimen_without_a_notch_has_none(self):
        from softbond.paraview import crack_state as cs
        self.assertIsNone(cs.notch_polyline({"test": "ucs"}))
