"""`softbond run` (post/softbond/labrun.py) on a tiny cylinder, D = 12 mm, H = 24 mm: the
genesis, uniaxial compression and direct tension side by side, the analysis; summary.json
holds examples/berea/run-quick's keys in its order, positive strengths that are the scenes'
own peaks, and the ratio of the two; --resume keeps finished tests; bad arguments stop with
exit code 2, naming the option and the value, before anything is run."""

import json
import os
import re
import subprocess
import unittest

from study_helpers import REPO, temp_dir

EXE = os.environ.get("SOFTBOND_EXECUTABLE", os.path.join(REPO, "build", "liggghts-softbond"))
TOOLKIT = os.path.join(REPO, "bin", "softbond")
TINY = ["--diameter", "0.012", "--height", "0.024", "--preset", "fast", "--no-render"]
# The keys of run-quick's summary.json, in its order (table2 and the docs read them).
SUMMARY_KEYS = [
    "ucs_mpa", "uts_mpa", "ratio", "reached_peak", "stop_reason", "preset", "material_file",
    "young_gpa", "poisson", "eta_sc_pct", "eta_st_pct", "young_fit_gpa", "poisson_fit",
    "young_tension_gpa", "ucs_peak_strain", "uts_peak_strain", "reached_80_post_peak",
    "n_cracks_80_ucs", "n_cracks_80_uts", "strain_rate_ucs_per_s", "strain_rate_uts_per_s",
    "damping_alpha", "timestep_s", "diameter_m", "height_m", "n_particles", "porosity",
    "n_bonds", "n_bonds_broken_before_loading", "runtime_genesis_s", "runtime_tests_s",
    "runtime_post_s"]


def softbond_run(args, timeout=900):
    """(exit code, stdout, stderr) of `bin/softbond run ARGS --exe EXE`."""
    proc = subprocess.run([TOOLKIT, "run"] + args + ["--exe", EXE], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, timeout=timeout)
    return proc.returncode, proc.stdout, proc.stderr


def read_json(path):
    with open(path) as f:
        return json.load(f)


def lab_done_peak_pa(stdout, test):
    """The peak stress the scene itself printed on its LAB_DONE line [Pa]."""
    found = re.search(r"^LAB_DONE test %s .*? peak_pa (\S+)" % test, stdout, re.M)
    return float(found.group(1)) if found else None


class RunOfTheTinyUcsUtsPair(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(temp_dir("softbond-run-"), "out")
        cls.rc, cls.stdout, cls.stderr = softbond_run(TINY + ["--out", cls.out])
        cls.summary = read_json(os.path.join(cls.out, "summary.json")) if cls.rc == 0 else {}

    def test_exits_zero_with_the_run_quick_layout_and_progress_lines(self):
        self.assertEqual(self.rc, 0, self.stderr[-3000:])
        for path in ("sample/sample.json", "sample/spec.json", "ucs/stop.json",
                     "ucs/summary.json", "uts/stop.json", "uts/summary.json", "ucs.stderr",
                     "uts.stderr", "genesis.log"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, path)), path)
        stages = re.findall(r"^softbond run \[(\d)/4\] (\S+)", self.stdout, re.M)
        self.assertEqual(stages, [("1", "genesis"), ("2", "UCS"), ("3", "post-processing"),
                                  ("4", "summary")], self.stdout)

    def test_summary_holds_the_run_quick_keys_in_their_order(self):
        self.assertEqual(list(self.summary), SUMMARY_KEYS)
        self.assertEqual(self.summary["reached_peak"], {"ucs": True, "uts": True})
        self.assertEqual(self.summary["preset"], "fast")
        # the specimen is the one asked for: sample.json records the vessel's size
        self.assertEqual((self.summary["diameter_m"], self.summary["height_m"]), (0.012, 0.024))

    def test_strengths_are_positive_peaks_of_the_scenes_and_ratio_is_their_quotient(self):
        ucs, uts = self.summary["ucs_mpa"], self.summary["uts_mpa"]
        self.assertGreater(ucs, 0.0)
        self.assertGreater(uts, 0.0)
        # the same two floats divided: the stored ratio is exactly their quotient
        self.assertEqual(self.summary["ratio"], ucs / uts)
        # the scene prints its peak with 20 digits, the analysis reads it back from
        # stress_strain.csv rows of 15 significant digits: they agree to 1e-12
        for test, mpa in (("ucs", ucs), ("uts", uts)):
            self.assertAlmostEqual(mpa * 1e6 / lab_done_peak_pa(self.stdout, test), 1.0,
                                   delta=1e-12)

    def test_resume_keeps_finished_tests_and_the_sample(self):
        self.assertEqual(self.rc, 0, self.stderr[-3000:])
        # written by a scene only: unchanged when no scene runs again
        kept = [os.path.join(self.out, path) for path in ("ucs/stop.json", "uts/stop.json",
                                                          "ucs.stderr", "uts.stderr")]
        before = [os.stat(path).st_mtime_ns for path in kept]
        rc, stdout, stderr = softbond_run(TINY + ["--out", self.out, "--resume"], timeout=300)
        self.assertEqual(rc, 0, stderr[-3000:])
        self.assertIn("softbond run: using the cached sample", stdout)
        for test in ("ucs", "uts"):
            self.assertIn("softbond run: %s finished before, kept" % test, stdout)
        self.assertEqual([os.stat(path).st_mtime_ns for path in kept], before)
        again = read_json(os.path.join(self.out, "summary.json"))
        for key in SUMMARY_KEYS:
            if not key.startswith("runtime_"):
                self.assertEqual(again[key], self.summary[key], key)


class BadArgumentsStopBeforeAnythingRuns(unittest.TestCase):
    def refused(self, args, *expected):
        out = os.path.join(temp_dir("softbond-run-bad-"), "out")
        rc, stdout, stderr = softbond_run(args + ["--out", out], timeout=60)
        self.assertEqual(rc, 2, stdout + stderr)
        self.assertIn("softbond run: error:", stderr)
        for text in expected:
            self.assertIn(text, stderr)
        self.assertFalse(os.path.exists(out), "nothing is written before the arguments pass")

    def test_an_unknown_test_is_refused_naming_it(self):
        self.refused(["--tests", "ucs,shear"], "--tests ucs,shear", "'shear'", "brazilian")

    def test_a_negative_diameter_is_refused(self):
        self.refused(["--diameter", "-0.012"], "--diameter -0.012", "> 0 m")

    def test_an_unknown_preset_is_refused(self):
        self.refused(["--preset", "turbo"], "--preset turbo", "fast | standard | publication")

    def test_a_missing_material_file_is_refused(self):
        self.refused(["--material", "/no/such/material.in"], "--material /no/such/material.in",
                     "no such file")

    def test_a_confined_test_without_confining_stress_is_refused(self):
        self.refused(["--tests", "ucs,triaxial"], "triaxial needs --confining")

    def test_a_scene_variable_without_a_value_is_refused(self):
        self.refused(["--var", "maxsteps"], "--var maxsteps", "NAME=VALUE")


if __name__ == "__main__":
    unittest.main()
