"""softbond benchmark (examples/benchmark/run) on the small packing of --cells 4 (4 x 4^3 = 256
spheres, genesis a few seconds): the BENCH and MEDIAN lines parse, their times are positive and
their per-step figures are the loop time over steps and bonds, the bond count is that of the
packing's pairs within the installation gap (counted here from the data file), no bond breaks,
the packing is cached, and bad arguments stop naming the option, the value and the range.
A correctness run, not a timing: 20 steps say nothing about the cost."""

import hashlib
import math
import os
import shutil
import unittest

from study_helpers import REPO, assert_refused, run_driver, temp_dir

DRIVER = "examples/benchmark/run"
EXE = os.environ.get("SOFTBOND_EXECUTABLE", os.path.join(REPO, "build", "liggghts-softbond"))
CELLS = 4
STEPS = 20


def fields(line):
    return dict(w.split("=", 1) for w in line.split()[1:] if "=" in w)


def lines_of(text, kind):
    return {fields(line)["name"]: fields(line) for line in text.splitlines()
            if line.startswith(kind + " ")}


def read_packing(path):
    """(box lengths x, y, [(radius, x, y, z)]) of a LIGGGHTS write_data file (atom_style
    granular: id type diameter density x y z ix iy iz)."""
    box, atoms, section = {}, [], None
    with open(path) as f:
        for line in f:
            w = line.split()
            if len(w) == 4 and w[2] in ("xlo", "ylo"):
                box[w[2][0]] = float(w[1]) - float(w[0])
            elif line.strip() in ("Atoms", "Velocities"):
                section = line.strip()
            elif section == "Atoms" and len(w) >= 7:
                atoms.append((0.5 * float(w[2]), float(w[4]), float(w[5]), float(w[6])))
    return box["x"], box["y"], atoms


def pairs_within_gap(path, gap):
    """Pairs with d - R1 - R2 <= gap (R1 + R2) / 2 (fix softbond/install's criterion), the box
    periodic in x and y and bounded in z as bench.in reads it."""
    lx, ly, atoms = read_packing(path)
    count = 0
    for i, (ri, xi, yi, zi) in enumerate(atoms):
        for rj, xj, yj, zj in atoms[i + 1:]:
            dx, dy = xi - xj, yi - yj
            dx -= lx * round(dx / lx)
            dy -= ly * round(dy / ly)
            d = math.sqrt(dx * dx + dy * dy + (zi - zj) ** 2)
            count += d - ri - rj <= gap * (ri + rj) / 2
    return count


