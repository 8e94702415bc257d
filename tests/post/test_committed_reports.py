"""The committed study reports regenerate from the committed study results.

Each study driver's `--report-from CSV` writes its report from a results.csv alone (the run
directories of the committed studies are not part of the repository).  Each test below runs
it on a committed results.csv with the options the committed report's own first lines name,
and compares the text with the committed report line by line: every line is equal byte for
byte, except the lines listed in the test's `expected` differences, each with the reason it
cannot be equal.  The reasons are of four kinds:

- CLOCK, MACHINE: the date of writing, the commit and the machine are not in the CSV; the
  regenerated line must be the committed one with a well-formed value of its own there.
- DIGITS: results.csv holds 6 significant digits (engine.write_csv), the report was written
  from the full values; a difference of two nearly equal values printed to 2 decimals (or a
  refit of the envelope) can then move by one unit in its last digit.  Each such cell is
  listed with both values.
- HAND-WRITTEN: text added to the committed report by hand, not written by the driver.
- CODE: the driver now writes other text than the committed report holds (the report was
  written, or edited, before the code changed).  Listed with both texts.
"""

import contextlib
import io
import os
import re
import tempfile
import unittest
from typing import List, NamedTuple, Sequence

from softbond import accuracy_cost, attribution, envelope, reproduce, reproduce_report
from softbond import toughness

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATE = r"\d{4}-\d\d-\d\d \d\d:\d\d"   # time.strftime("%Y-%m-%d %H:%M")


class Changed(NamedTuple):
    """Committed line `line` (1-based) holds `old`; the regenerated line has, in its place,
    text matching the regular expression `new`; the rest of the line is equal."""
    line: int
    old: str
    new: str
    why: str


class Dropped(NamedTuple):
    """Committed lines first..last (1-based) are not in the regenerated report."""
    first: int
    last: int
    why: str


def literal(text: str) -> str:
    return re.escape(text)


def expected_lines(committed: Sequence[str], expected: Sequence) -> List[re.Pattern]:
    """The committed lines with the expected differences applied, as whole-line patterns."""
    dropped = set()
    changed = {}
    for e in expected:
        if isinstance(e, Dropped):
            dropped.update(range(e.first, e.last + 1))
        else:
            changed.setdefault(e.line, []).append(e)
    out = []
    for n, line in enumerate(committed, 1):
        if n in dropped:
            continue
        pattern = re.escape(line)
        for e in changed.get(n, []):
            if line.count(e.old) != 1:
                raise AssertionError("committed line %d does not hold %r once (%s): %r"
                                     % (n, e.old, e.why, line))
            pattern = pattern.replace(re.escape(e.old), e.new, 1)
        out.append(re.compile(pattern))
    return out


@contextlib.contextmanager
def in_repository():
    """The committed commands name their files relative to the repository."""
    here = os.getcwd()
    os.chdir(REPO)
    try:
        yield
    finally:
        os.chdir(here)


def committed_options(report_path: str) -> List[str]:
    """The options of the command in the committed report's first lines (the first
    `...` span holding an option), without --report-only."""
    with open(report_path) as f:
        head = "".join(f.readline() for _ in range(3))
    for span in re.findall(r"`([^`]*)`", head):
        words = span.split()
        options = [i for i, w in enumerate(words) if w.startswith("--")]
        if options:
            return [w for w in words[options[0]:] if w != "--report-only"]
    raise AssertionError("no command in the first lines of %s" % report_path)


