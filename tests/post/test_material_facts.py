"""Table 1 and the hard stop are stated once: examples/lab/table1.in holds Table 1 for the
scenes and the engine, engine.hard_stop_strain is the one Python statement of the hard stop."""

import os
import re
import unittest

from softbond import engine as sb
from softbond import envelope, repo, reproduce

LAB = repo.LAB


def scene_variables(path):
    """Names of the `variable NAME index VALUE` lines of a scene file."""
    with open(path) as f:
        return [m.group(1) for m in re.finditer(r"^variable\s+(\S+)\s+index\s", f.read(), re.M)]


class Table1IsStatedOnce(unittest.TestCase):
    def test_the_engine_reads_table1_from_the_scenes_snippet(self):
        self.assertEqual(sb.TABLE1, {"Ec": 20e9, "kappa": 4.0, "mu": 0.5, "Eb": 20e9,
                                     "kappab": 4.0, "sigma": 15e6, "sigsd": 1.5e6,
                                     "tau": 320e6, "tausd": 32e6, "chi": 6.67, "rho": 2630})

    def test_integer_literals_stay_integers_as_job_identities_hold_them(self):
        self.assertIs(type(sb.TABLE1["rho"]), int)
        self.assertIs(type(sb.TABLE1["Ec"]), float)

    def test_material_in_includes_table1_and_defines_none_of_its_variables(self):
        with open(os.path.join(LAB, "material.in")) as f:
            text = f.read()
        self.assertIn("include         ${labdir}/table1.in", text)
        self.assertFalse(set(scene_variables(os.path.join(LAB, "material.in"))) & set(sb.TABLE1))
        self.assertEqual(scene_variables(sb.TABLE1_SNIPPET), list(sb.TABLE1))


class HardStop(unittest.TestCase):
    # test.json of fix softbond/labtest prints max_strain with 15 significant digits
    PRINTED = 1e-14

    def test_the_scene_rule_is_the_one_material_in_states(self):
        with open(os.path.join(LAB, "material.in")) as f:
            self.assertIn("max(maxbase, failmult x sigma (1 + chi) / Eb, failmult x tau "
                          "kappab / Eb)", f.read())

    def test_the_scene_rule_gives_the_stop_the_scenes_recorded_on_table1(self):
        t = sb.TABLE1
        stop = sb.hard_stop_strain(0.02, t["sigma"], t["chi"], t["Eb"], 3.0, t["tau"], t["kappab"])
        self.assertAlmostEqual(stop, 0.192, delta=0.192 * self.PRINTED)  # beam, scb test.json

    def test_the_scene_rule_gives_the_stop_the_scenes_recorded_on_the_calibrated_material(self):
        stop = sb.hard_stop_strain(0.02, 9.286e6, 13.74, 26.7e9, 3.0, 198.1e6, 2.853)
        self.assertAlmostEqual(stop, 0.0635032921348315, delta=0.0636 * self.PRINTED)

    def test_the_drivers_stop_is_the_tensile_term_at_least_the_base(self):
        t = sb.TABLE1
        tensile = 3.0 * t["sigma"] * (1.0 + t["chi"]) / t["Eb"]  # 0.017
        self.assertAlmostEqual(sb.material_hard_stop({}, 0.01), tensile, delta=1e-17)
        self.assertEqual(sb.material_hard_stop({}, 0.03), 0.03)
        self.assertAlmostEqual(sb.material_hard_stop({"chi": 100}, 0.03),
                               3.0 * 15e6 * 101.0 / 20e9, delta=1e-16)

    def test_every_driver_uses_the_one_rule(self):
        v = {"chi": 50, "sigma": 10e6, "Eb": 25e9}
        self.assertEqual(reproduce.max_strains(v), (sb.material_hard_stop(v, 0.03),
                                                    sb.material_hard_stop(v, 0.01)))
        self.assertEqual(envelope.max_strain(v, "uts"), sb.material_hard_stop(v, 0.01))
        self.assertEqual(envelope.max_strain(v, "triaxial", 100.0),
                         max(sb.material_hard_stop(v, 0.03), 0.05))


if __name__ == "__main__":
    unittest.main()
