"""End-to-end test of post/table3 on two synthetic ucs/uts pairs."""

import csv
import math
import os
import subprocess
import tempfile
import unittest

import synthetic_runs as syn

TABLE3 = os.path.join(syn.POST, "table3")

# (name, test, chi, stress scale, crack events); peak = 100 MPa * scale.
RUNS = [
    ("ucs_chi1", "ucs", 1.0, 1.0, syn.CRACK_EVENTS),
    ("uts_chi1", "uts", 1.0, 0.1, [(10000, 1), (33000, 1)]),
    ("ucs_chi5", "ucs", 5.0, 1.5, [(10000, 2), (33000, 1)]),
    ("uts_chi5", "uts", 5.0, 0.12,
     [(10000, 1), (20000, 1), (30000, 1), (31000, 2)]),
]
EXPECTED = {
    1.0: {"ucs_mpa": 100.0, "uts_mpa": 10.0, "ucs_over_uts": 10.0,
          "eta_sc_pct": syn.ETA_80, "eta_st_pct": 0.0},
    5.0: {"ucs_mpa": 150.0, "uts_mpa": 12.0, "ucs_over_uts": 12.5,
          "eta_sc_pct": 50.0, "eta_st_pct": 25.0},
}
EXPECTED_MD_ROWS = ["| 1 | 100.00 | 10.00 | 10.00 | 42.86 | 0.00 |",
                    "| 5 | 150.00 | 12.00 | 12.50 | 50.00 | 25.00 |"]

# Relative tolerance: CSV values are peak stresses scaled by exact factors
# and crack ratios, printed with repr(); only float64 rounding (~1e-15)
# separates them from the closed form.
REL = 1e-9


def write_runs(root, runs=RUNS):
    return [syn.write_run(os.path.join(root, name), test=test, chi=chi,
                          tau_over_sigma=10.0, stress_scale=scale,
                          events=events)
            for name, test, chi, scale, events in runs]


def run_table3(arguments):
    return subprocess.run([TABLE3] + arguments, capture_output=True,
                          text=True, check=True)


class Table3Test(unittest.TestCase):
    def test_csv_pairs_ucs_and_uts_runs_by_chi(self):
        with tempfile.TemporaryDirectory() as tmp:
            dirs = write_runs(tmp)
            run_table3(["--out", os.path.join(tmp, "t3.md")] + dirs[::-1])
            with open(os.path.join(tmp, "t3.csv")) as handle:
                rows = list(csv.DictReader(handle))
        self.assertEqual([float(r["chi"]) for r in rows], [1.0, 5.0])
        for row in rows:
            for key, expected in EXPECTED[float(row["chi"])].items():
                self.assertTrue(math.isclose(float(row[key]), expected,
                                             rel_tol=REL, abs_tol=1e-12),
                                (row["chi"], key, row[key], expected))

    def test_markdown_file_and_stdout_show_table_3_columns(self):
        with tempfile.TemporaryDirectory() as tmp:
            dirs = write_runs(tmp)
            result = run_table3(["--out", os.path.join(tmp, "t3.md")] + dirs)
            with open(os.path.join(tmp, "t3.md")) as handle:
                text = handle.read()
        self.assertEqual(text.strip(), result.stdout.strip())
        self.assertIn("| χ | UCS (MPa) | UTS (MPa) | UCS/UTS | η_sc (%) | "
                      "η_st (%) |", text)
        for line in EXPECTED_MD_ROWS:
            self.assertIn(line, text)

    def test_unpaired_run_leaves_partner_cells_blank(self):
        with tempfile.TemporaryDirectory() as tmp:
            dirs = write_runs(tmp, RUNS[:1])
            result = run_table3(dirs)
        self.assertIn("| 1 | 100.00 | — | — | 42.86 | — |", result.stdout)
        self.assertIn("no uts run", result.stderr)

    def test_progress_goes_to_stderr(self):
        with tempfile.TemporaryDirectory() as tmp:
            dirs = write_runs(tmp)
            result = run_table3(dirs)
        self.assertIn("[4/4]", result.stderr)
        self.assertNotIn("[4/4]", result.stdout)

    def test_wrong_directory_is_one_line_and_exit_2(self):
        result = subprocess.run([TABLE3, "/nonexistent/run"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertNotIn("Traceback", result.stderr)
        self.assertIn("softbond table3: error: /nonexistent/run: not a directory",
                      result.stderr)


if __name__ == "__main__":
    unittest.main()