class BenchmarkOnASmallPacking(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = temp_dir("benchmark-")
        cls.cache = os.path.join(cls.tmp, "cache")
        cls.out = os.path.join(cls.tmp, "out")
        cls.rc, cls.text = run_driver(DRIVER, [
            "--configs", "stock-hooke softbond-full", "--repeats", "2", "--np", "1",
            "--steps", str(STEPS), "--warm", "5", "--exe", EXE, "--cells", str(CELLS),
            "--out", cls.out, "--cache", cls.cache], timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def packing(self):
        data = [f for f in os.listdir(self.cache) if f.endswith("-cells%d.data" % CELLS)]
        self.assertEqual(len(data), 1, os.listdir(self.cache))
        return os.path.join(self.cache, data[0][:-len(".data")])

    def test_bench_lines_parse_with_positive_times(self):
        self.assertEqual(self.rc, 0, self.text)
        bench = lines_of(self.text, "BENCH")
        self.assertEqual(sorted(bench), ["softbond-full", "stock-hooke"])
        for name, f in bench.items():
            self.assertEqual(int(f["np"]), 1)
            self.assertEqual(int(f["particles"]), 4 * CELLS ** 3, name)  # FCC: 4 per cell
            self.assertEqual(int(f["steps"]), STEPS, name)
            for key in ("loop_s", "ns_per_particle_step", "ns_per_bond_step"):
                self.assertGreater(float(f[key]), 0.0, (name, key))
            self.assertTrue(0.0 <= float(f["pair_pct"]) <= 100.0, f)

    def test_per_step_figures_are_the_loop_time_over_steps_and_bonds(self):
        for name, f in lines_of(self.text, "BENCH").items():
            loop, steps = float(f["loop_s"]), int(f["steps"])
            for key, count in (("ns_per_particle_step", "particles"),
                               ("ns_per_bond_step", "bonds")):
                want = 1e9 * loop / (steps * int(f[count]))
                # loop_s is printed with 4 significant digits (relative 5e-4), the ns with one
                # decimal (0.05 absolute)
                self.assertAlmostEqual(float(f[key]), want, delta=6e-4 * want + 0.05,
                                       msg=(name, key))

    def test_bond_count_is_that_of_the_packing(self):
        full = lines_of(self.text, "BENCH")["softbond-full"]
        pack = self.packing()
        with open(pack + ".genesis") as f:
            dilation = float(f.read().split(" dilation ")[1].split()[0])
        gap = float("%.4f" % max(3.0 * (dilation - 1.0), 1e-3))  # examples/benchmark/README.md
        self.assertEqual(int(full["bonds"]), pairs_within_gap(pack + ".data", gap))
        self.assertIn("bond gap factor %.4f" % gap, self.text)

    def test_no_bond_breaks_and_stock_counts_neighbour_pairs(self):
        median = lines_of(self.text, "MEDIAN")
        bench = lines_of(self.text, "BENCH")
        self.assertEqual(median["softbond-full"]["intact_after"], bench["softbond-full"]["bonds"])
        self.assertEqual(median["softbond-full"]["broke"], "no")
        self.assertEqual(median["stock-hooke"]["neighbours"], bench["stock-hooke"]["bonds"])
        self.assertEqual(int(median["softbond-full"]["repeats"]), 2)

    def test_ratio_to_stock_is_the_quotient_of_the_printed_figures(self):
        bench = lines_of(self.text, "BENCH")
        ratio = lines_of(self.text, "RATIO-STOCK")["softbond-full"]
        want = (float(bench["softbond-full"]["ns_per_particle_step"])
                / float(bench["stock-hooke"]["ns_per_particle_step"]))
        self.assertAlmostEqual(float(ratio["particle_step_over_stock"]), want, delta=0.005)  # %.2f

    def test_outputs_and_private_copy_are_written(self):
        for name in ("runs.txt", "summary.txt", "table.md", "machine.txt", "liggghts-softbond"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        with open(os.path.join(self.out, "runs.txt")) as f:
            self.assertEqual(len([l for l in f if not l.startswith("#")]), 4)  # 2 configs x 2
        with open(os.path.join(self.out, "machine.txt")) as f:
            machine = dict(line.rstrip("\n").partition(" ")[::2] for line in f)
        keys = list(machine)
        # the timed binary is a private copy of --exe: same bytes
        for path in (EXE, os.path.join(self.out, "liggghts-softbond")):
            with open(path, "rb") as f:
                self.assertEqual(hashlib.sha256(f.read()).hexdigest()[:16],
                                 machine["softbond_binary_sha256"], path)
        for key in ("date", "nproc", "git", "softbond_binary_sha256", "stock_binary",
                    "loadavg_end"):
            self.assertIn(key, keys)
        with open(os.path.join(self.out, "table.md")) as f:
            self.assertEqual(sum(1 for l in f if l.startswith("| softbond-full | 1 |")), 1)

    def test_packing_is_made_once_and_cached(self):
        self.assertIn("== genesis", self.text)
        rc, text = run_driver(DRIVER, [
            "--configs", "softbond-full", "--repeats", "1", "--np", "1", "--steps", "5",
            "--warm", "0", "--exe", EXE, "--cells", str(CELLS), "--cache", self.cache,
            "--out", os.path.join(self.tmp, "again")])
        self.assertEqual(rc, 0, text)
        self.assertNotIn("== genesis", text)
        self.assertEqual(lines_of(text, "BENCH")["softbond-full"]["bonds"],
                         lines_of(self.text, "BENCH")["softbond-full"]["bonds"])


class BenchmarkRejectsBadArguments(unittest.TestCase):
    def test_bad_arguments_stop_naming_option_value_and_range(self):
        cores = os.cpu_count() or 1
        cases = ((["--repeats", "0"], "--repeats 0 is not accepted; accepted: an integer >= 1"),
                 (["--steps", "x"], "--steps x is not accepted; accepted: an integer >= 1"),
                 (["--warm", "-1"], "--warm -1 is not accepted; accepted: an integer >= 0"),
                 (["--np", str(cores + 1)], "--np %d is not accepted; accepted: an integer in "
                  "[1, %d]" % (cores + 1, cores)),
                 (["--configs", "softbond-full softbond-nosuch"],
                  "--configs: softbond-nosuch is not accepted; accepted: stock-hooke"),
                 (["--instructions", "-3"], "--instructions -3 is not accepted"),
                 (["--cells", "2"], "--cells 2 is not accepted; accepted: an integer in [3, 16]"),
                 (["--exe", "/nonexistent/liggghts"], "--exe /nonexistent/liggghts is not "
                  "accepted; accepted: an executable file"),
                 (["--against", EXE, "--peers"], "--against times two builds only"),
                 (["--no-such-option"], "unrecognized arguments: --no-such-option"))
        assert_refused(self, DRIVER, cases, "softbond benchmark: error: ")


if __name__ == "__main__":
    unittest.main()
