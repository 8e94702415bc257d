"""The toolkit's one command line: `softbond SUBCOMMAND [options]` (doc/toolkit.md).

Each subcommand is a module of this package with a `main(argv)`; `softbond SUBCOMMAND --help`
prints that module's options.  Drivers that run tests go through interrupts.run_main, so
Ctrl-C stops them with one line and exit code 130.
"""

import importlib
import sys
from typing import List, NamedTuple, Optional

from softbond import interrupts


class Subcommand(NamedTuple):
    module: str
    summary: str
    resumes: bool = True   # an interrupted run resumes when the same command is run again


SUBCOMMANDS = {
    "sample": Subcommand("sample", "make a bonded-particle specimen (seeded genesis)", False),
    "run": Subcommand("labrun", "run lab tests on a cached specimen, analyse and render them",
                      False),   # resumes with --resume only
    "analyze": Subcommand("analyze", "plots, crack statistics and summary.json of a run", False),
    "render": Subcommand("render", "ParaView picture of a run's cracks (headless)", False),
    "table2": Subcommand("table2", "Ma & Huang Table 2 beside runs' summaries", False),
    "table3": Subcommand("table3", "a Table 3 of UCS/UTS run pairs", False),
    "calibrate": Subcommand("calibrate", "fit micro-parameters to E, nu, UCS, UTS targets"),
    "reproduce": Subcommand("reproduce", "the paper's parameter studies (Table 3, Figs. 6-13)"),
    "accuracy-cost": Subcommand("accuracy_cost", "what accuracy costs in time, per preset"),
    "attribution": Subcommand("attribution", "one factor at a time from the quick baseline"),
    "envelope": Subcommand("envelope", "the failure envelope: Hoek-Brown and Mohr-Coulomb"),
    "toughness": Subcommand("toughness", "mode-I fracture toughness by SCB and notched beam"),
    "benchmark": Subcommand("benchmark", "cost per bond-step against stock LIGGGHTS and YADE",
                            False),
    "scale": Subcommand("scale", "100k-particle scaling on 1 and 2 ranks (--summary DIR)"),
}


def usage() -> str:
    width = max(len(name) for name in SUBCOMMANDS)
    lines = ["usage: softbond SUBCOMMAND [options]   (softbond SUBCOMMAND --help)", "",
             "subcommands:"]
    lines += ["  %-*s  %s" % (width, name, sub.summary) for name, sub in SUBCOMMANDS.items()]
    return "\n".join(lines) + "\n"


def main(argv: Optional[List[str]] = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        sys.stdout.write(usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    sub = SUBCOMMANDS.get(name)
    if sub is None:
        sys.stderr.write("softbond: error: subcommand %r is not accepted; accepted: %s\n"
                         % (name, " | ".join(SUBCOMMANDS)))
        return 2
    module = importlib.import_module("softbond." + sub.module)
    return interrupts.run_main(module.main, rest, resumes=sub.resumes)
