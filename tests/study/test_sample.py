"""`softbond sample` (examples/genesis/make-sample): bad arguments and a tiny genesis.

Bad arguments stop the run with exit code 2 before anything is written, with a message
naming the option, the value and the accepted range.  The tiny genesis is a 12 x 24 mm
cylinder, seed 1, default radii U[0.8, 1.328] mm and porosity 0.36 (about 330 spheres,
a few seconds); it runs twice, into two directories, to show that the same seed gives
the same sample."""

import filecmp
import json
import math
import os
import unittest

from study_helpers import run_driver, temp_dir

SAMPLE = "bin/softbond sample"
TINY = ["--shape", "cylinder", "--diameter", "0.012", "--height", "0.024", "--seed", "1"]
RMIN_M, RMAX_M, POROSITY = 0.8e-3, 1.328e-3, 0.36   # the genesis defaults
TIME_KEYS = ("runtime_s", "genesis_runtime_s")        # wall times: the only keys that vary


def make_sample(args, out):
    """Runs `softbond sample ARGS --out OUT`; returns (exit code, screen)."""
    return run_driver(SAMPLE, args + ["--out", out], timeout=600)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def radius_moment(k):
    """E[R^k] of R ~ U[RMIN_M, RMAX_M] [m^k]."""
    return (RMAX_M ** (k + 1) - RMIN_M ** (k + 1)) / ((k + 1) * (RMAX_M - RMIN_M))


def expected_particle_count(vessel_volume_m3):
    """(mean, standard deviation) of the number of radii drawn until their sphere volume
    reaches (1 - porosity) V: the first passage of a sum of independent sphere volumes
    (renewal theory: mean T/mu + (1 + cv^2)/2, variance T sigma^2 / mu^3)."""
    mu = 4.0 / 3.0 * math.pi * radius_moment(3)
    sigma = 4.0 / 3.0 * math.pi * math.sqrt(radius_moment(6) - radius_moment(3) ** 2)
    target = (1.0 - POROSITY) * vessel_volume_m3
    cv = sigma / mu
    return target / mu + 0.5 * (1.0 + cv * cv), cv * math.sqrt(target / mu)


class SampleRejectsBadArguments(unittest.TestCase):
    def assert_rejected(self, args, message):
        out = os.path.join(temp_dir("sample-bad-"), "sample")
        rc, text = make_sample(args, out)
        self.assertEqual(rc, 2, text)
        self.assertIn(message, text)
        self.assertFalse(os.path.exists(out), "a rejected run wrote %s" % out)

    def test_negative_diameter_is_rejected_naming_the_accepted_range(self):
        # the smallest accepted vessel dimension is 4 rmax = 5.312 mm
        args = ["--shape", "cylinder", "--diameter", "-0.012", "--height", "0.024", "--seed", "1"]
        self.assert_rejected(args, "--diameter -0.012 is outside the accepted range "
                                   "[0.005312, 10]")

    def test_unknown_shape_is_rejected_naming_the_accepted_shapes(self):
        args = ["--shape", "sphere", "--diameter", "0.012", "--seed", "1"]
        self.assert_rejected(args, "--shape sphere is not accepted; accepted values: "
                                   "cylinder | disc | prism")

    def test_porosity_outside_the_accepted_range_is_rejected(self):
        for porosity in ("0", "1", "-0.1", "1.5", "0.9", "0.2"):
            with self.subTest(porosity=porosity):
                self.assert_rejected(TINY + ["--porosity", porosity],
                                     "--porosity %s is outside the accepted range [0.25, 0.7]"
                                     % porosity)

    def test_missing_out_is_rejected_naming_the_option(self):
        rc, text = run_driver(SAMPLE, TINY, timeout=60)
        self.assertEqual(rc, 2, text)
        self.assertIn("softbond sample: error: the following arguments are required: --out", text)


class TinyGenesis(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        root = temp_dir("sample-tiny-")
        cls.dirs = [os.path.join(root, name) for name in ("first", "second")]
        cls.runs = [make_sample(TINY, d) for d in cls.dirs]
        cls.docs = [read_json(os.path.join(d, "sample.json")) for d in cls.dirs]

    def test_genesis_succeeds(self):
        for rc, text in self.runs:
            self.assertEqual(rc, 0, text)

    def test_sample_json_reports_the_asked_size(self):
        doc = self.docs[0]
        self.assertEqual((doc["shape"], doc["diameter_m"], doc["height_m"]),
                         ("cylinder", 0.012, 0.024))
        self.assertEqual(doc["vessel_volume_m3"], math.pi * 0.006 ** 2 * 0.024)

    def test_particle_count_is_that_of_the_radii_drawn_for_the_vessel(self):
        # Radii are drawn until their sphere volume reaches (1 - porosity) V and every
        # particle is kept (no --carve): 324.9 +- 7.4 for this vessel (seed 1 draws 330), so
        # 4 standard deviations (a band a seed leaves with probability 6e-5) hold any
        # seed's count, and a count for a wrong volume (another porosity or size) does not.
        doc = self.docs[0]
        mean, sd = expected_particle_count(doc["vessel_volume_m3"])
        self.assertEqual(doc["n_particles"], doc["n_particles_genesis"])
        self.assertLessEqual(abs(doc["n_particles"] - mean), 4.0 * sd,
                             "%d particles, expected %.1f +- %.1f" % (doc["n_particles"],
                                                                      mean, sd))

    def test_same_seed_gives_an_identical_sample(self):
        first, second = (os.path.join(d, "sample.data") for d in self.dirs)
        self.assertTrue(filecmp.cmp(first, second, shallow=False))
        a, b = ({k: v for k, v in doc.items() if k not in TIME_KEYS} for doc in self.docs)
        self.assertEqual(a, b)


if __name__ == "__main__":
    unittest.main()
