"""Shared helpers of the study-driver tests: run a driver, read its results.csv."""

import csv
import os
import subprocess
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_driver(command, args, timeout=900):
    """Runs `command` (a repository path and its first arguments, e.g. "bin/softbond
    envelope") with args; returns (exit code, stdout + stderr)."""
    words = command.split()
    proc = subprocess.run([os.path.join(REPO, words[0])] + words[1:] + args, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
    return proc.returncode, proc.stdout


def assert_refused(test, command, cases, prefix="", timeout=900):
    """For each (args, message) of cases: `command` with args exits with code 2 and prints
    prefix + message."""
    for args, message in cases:
        with test.subTest(args=args):
            rc, text = run_driver(command, list(args), timeout=timeout)
            test.assertEqual(rc, 2, (args, text))
            test.assertIn(prefix + message, text)


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def num(row, key):
    return float(row[key]) if row.get(key) not in (None, "") else None


def temp_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)