class CommittedReport(unittest.TestCase):
    maxDiff = None

    def regenerate(self, module, report: str, csv: str, out_sub: str, name: str,
                   extra: Sequence[str] = ()) -> str:
        """The report that module's --report-from writes from the committed csv with the
        committed report's options; out_sub: where under --out the driver writes it."""
        argv = committed_options(os.path.join(REPO, report))
        with tempfile.TemporaryDirectory() as out, in_repository(), \
                contextlib.redirect_stdout(io.StringIO()):
            code = module.main(argv + ["--report-from", csv, "--out", out] + list(extra))
            self.assertEqual(code, 0)
            with open(os.path.join(out, out_sub, name)) as f:
                return f.read()

    def assertRegenerates(self, report: str, text: str, expected: Sequence = ()):
        with open(os.path.join(REPO, report)) as f:
            committed = f.read()
        if not expected:
            self.assertEqual(text, committed)
            return
        self.assertEqual(text.endswith("\n"), committed.endswith("\n"))
        patterns = expected_lines(committed.splitlines(), expected)
        lines = text.splitlines()
        plain = [p.pattern for p in patterns]
        self.assertEqual(len(lines), len(patterns),
                         "%s: %d lines regenerated, %d expected" % (report, len(lines),
                                                                    len(patterns)))
        for n, (line, p) in enumerate(zip(lines, patterns), 1):
            if not p.fullmatch(line):
                self.fail("%s: regenerated line %d\n  %s\ndoes not match\n  %s"
                          % (report, n, line, plain[n - 1]))


def made_at(line: int, date: str) -> Changed:
    return Changed(line, "(%s UTC)" % date, r"\(%s UTC\)" % DATE,
                   "CLOCK: the report names when it was written")


REPRODUCE = "examples/reproduce/results"

class ReproduceReports(CommittedReport):
    def reproduce(self, study_dir: str, expected: Sequence):
        report = os.path.join(REPRODUCE, study_dir, "REPORT.md")
        study = study_dir.split("/")[-1]
        text = self.regenerate(reproduce, report, os.path.join(REPRODUCE, study_dir,
                                                               "results.csv"), study, "REPORT.md")
        self.assertRegenerates(report, text, expected)

    def test_quick_table3_regenerates_but_for_its_date(self):
        self.reproduce("quick/table3", [made_at(3, "2026-12-15 20:15")])

    def test_quick_fig6_regenerates_but_for_its_date(self):
        # The rose plots (Fig. 10) are listed from the rows of chi 6.67 and seed 1.
        self.reproduce("quick/fig6", [made_at(3, "2026-12-15 17:41")])

    def test_quick_fig11_regenerates_but_for_its_date(self):
        self.reproduce("quick/fig11", [made_at(3, "2026-12-15 20:07")])

    def test_calibrated_table3_regenerates_but_for_its_date(self):
        self.reproduce("quick-calibrated/table3", [made_at(3, "2026-12-15 20:15")])

    def test_paper_table3_regenerates_but_for_its_date(self):
        self.reproduce("paper/table3", [made_at(3, "2026-12-15 20:08")])


class AccuracyCostReport(CommittedReport):
    def test_results_regenerate_but_for_date_machine_hand_written_text_and_four_digits(self):
        report = "examples/accuracy-cost/RESULTS.md"
        text = self.regenerate(accuracy_cost, report, "examples/accuracy-cost/results.csv",
                               "", "RESULTS.md")
        digits = "DIGITS: an error of nearly equal values, from 6-digit CSV cells"
        self.assertRegenerates(report, text, [
            Changed(3, "on 2026-12-15 14:20 UTC", r"on %s UTC" % DATE, "CLOCK"),
            Changed(3, "(commit c979c9f)", r"\(commit [^)]*\)",
                    "MACHINE: the commit the report is written at"),
            Changed(5, "AMD EPYC, 2 cores (Linux-6.18.44-fc-v1782-x86_64-with-glibc2.36)",
                    r".*, \d+ cores \(.*\)", "MACHINE: the CPU and platform writing it"),
            Dropped(19, 81, "HAND-WRITTEN: the command, the run's circumstances and the "
                            "Summary section"),
            Changed(92, "| -0.01 n.s. |", literal("| -0.02 n.s. |"), digits + " (E, rate 1)"),
            Changed(94, "| -1.35 n.s. |", literal("| -1.36 n.s. |"),
                    digits + " (UCS, rate 0.25)"),
            Changed(101, "| -0.87 n.s. |", literal("| -0.86 n.s. |"),
                    digits + " (UTS, rate 0.25)"),
            Changed(176, "| -0.24 n.s. |", literal("| -0.25 n.s. |"),
                    digits + " (nu, resolution 11.5)"),
        ])

    def test_hand_written_text_is_where_the_expected_differences_say(self):
        with open(os.path.join(REPO, "examples/accuracy-cost/RESULTS.md")) as f:
            lines = f.read().splitlines()
        self.assertTrue(lines[18].startswith("Command (resumable;"))
        self.assertEqual(lines[30], "## Summary (hand-written from the tables below; not "
                                    "regenerated by the driver)")
        self.assertEqual(lines[81], "## One knob at a time")


