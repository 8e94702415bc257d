"""The toolkit's point-contact stiffness (softbond.point_contact) is the C++ model's.

The simulation's rule is contact_models/physics/point_contact.h; tests/unit/
point_contact_values.cpp prints its ball-ball and ball-wall stiffnesses for given radii,
and this test compares them with the Python functions over radius ratios 1 to 10, both
orders of the two radii and moduli from 1e8 to 1e12 Pa.  CTest gives the program's path in
SOFTBOND_POINT_CONTACT_VALUES; run by hand, build/tests/unit/point_contact_values is used."""

import os
import subprocess
import unittest

from softbond import point_contact

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROGRAM = os.environ.get("SOFTBOND_POINT_CONTACT_VALUES",
                         os.path.join(REPO, "build", "tests", "unit", "point_contact_values"))
# (R1 [m], R2 [m], E_c [Pa]): the genesis defaults rmin, rmax and E_c; equal radii; a radius
# ratio of 10 in both orders; a soft and a stiff modulus.
CASES = ((0.8e-3, 1.328e-3, 20e9), (1.328e-3, 0.8e-3, 20e9), (1.0e-3, 1.0e-3, 20e9),
         (1.0e-4, 1.0e-3, 1e9), (1.0e-3, 1.0e-4, 1e9), (2.5e-3, 0.9e-3, 1e8),
         (0.5e-3, 0.6e-3, 1e12))
# Both sides round 3-4 products and quotients in a different order (pi r^2 E / r against
# pi r E for a wall), each rounding at most 2^-53 = 1.1e-16 relative: 1e-15 covers them, and
# any other rule (max radius, centre distance, a factor) differs by more than 1e-3.
REL_TOL = 1e-15


def header_values():
    """[(kn ball-ball, kn ball-wall of R1)] [N/m] from physics/point_contact.h."""
    if not os.access(PROGRAM, os.X_OK):
        raise AssertionError("%s is not built: cmake --build build --target point_contact_values"
                             % PROGRAM)
    args = [repr(v) for case in CASES for v in case]
    text = subprocess.run([PROGRAM] + args, stdout=subprocess.PIPE, check=True,
                          universal_newlines=True).stdout
    return [tuple(float(v) for v in line.split()) for line in text.splitlines()]


class PointContactStiffnessIsTheHeaders(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.values = header_values()

    def test_ball_ball_stiffness_equals_the_headers_for_every_radius_pair(self):
        self.assertEqual(len(self.values), len(CASES))
        for (r1, r2, modulus), (kn_header, _) in zip(CASES, self.values):
            kn = point_contact.kn_ball_ball(r1, r2, modulus)
            self.assertLessEqual(abs(kn - kn_header), REL_TOL * kn_header, (r1, r2, modulus))

    def test_ball_wall_stiffness_equals_the_headers_for_every_radius(self):
        for (r1, _, modulus), (_, kn_header) in zip(CASES, self.values):
            kn = point_contact.kn_ball_wall(r1, modulus)
            self.assertLessEqual(abs(kn - kn_header), REL_TOL * kn_header, (r1, modulus))

    def test_ball_ball_stiffness_is_pi_min_radius_squared_modulus_over_radius_sum(self):
        # closed form for R1 = 1 mm, R2 = 1.5 mm, E_c = 20 GPa: pi 1e-6 20e9 / 2.5e-3 N/m
        kn = point_contact.kn_ball_ball(1.0e-3, 1.5e-3, 20e9)
        self.assertAlmostEqual(kn / (3.141592653589793 * 8e6), 1.0, delta=REL_TOL)


if __name__ == "__main__":
    unittest.main()
