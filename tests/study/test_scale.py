"""softbond scale (examples/scale/run): the summary of a synthetic output directory, whose
result.txt files, log and stress-strain curve hold round numbers, gives the SCALE, EFFICIENCY
and MEMORY values computed here by hand; a part still running gets its SCALE-PARTIAL line and
its relaxation time enters the 100k efficiency; bad arguments stop naming the option, the
value and what is accepted.  No LIGGGHTS run: the parts themselves take minutes to hours."""

import os
import shutil
import unittest

from study_helpers import assert_refused, run_driver, temp_dir

DRIVER = "examples/scale/run"
MIB = 2 ** 20


def result_txt(part, np, particles, bonds, loop_s, steps, relax_s, vmhwm_kb, done=""):
    return ("part %s\nnp %d\nrate_per_s 8\nparticles %d\nbonds %d\ntimestep_s 7.5e-08\n"
            "wall_s 99.0\nloop_s_steps %s %d\nrelax_loop_s %s\nvmhwm_kb %s\n"
            "exe_sha256 0123456789abcdef\nload_start 1.00 1.10 1.20\nload_end 2.00 2.10 2.20\n"
            "done %s\n" % (part, np, particles, bonds, loop_s, steps, relax_s,
                           "".join("%d " % v for v in vmhwm_kb), done))


# part: (np, particles, bonds, loop_s, steps, relax_loop_s, VmHWM per rank [kB])
PARTS = {
    "ucs100k-np2": (2, 100000, 300000, 1000, 40000, 21.0, (300000, 290000)),
    "ucs12k-np1": (1, 12500, 37500, 100, 40000, 4.0, (102400,)),
    "relax100k-np1": (1, 100000, 300000, 40, 2200, 36.0, (512000,)),
    "relax12k-np2": (2, 12500, 37500, 3, 2200, 2.5, (60000, 59000)),
}
PEAK_DONE = ("LAB_DONE test ucs reason post_peak step 40000 peak_pa 26200000 "
             "peak_strain 0.0158 stress_pa 2e7 strain 0.02")
# relax100k-np2 still running: 2000 relaxation steps in 20 s, then 100 loading steps in 2.5 s
PARTIAL_LOG = ("Loop time of 0.001 on 2 procs for 0 steps with 100000 atoms\n"
               "Loop time of 20 on 2 procs for 2000 steps with 100000 atoms\n"
               "Loop time of 2.5 on 2 procs for 100 steps with 100000 atoms\n")
PARTIAL_CSV = ("step,time_s,strain_axial,stress_axial_pa\n2000,0,0.0001,1000000\n"
               "2050,0,0.00015,3000000\n2100,0,0.0002,2000000\n")
BENCH5K = ("BENCH name=softbond-full np=1 particles=5324 bonds=15707 steps=2000 loop_s=3.2 "
           "ns_per_particle_step=300.5 ns_per_bond_step=101.9 pair_pct=20.9\n"
           "BENCH name=softbond-full np=2 particles=5324 bonds=15707 steps=2000 loop_s=2 "
           "ns_per_particle_step=187.8 ns_per_bond_step=63.7 pair_pct=30.0\n")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def synthetic_output(out):
    for part, (np, particles, bonds, loop, steps, relax, hwm) in PARTS.items():
        done = PEAK_DONE if part == "ucs12k-np1" else ""
        write(os.path.join(out, part, "result.txt"),
              result_txt(part, np, particles, bonds, loop, steps, relax, hwm, done))
    write(os.path.join(out, "relax100k-np2", "ucs", "log.lammps"), PARTIAL_LOG)
    write(os.path.join(out, "relax100k-np2", "ucs", "stress_strain.csv"), PARTIAL_CSV)
    write(os.path.join(out, "bench5k", "result.txt"), BENCH5K)


def fields(line):
    return dict(w.split("=", 1) for w in line.split()[1:] if "=" in w)


class ScaleSummaryOfASyntheticRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = temp_dir("scale-summary-")
        synthetic_output(cls.out)
        cls.rc, cls.text = run_driver(DRIVER, ["--summary", cls.out])
        cls.lines = cls.text.splitlines()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def line(self, start):
        found = [line for line in self.lines if line.startswith(start)]
        self.assertEqual(len(found), 1, (start, self.text))
        return fields(found[0])

    def assert_printed(self, value, want, decimals):
        # the summary prints `decimals` decimals: half a unit of the last one
        self.assertAlmostEqual(float(value), want, delta=0.5 * 10 ** -decimals + 1e-12)

    def test_strong_efficiency_of_both_cylinders_and_the_benchmark_packing(self):
        self.assertEqual(self.rc, 0, self.text)
        big = self.line("EFFICIENCY case=100k ")
        # the running relax100k-np2's 2000 relaxation steps (20 s), not the UCS test's 21 s
        self.assertEqual(big["np2_part"], "relax100k-np2")
        self.assert_printed(big["speedup"], 36.0 / 20.0, 3)
        self.assert_printed(big["efficiency_pct"], 100 * 36.0 / (2 * 20.0), 1)      # 90 %
        small = self.line("EFFICIENCY case=12k ")
        self.assert_printed(small["efficiency_pct"], 100 * 4.0 / (2 * 2.5), 1)      # 80 %
        bench = self.line("EFFICIENCY case=5k-benchmark ")
        self.assert_printed(bench["speedup"], 3.2 / 2.0, 3)
        self.assert_printed(bench["efficiency_pct"], 100 * 3.2 / (2 * 2.0), 1)      # 80 %

    def test_weak_efficiency_is_the_cost_per_particle_step_and_rank(self):
        weak = self.line("EFFICIENCY case=12k-np1_to_100k-np2 ")
        c12 = 100.0 * 1 / (40000 * 12500)       # loop s x ranks / (steps x particles)
        c100 = 1000.0 * 2 / (40000 * 100000)
        one, two = weak["ns_per_particle_step_x_ranks"].split(",")
        self.assert_printed(one, 1e9 * c12, 1)
        self.assert_printed(two, 1e9 * c100, 1)
        self.assert_printed(weak["efficiency_pct"], 100 * c12 / c100, 1)           # 40 %

    def test_marginal_memory_is_the_difference_of_the_one_rank_cylinders(self):
        memory = self.line("MEMORY ")
        extra_bytes = (512000 - 102400) * 1024
        self.assert_printed(memory["marginal_bytes_per_particle"],
                            extra_bytes / (100000 - 12500), 0)
        self.assert_printed(memory["marginal_bytes_per_bond"], extra_bytes / (300000 - 37500), 0)

    def test_scale_line_of_a_finished_part(self):
        s = self.line("SCALE part=ucs12k-np1 ")
        self.assertEqual((s["np"], s["particles"], s["bonds"], s["steps"]),
                         ("1", "12500", "37500", "40000"))
        self.assert_printed(s["steps_per_s"], 40000 / 100.0, 2)
        self.assert_printed(s["ns_per_bond_step"], 1e9 * 100 / (40000 * 37500), 1)
        self.assert_printed(s["ns_per_particle_step"], 1e9 * 100 / (40000 * 12500), 1)
        self.assert_printed(s["peak_mpa"], 26.2, 2)
        self.assertEqual((s["peak_strain"], s["stop"]), ("0.0158", "post_peak"))
        self.assert_printed(s["vmhwm_mb_per_rank"], 102400 * 1024 / MIB, 1)
        self.assert_printed(s["bytes_per_particle"], 102400 * 1024 / 12500, 0)
        self.assertEqual(s["load_start"], "1.00,1.10,1.20")
        two = self.line("SCALE part=ucs100k-np2 ")
        self.assertEqual(two["vmhwm_mb_per_rank"], "%.1f,%.1f" % (300000 / 1024, 290000 / 1024))
        self.assert_printed(two["bytes_per_bond"], (300000 + 290000) * 1024 / 300000, 0)

    def test_running_part_gets_its_progress_so_far(self):
        p = self.line("SCALE-PARTIAL part=relax100k-np2 ")
        self.assertEqual(p["steps_so_far"], "2100")
        self.assert_printed(p["loop_s_so_far"], 22.501, 1)
        self.assert_printed(p["steps_per_s"], 2100 / 22.501, 2)
        self.assertEqual((p["last_step"], p["last_strain"]), ("2100", "0.0002"))
        self.assert_printed(p["last_stress_mpa"], 2.0, 2)
        self.assertEqual(p["peak_so_far_strain"], "0.00015")
        self.assert_printed(p["peak_so_far_mpa"], 3.0, 2)

    def test_summary_only_reads(self):
        self.assertFalse(os.path.exists(os.path.join(self.out, "summary.txt")))


class ScaleRejectsBadArguments(unittest.TestCase):
    def test_bad_arguments_stop_naming_option_value_and_range(self):
        cases = ((["--rate", "-1"], "--rate -1 is not accepted; accepted: a strain rate > 0"),
                 (["--rate", "fast"], "--rate fast is not accepted"),
                 (["--parts", "carve ucs1M-np8"], "--parts: 'ucs1M-np8' is not accepted; "
                  "accepted: carve ucs100k-np2"),
                 (["--summary", "/nonexistent/scale"], "--summary /nonexistent/scale is not "
                  "accepted; accepted: a directory"),
                 (["--exe", "/nonexistent/liggghts"], "--exe /nonexistent/liggghts is not "
                  "accepted"))
        assert_refused(self, DRIVER, cases, "softbond scale: error: ")


if __name__ == "__main__":
    unittest.main()