class AttributionReport(CommittedReport):
    def test_study_regenerates_but_for_its_date_and_two_half_ranges(self):
        report = "examples/genesis/STUDY.md"
        text = self.regenerate(attribution, report, "examples/genesis/attribution_results.csv",
                               "attribution", "STUDY.md")
        digits = "DIGITS: the half range of two nearly equal 6-digit values"
        self.assertRegenerates(report, text, [
            Changed(3, "(2026-12-15 17:54 UTC;", r"\(%s UTC;" % DATE, "CLOCK"),
            Changed(152, "| 0.172 ± 0.00062 |", literal("| 0.172 ± 0.00063 |"),
                    digits + " (bending fraction UCS, gap 4e-2 and beta 0.5)"),
            Changed(159, "| 5.14 ± 0.0057 |", literal("| 5.14 ± 0.0056 |"),
                    digits + " (Z ball-ball, radius range)"),
        ])


def last_digit_unit(token: str) -> float:
    """One unit in the last printed digit of a number as the report prints it (%.3g)."""
    mantissa = token.lower().split("e")[0].lstrip("+-")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(token.lower().split("e")[1]) if "e" in token.lower() else 0
    return 10.0 ** (exponent - decimals)


class EnvelopeReport(CommittedReport):
    def assertResidualsAgree(self, regenerated: str, committed: str):
        """A residual line: the same words, and each number within one unit of its last
        printed digit or 0.002 MPa: the CSV holds the stresses (up to 400 MPa) to 6 digits, so
        each is rounded by up to 0.0005 MPa, and a fit of them moves a residual by a few of
        those (measured: at most 0.001 MPa)."""
        words = re.split(r"([-+]?\d[\d.]*(?:e[-+]?\d+)?|[-+]?nan)", committed)
        again = re.split(r"([-+]?\d[\d.]*(?:e[-+]?\d+)?|[-+]?nan)", regenerated)
        self.assertEqual(words[0::2], again[0::2], committed)
        for old, new in zip(words[1::2], again[1::2]):
            if "nan" in old:
                self.assertEqual(old, new)
                continue
            self.assertAlmostEqual(float(new), float(old), delta=max(1.001 * last_digit_unit(old), 0.002),
                                   msg=committed)

    def test_report_regenerates_but_for_the_last_digit_of_residuals(self):
        report = "examples/envelope/results/REPORT.md"
        text = self.regenerate(envelope, report, "examples/envelope/results/results.csv", "",
                               "REPORT.md")
        with open(os.path.join(REPO, report)) as f:
            committed = f.read().splitlines()
        lines = text.splitlines()
        self.assertEqual(len(lines), len(committed))
        for line, old in zip(lines, committed):
            if old.startswith("- ") and "residuals (MPa):" in old:
                self.assertResidualsAgree(line, old)
            else:
                self.assertEqual(line, old)


class ToughnessReport(CommittedReport):
    def test_report_regenerates_exactly(self):
        # Irwin's length takes the UTS from the committed envelope study's rows; the crack
        # pictures are listed from the rows of seed 1 that stopped past their peak.
        report = "examples/toughness/results/REPORT.md"
        text = self.regenerate(toughness, report, "examples/toughness/results/results.csv", "",
                               "REPORT.md", ["--envelope-results",
                                             "examples/envelope/results/results.csv"])
        self.assertRegenerates(report, text)


if __name__ == "__main__":
    unittest.main()
