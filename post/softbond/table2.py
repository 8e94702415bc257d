"""softbond table2 RUN_DIR [RUN_DIR ...]: Ma & Huang's Table 2 beside our runs.

Each RUN_DIR is an output directory of `softbond run` (or of its wrappers
examples/berea/run-quick and run-paper): its summary.json; the column title is the
directory's name.  A run whose test did not reach its peak shows '-' for that strength.
"""

import json
import os
import sys

from softbond import paper

ROWS = (("UCS (MPa)", "ucs_mpa", "%.1f"), ("UTS (MPa)", "uts_mpa", "%.2f"),
        ("UCS/UTS", "ratio", "%.2f"), ("E (GPa)", "young_gpa", "%.2f"),
        ("nu", "poisson", "%.3f"))


def load(run_dir):
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("softbond table2: error: cannot read %s (%s)\n" % (path, e))
        sys.exit(2)


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        sys.stdout.write("usage: softbond table2 RUN_DIR [RUN_DIR ...]\n\n" + __doc__)
        return 0 if argv else 2
    runs = [(os.path.basename(os.path.normpath(d)), load(d)) for d in argv]
    pv = paper.paper_values()
    table2 = {key: paper.paper_value("table2", key, pv) for _, key, _ in ROWS}
    width = max(12, max(len(n) for n, _ in runs) + 2)
    head = "%-10s %10s" % ("", "paper") + "".join(("%*s %8s" % (width, n, "diff")) for n, _ in runs)
    print("Ma & Huang Table 2 (Berea sandstone, simulation) beside our runs")
    print(head)
    for label, key, f in ROWS:
        line = "%-10s %10s" % (label, f % table2[key])
        for _, s in runs:
            v = s.get(key)
            if v is None:
                line += "%*s %8s" % (width, "-", "")
            else:
                line += "%*s %+7.1f%%" % (width, f % v, 100.0 * (v / table2[key] - 1.0))
        print(line)
    return 0

