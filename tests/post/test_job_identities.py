"""The drivers' job identities, pinned: the tests a study runs (scene, sample, variables
including the hard stop `maxstrain`) keep their identity, so the committed studies' run
directories stay valid.  tests/post/pinned/job_keys.json holds the keys in the order the
drivers list them; `write_pins()` rewrites it after a deliberate change of a grid."""

import json
import os
import types
import unittest

from softbond import calibrate, envelope, reproduce, toughness

PINNED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pinned", "job_keys.json")


class Ran(Exception):
    """Raised by the stand-in study of calibrate: the jobs were made, nothing runs."""


def calibrate_keys(argv):
    a = calibrate.parse_args(argv)
    made = []

    def run(jobs, describe):
        made.extend(jobs)
        raise Ran()
    try:
        calibrate.evaluate(types.SimpleNamespace(run=run), a,
                           {"Ec": 20e9, "kappa": 4.0, "sigma": 15e6, "chi": 6.67})
    except Ran:
        pass
    return [j.key for j in made]


def driver_keys():
    """{driver and arguments: [job keys]} of the committed studies' command lines."""
    return {
        "reproduce --study all --seeds 2": [
            j.key for j in reproduce.jobs_for(reproduce.parse_args(["--study", "all"]))],
        "envelope --study all --seeds 2": [
            j.key for j in envelope.jobs_for(envelope.parse_args(["--study", "all"]))],
        "toughness --seeds 2": [
            j.key for j in toughness.jobs_for(toughness.parse_args(["--seeds", "2"]))],
        "calibrate --E --nu --ucs --uts (Table 1 start)": calibrate_keys(
            ["--E", "17.27e9", "--nu", "0.30", "--ucs", "87.16e6", "--uts", "6.90e6"]),
    }


def write_pins():
    with open(PINNED, "w") as f:
        json.dump(driver_keys(), f, indent=1, sort_keys=True)
        f.write("\n")


class JobIdentitiesArePinned(unittest.TestCase):
    def test_every_driver_lists_the_pinned_jobs(self):
        with open(PINNED) as f:
            pinned = json.load(f)
        keys = driver_keys()
        self.assertEqual(sorted(keys), sorted(pinned))
        for name in pinned:
            self.assertEqual(keys[name], pinned[name], name)


if __name__ == "__main__":
    unittest.main()
