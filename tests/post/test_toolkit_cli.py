"""bin/softbond: the one command line of the toolkit, its subcommand table, and the cache keys
the study engine files results under."""

import os
import subprocess
import unittest

from softbond import cli
from softbond import engine as sb

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLKIT = os.path.join(REPO, "bin", "softbond")
# The older script names, each a wrapper of one subcommand.
WRAPPERS = {"examples/genesis/make-sample": "sample", "post/analyze-run": "analyze",
            "post/table3": "table3", "examples/calibrate/run": "calibrate",
            "examples/reproduce/run": "reproduce", "examples/accuracy-cost/run": "accuracy-cost",
            "examples/genesis/attribution": "attribution", "examples/envelope/run": "envelope",
            "examples/toughness/run": "toughness", "examples/benchmark/run": "benchmark",
            "examples/scale/run": "scale", "examples/berea/table2": "table2"}
# Subcommands whose --help needs pvbatch (render passes --help to the ParaView script).
NEEDS_PARAVIEW = {"render"}


def toolkit(*args, timeout=120):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # as a user runs it
    proc = subprocess.run([TOOLKIT] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, env=env,
                          timeout=timeout)
    return proc.returncode, proc.stdout, proc.stderr


class CommandLine(unittest.TestCase):
    def test_without_a_subcommand_prints_every_subcommand_and_exits_2(self):
        rc, out, _ = toolkit()
        self.assertEqual(rc, 2)
        for name in cli.SUBCOMMANDS:
            self.assertIn(name, out)

    def test_help_exits_0(self):
        rc, out, _ = toolkit("--help")
        self.assertEqual(rc, 0)
        self.assertIn("usage: softbond SUBCOMMAND", out)

    def test_an_unknown_subcommand_is_named_with_the_accepted_ones(self):
        rc, _, err = toolkit("calibrat")
        self.assertEqual(rc, 2)
        self.assertIn("'calibrat' is not accepted", err)
        self.assertIn("calibrate", err)

    def test_every_subcommand_has_help_under_its_own_name(self):
        for name in cli.SUBCOMMANDS:
            if name in NEEDS_PARAVIEW:
                continue
            with self.subTest(subcommand=name):
                rc, out, err = toolkit(name, "--help")
                self.assertEqual(rc, 0, err)
                self.assertIn("softbond %s" % name, out + err)

    def test_the_older_script_names_run_their_subcommand(self):
        for path, name in WRAPPERS.items():
            with self.subTest(script=path):
                proc = subprocess.run([os.path.join(REPO, path), "--help"],
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                      universal_newlines=True, timeout=120)
                self.assertEqual(proc.returncode, 0, proc.stdout)
                self.assertIn("usage: softbond %s" % name, proc.stdout)

    def test_every_subcommand_module_has_a_main(self):
        import importlib
        for name, sub in cli.SUBCOMMANDS.items():
            with self.subTest(subcommand=name):
                module = importlib.import_module("softbond." + sub.module)
                self.assertTrue(callable(getattr(module, "main", None)))


class CacheKeys(unittest.TestCase):
    """A study finds its finished tests by these keys: a change of the key rule would make
    every cached specimen and run of every study run again.  Pinned values: the keys of the
    committed envelope study (examples/envelope/results)."""

    def test_the_quick_seed_1_cylinder_keeps_its_cache_name(self):
        self.assertEqual(sb.Sample("quick", 1).name(), "quick-cylinder-s1-30585084")

    def test_a_triaxial_job_keeps_its_key(self):
        v = dict(sb.BASELINE_VARS, confining=10e6, maxstrain=0.03)
        self.assertEqual(sb.Job("triaxial", sb.Sample("quick", 1), v).key,
                         "triaxial-6bceeb7dae")

    def test_the_key_does_not_depend_on_the_order_of_the_variables(self):
        a = sb.Job("ucs", sb.Sample("tiny", 2), {"chi": 1.0, "rate": 2})
        b = sb.Job("ucs", sb.Sample("tiny", 2), {"rate": 2, "chi": 1.0})
        self.assertEqual(a.key, b.key)

    def test_the_point_and_label_are_not_part_of_the_key(self):
        a = sb.Job("ucs", sb.Sample("tiny", 2), {}, point={"x": 1}, label="a")
        b = sb.Job("ucs", sb.Sample("tiny", 2), {}, point={"x": 2}, label="b")
        self.assertEqual(a.key, b.key)

    def test_an_unknown_test_is_refused_naming_the_accepted_ones(self):
        with self.assertRaises(sb.StudyError) as e:
            sb.Job("ucss", sb.Sample("tiny", 1))
        self.assertIn("ucss", str(e.exception))
        self.assertIn("triaxial", str(e.exception))


if __name__ == "__main__":
    unittest.main()
