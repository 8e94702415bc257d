"""Ctrl-C on the Python drivers (post/softbond/interrupts.py): SIGINT sent to
the driver alone (not to its process group, so the driver itself must stop its
children) ends it with exit code 130 and one line, no traceback and no FAILED
line; every process it started is gone; a study driver resumes with the same
command."""

import glob
import os
import signal
import subprocess
import time
import unittest

from study_helpers import REPO, temp_dir

EXE = os.environ.get("SOFTBOND_EXECUTABLE", os.path.join(REPO, "build", "liggghts-softbond"))


def children(pid):
    """PIDs of all descendants of pid, from /proc/*/stat."""
    parent = {}
    for stat in glob.glob("/proc/[0-9]*/stat"):
        try:
            with open(stat) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            parent[int(stat.split("/")[2])] = int(fields[1])
        except (OSError, IndexError, ValueError):
            pass
    found, frontier = set(), {pid}
    while frontier:
        frontier = {p for p, pp in parent.items() if pp in frontier} - found
        found |= frontier
    return found


def cmdline(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            return f.read().replace(b"\0", b" ").decode("utf-8", "replace")
    except OSError:
        return ""


def alive(pid):
    """True unless pid has exited (a zombie has exited)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def interrupt_when(cmd, running, timeout=600):
    """Starts cmd, waits until one of its descendants' command lines contains
    `running`, sends SIGINT to cmd's process only; returns (exit code, output,
    the descendants seen)."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True, errors="replace")
    seen, t0 = set(), time.time()
    while time.time() - t0 < timeout and proc.poll() is None:
        kids = children(proc.pid)
        seen |= kids
        if any(running in cmdline(k) for k in kids):
            break
        time.sleep(0.2)
    else:
        proc.kill()
        raise AssertionError("no descendant running %r: %s" % (running, proc.communicate()[0]))
    time.sleep(1.0)  # let the run get going
    seen |= children(proc.pid)
    proc.send_signal(signal.SIGINT)
    out = proc.communicate(timeout=120)[0]
    return proc.returncode, out, seen


class InterruptedDriversStopCleanly(unittest.TestCase):
    def assert_clean_stop(self, rc, out, seen, line):
        self.assertEqual(rc, 130, out)
        self.assertIn(line, out.splitlines(), out)
        self.assertNotIn("Traceback", out)
        self.assertNotIn("FAILED", out)
        time.sleep(1.0)  # terminated children are reaped by their parents or init
        self.assertEqual([p for p in seen if alive(p)], [],
                         [cmdline(p) for p in seen if alive(p)])

    def test_make_sample_stops_its_liggghts_run(self):
        out_dir = os.path.join(temp_dir("interrupt-genesis-"), "sample")
        cmd = [os.path.join(REPO, "bin", "softbond"), "sample", "--shape", "cylinder",
               "--diameter", "0.012", "--height", "0.024", "--seed", "1", "--out", out_dir,
               "--exe", EXE]
        rc, out, seen = interrupt_when(cmd, "genesis.in")
        self.assert_clean_stop(rc, out, seen, "interrupted")

    def test_benchmark_stops_its_two_rank_run(self):
        tmp = temp_dir("interrupt-benchmark-")
        cmd = [os.path.join(REPO, "examples", "benchmark", "run"), "--configs", "softbond-full",
               "--repeats", "1", "--np", "2", "--steps", "100000000", "--warm", "0",
               "--exe", EXE, "--cells", "4", "--out", os.path.join(tmp, "out"),
               "--cache", os.path.join(tmp, "cache")]
        rc, out, seen = interrupt_when(cmd, "bench.in")
        self.assert_clean_stop(rc, out, seen, "interrupted")

    def test_lab_run_stops_both_scenes_and_writes_no_summary(self):
        out = os.path.join(temp_dir("interrupt-run-"), "out")
        cmd = [os.path.join(REPO, "bin", "softbond"), "run", "--diameter", "0.012",
               "--height", "0.024", "--no-render", "--out", out, "--exe", EXE]
        rc, text, seen = interrupt_when(cmd, "in.uts")
        self.assert_clean_stop(rc, text, seen, "interrupted")
        self.assertNotIn("run failed", text)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.json")), text)

    def test_study_driver_stops_its_runs_records_nothing_and_resumes(self):
        out = os.path.join(temp_dir("interrupt-reproduce-"), "study")  # samples: next to it
        cmd = [os.path.join(REPO, "bin", "softbond"), "reproduce", "--study", "table3",
               "--chi", "6.67", "--scale", "tiny", "--seeds", "1", "--jobs", "2", "--out", out]
        resume = "interrupted; run the same command to resume"
        # during genesis (the engine -> make-sample -> LIGGGHTS)
        rc, text, seen = interrupt_when(cmd, "genesis.in")
        self.assert_clean_stop(rc, text, seen, resume)
        # during the lab runs
        rc, text, seen = interrupt_when(cmd, "in.u")
        self.assert_clean_stop(rc, text, seen, resume)
        runs = glob.glob(os.path.join(out, "runs", "*"))
        self.assertTrue(runs, text)
        self.assertEqual(glob.glob(os.path.join(out, "runs", "*", "failed.json")), [])
        self.assertEqual(glob.glob(os.path.join(out, "runs", "*", "result.json")), [])
        # the same command resumes and finishes
        done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, errors="replace", timeout=900)
        self.assertEqual(done.returncode, 0, done.stdout)
        self.assertEqual(len(glob.glob(os.path.join(out, "runs", "*",
                                                    "result.json"))), 2, done.stdout)


if __name__ == "__main__":
    unittest.main()
