"""Aggregate ucs/uts run pairs into a table shaped like Ma & Huang Table 3.

Usage: table3 [--out FILE.md] RUN_DIR...   (see post/README.md)
"""

import argparse
import csv
import os
import sys
from collections import defaultdict


from softbond import analysis as sp
from softbond import engine as sb

PAIRED_TESTS = ("ucs", "uts")
CSV_HEADER = ["tau_over_sigma", "chi", "ucs_mpa", "uts_mpa", "ucs_over_uts",
              "eta_sc_pct", "eta_st_pct", "n_ucs_runs", "n_uts_runs"]
MD_HEADER = ["χ", "UCS (MPa)", "UTS (MPa)", "UCS/UTS", "η_sc (%)",
             "η_st (%)"]


def progress(message):
    print(f"softbond table3: {message}", file=sys.stderr, flush=True)


def mean_or_none(values):
    """Mean over the runs of a point, None ignored: the study engine's mean_spread, as the
    reproduction driver's Table 3 (examples/reproduce) averages its seeds."""
    return sb.mean_spread(values)[0]


def collect(run_dirs):
    """(tau_over_sigma, chi) -> test -> list of summaries."""
    groups = defaultdict(lambda: defaultdict(list))
    for number, run_dir in enumerate(run_dirs, start=1):
        progress(f"[{number}/{len(run_dirs)}] {run_dir}")
        summary = sp.summarize(sp.load_run(run_dir))
        if summary["test"] not in PAIRED_TESTS:
            progress(f"  skipped: test '{summary['test']}' is not ucs/uts")
            continue
        if summary["chi"] is None or summary["tau_over_sigma"] is None:
            progress("  warning: test.json lacks chi or tau_over_sigma")
        if not summary["reached_80_post_peak"]:
            progress("  warning: never reached 80 % post-peak; last row used")
        key = (summary["tau_over_sigma"], summary["chi"])
        groups[key][summary["test"]].append(summary)
    return groups


def table_row(key, by_test):
    """One Table 3 row: means over the point's runs (engine.mean_spread, as the reproduction
    driver averages its seeds).  UCS/UTS is the ratio of the means: the run directories are
    not paired by seed, whereas examples/reproduce averages each seed's ratio."""
    ucs_runs, uts_runs = by_test.get("ucs", []), by_test.get("uts", [])
    for test, runs in (("ucs", ucs_runs), ("uts", uts_runs)):
        if len(runs) > 1:
            progress(f"  {len(runs)} {test} runs at (tau/sigma, chi) = {key}: "
                     "averaged")
        if not runs:
            progress(f"  no {test} run at (tau/sigma, chi) = {key}")
    ucs = mean_or_none([s["ucs_mpa"] for s in ucs_runs])
    uts = mean_or_none([s["uts_mpa"] for s in uts_runs])
    return {
        "tau_over_sigma": key[0], "chi": key[1], "ucs_mpa": ucs,
        "uts_mpa": uts,
        "ucs_over_uts": ucs / uts if ucs is not None and uts else None,
        "eta_sc_pct": mean_or_none([s["eta_pct_80"] for s in ucs_runs]),
        "eta_st_pct": mean_or_none([s["eta_pct_80"] for s in uts_runs]),
        "n_ucs_runs": len(ucs_runs), "n_uts_runs": len(uts_runs),
    }


def sort_key(key):
    return tuple(float("inf") if v is None else v for v in key)


def build_rows(groups):
    return [table_row(key, groups[key]) for key in sorted(groups, key=sort_key)]


def cell(value, digits=2):
    if value is None:
        return "—"
    return f"{value:.{digits}f}"


def chi_cell(value):
    return "?" if value is None else f"{value:g}"


def markdown(rows):
    lines = []
    for tau in sorted({r["tau_over_sigma"] for r in rows},
                      key=lambda v: sort_key((v,))):
        label = "?" if tau is None else f"{tau:g}"
        lines += [f"Strength ratio and shear micro-crack percentage at 80 % "
                  f"of the post-peak loading level, ϖ = τ/σ = {label}", "",
                  "| " + " | ".join(MD_HEADER) + " |",
                  "|" + "---:|" * len(MD_HEADER)]
        for r in (r for r in rows if r["tau_over_sigma"] == tau):
            cells = [chi_cell(r["chi"]), cell(r["ucs_mpa"]), cell(r["uts_mpa"]),
                     cell(r["ucs_over_uts"]), cell(r["eta_sc_pct"]),
                     cell(r["eta_st_pct"])]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def write_csv(rows, path):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(CSV_HEADER)
        for r in rows:
            writer.writerow(["" if r[name] is None else r[name]
                             for name in CSV_HEADER])


def output_paths(out):
    stem = out[:-3] if out.endswith(".md") else out
    return stem + ".md", stem + ".csv"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="softbond table3", description=__doc__.splitlines()[0])
    parser.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("--out", metavar="FILE.md",
                        help="write FILE.md and FILE.csv")
    args = parser.parse_args(argv)
    try:
        rows = build_rows(collect(args.run_dirs))
    except (sp.RunError, OSError) as error:
        print(f"softbond table3: error: {error}", file=sys.stderr)
        return 2
    text = markdown(rows)
    print(text)
    if args.out:
        md_path, csv_path = output_paths(args.out)
        with open(md_path, "w") as handle:
            handle.write(text)
        write_csv(rows, csv_path)
        progress(f"wrote {md_path} and {csv_path}")
    return 0

