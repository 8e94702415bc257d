"""Analyse one run directory: plots, crack orientation table, summary.json.

Usage: analyze-run RUN_DIR [--out DIR] [--format png|pdf|svg] [--dpi N]
                           [--normalise]   (see post/README.md)
"""

import argparse
import csv
import json
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple


import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

from softbond import analysis as sp
from softbond import plots as spl

MILLI = 1e3
MODES = ((sp.MODE_TENSILE, spl.TENSILE_COLOUR, "tensile"),
         (sp.MODE_SHEAR, spl.SHEAR_COLOUR, "shear"))

STRESS_LABEL = {"ucs": "axial stress (MPa, compression positive)",
                "uts": "axial stress (MPa, tension positive)",
                "triaxial": r"deviator stress $\sigma_1 - \sigma_3$ (MPa)",
                "extension": r"$-\sigma_3$, axial stress (MPa, tension "
                             "positive)",
                "brazilian": r"$\sigma_t = 2P/(\pi D t)$ (MPa)",
                "scb": "nominal stress P/(2RB) (MPa)",
                "beam": "nominal bending stress 3PS/(2BW$^2$) (MPa)"}
STRAIN_LABEL = {"brazilian": "diametral strain (10$^{-3}$)",
                "scb": "loader displacement / R (10$^{-3}$)",
                "beam": "loader displacement / W (10$^{-3}$)"}
PEAK_NAME = {"ucs": "UCS", "uts": "UTS", "triaxial": "peak deviator",
             "extension": r"$-\sigma_3$ at failure", "brazilian": "BTS",
             "scb": "peak load", "beam": "peak load"}


def progress(message: str) -> None:
    """Print message to stderr after the command's name."""
    print(f"softbond analyze: {message}", file=sys.stderr, flush=True)


def _short(value):
    """A number with 4 significant digits for plot titles; other values as they are."""
    return f"{value:.4g}" if isinstance(value, (int, float)) else value


def title_of(run: sp.Run) -> str:
    """The plot title of a run: test, chi, tau/sigma, confinement."""
    test = run.test
    extra = ""
    if test["test"] in ("triaxial", "extension") and \
            sp.confining_pa(run) is not None:
        name = "sigma3" if test["test"] == "triaxial" else "sigma1"
        extra = f"  {name}={sp.confining_pa(run) / 1e6:.4g} MPa"
    return (f"{test['test']}  chi={_short(test.get('chi', '?'))}  "
            f"tau/sigma={_short(test.get('tau_over_sigma', '?'))}{extra}")


def strain_label(test: str) -> str:
    """The strain axis label of a test."""
    return STRAIN_LABEL.get(test, "axial strain (10$^{-3}$)")


def plotted_curve(run: sp.Run) -> sp.Columns:
    """The curve drawn on the stress-strain plot of each test."""
    if run.test["test"] == "triaxial":
        return sp.deviator_curve(run)
    return sp.statistic_curve(run)


def modulus_line(run: sp.Run, curve: sp.Columns
                 ) -> Optional[Tuple[Tuple[float, float], Tuple[float, float], str]]:
    """((x0, x1), (y0, y1), label) of the modulus drawn, or None."""
    test = run.test["test"]
    if test in ("brazilian",) + sp.TOUGHNESS_TESTS:
        return None
    if test == "triaxial":
        eps0 = sp.seating_strain(curve)
        half = sp.pre_peak_point(curve, 0.5)
        return ((eps0, half.strain), (0.0, half.stress),
                "E: secant 50 % from seating-corrected origin")
    base = curve[sp.STRESS][0] if test == "extension" else 0.0
    rise = sp.rise_curve(curve) if test == "extension" else curve
    half = sp.pre_peak_point(rise, 0.5)
    return ((0.0, half.strain), (base, base + half.stress), "E: secant 50 %")


def plot_strain_curves(axes: Axes, run: sp.Run, curve: sp.Columns) -> None:
    """Draw the lateral and volumetric strain curves, if the run has them."""
    if not sp.has_lateral(curve):
        return
    axes.plot(curve[sp.LATERAL] * MILLI, curve[sp.STRESS] / 1e6, "k--",
              label="horizontal diametral" if run.test["test"] == "brazilian"
              else "lateral")
    if run.test["test"] != "brazilian":
        axes.plot(sp.volumetric_strain(curve, run.test) * MILLI,
                  curve[sp.STRESS] / 1e6, "-.", color="tab:purple",
                  label="volumetric")


def annotate_peak(axes: Axes, name: str, stress: float, strain: float) -> None:
    """Mark and label the peak (stress in Pa) on the stress-strain axes."""
    axes.plot(strain * MILLI, stress / 1e6, "ro", label="peak")
    axes.annotate(f"{name} = {stress / 1e6:.4g} MPa\nat strain {strain:.3e}",
                  (strain * MILLI, stress / 1e6), xytext=(0.97, 0.62),
                  textcoords="axes fraction", ha="right", va="bottom",
                  fontsize=9,
                  color="r", arrowprops={"arrowstyle": "->", "color": "r"},
                  bbox={"fc": "white", "ec": "r", "alpha": 0.85})


def plot_stress_strain(run: sp.Run, path: str, fmt: str, dpi: int) -> str:
    """Write the stress-strain plot; return its path."""
    stats = sp.statistic_curve(run)
    curve = plotted_curve(run)
    _, _, peak_index = sp.peak(stats)
    point80 = sp.point_80_post_peak(stats)
    figure, axes = plt.subplots(figsize=(6.4, 4.8))
    axes.plot(curve[sp.STRAIN] * MILLI, curve[sp.STRESS] / 1e6, "k-",
              label={"brazilian": "diametral", "scb": "load", "beam": "load"}.get(
                  run.test["test"], "axial"))
    plot_strain_curves(axes, run, curve)
    line = modulus_line(run, curve)
    if line is not None:
        axes.plot(np.array(line[0]) * MILLI, np.array(line[1]) / 1e6, "r:",
                  label=line[2])
    annotate_peak(axes, PEAK_NAME[run.test["test"]],
                  float(curve[sp.STRESS][peak_index]),
                  float(curve[sp.STRAIN][peak_index]))
    stress80 = sp.column_at(curve, sp.STRESS, point80.index, point80.fraction)
    axes.plot(point80.strain * MILLI, stress80 / 1e6, "bs",
              label="80 % post-peak" if point80.reached else "last row")
    axes.axhline(0.0, color="0.7", lw=0.5)
    axes.set_xlabel(strain_label(run.test["test"]))
    axes.set_ylabel(STRESS_LABEL[run.test["test"]])
    axes.set_title(title_of(run), fontsize=10)
    axes.legend(fontsize=8, loc="lower right")
    return spl.save(figure, path, fmt, dpi)


def cumulative_steps(strains: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(sorted strains, 1..n): the cumulative crack count against strain."""
    ordered = np.sort(strains)
    return ordered, np.arange(1, len(ordered) + 1)


def plot_cracks_vs_strain(run: sp.Run, path: str, fmt: str, dpi: int) -> str:
    """Write the cumulative cracks against strain plot; return its path."""
    cracks, curve = run.cracks, sp.statistic_curve(run)
    strains = sp.crack_strains(curve, cracks)
    figure, axes = plt.subplots(figsize=(6.4, 4.8))
    for mode, colour, label in MODES:
        x, n = cumulative_steps(strains[cracks["mode"] == mode])
        axes.step(np.concatenate([[0.0], x]) * MILLI, np.concatenate([[0], n]),
                  where="post", color=colour, label=label)
    _, peak_strain, _ = sp.peak(curve)
    point80 = sp.point_80_post_peak(curve)
    axes.axvline(peak_strain * MILLI, color="r", ls=":", label="peak")
    counting_strain = curve[sp.STRAIN][point80.index]
    axes.axvline(counting_strain * MILLI, color="b", ls=":",
                 label="80 % post-peak (counting row)" if point80.reached
                 else "last row")
    axes.set_xlabel(strain_label(run.test["test"]))
    axes.set_ylabel("cumulative cracks")
    axes.set_title(title_of(run), fontsize=10)
    axes.legend(fontsize=8)
    return spl.save(figure, path, fmt, dpi)


def cracks_80(run: sp.Run) -> sp.Columns:
    """The run's cracks up to the 80 % post-peak point."""
    point80 = sp.point_80_post_peak(sp.statistic_curve(run))
    return sp.cracks_up_to(run.cracks, point80.step)


def orientation_table(run: sp.Run) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(edges, n_tensile, n_shear) of the crack dips up to 80 % post-peak."""
    cracks = cracks_80(run)
    return sp.orientation_histogram(sp.orientation_deg(cracks), cracks["mode"])


def write_orientation_csv(table: Tuple[np.ndarray, np.ndarray, np.ndarray], path: str) -> None:
    """Write crack_orientation.csv from an orientation_table."""
    edges, tensile, shear = table
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["bin_lo_deg", "bin_hi_deg", "n_tensile", "n_shear"])
        for k in range(len(tensile)):
            writer.writerow([f"{edges[k]:g}", f"{edges[k + 1]:g}",
                             int(tensile[k]), int(shear[k])])


def plot_orientation(run: sp.Run, table: Tuple[np.ndarray, np.ndarray, np.ndarray], path: str,
                     fmt: str, dpi: int) -> str:
    """Write the bar chart of an orientation_table; return its path."""
    edges, tensile, shear = table
    centres = (edges[:-1] + edges[1:]) / 2
    width = (edges[1] - edges[0]) * 0.4
    figure, axes = plt.subplots(figsize=(6.4, 4.8))
    axes.bar(centres - width / 2, tensile, width, color=spl.TENSILE_COLOUR,
             label="tensile")
    axes.bar(centres + width / 2, shear, width, color=spl.SHEAR_COLOUR,
             label="shear")
    axes.set_xticks(edges)
    axes.yaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_xlabel("angle between crack normal and horizontal plane (deg)")
    axes.set_ylabel("cracks up to 80 % post-peak")
    axes.set_title(title_of(run), fontsize=10)
    axes.legend()
    return spl.save(figure, path, fmt, dpi)


def plot_rose(run: sp.Run, path: str, fmt: str, dpi: int, normalise: bool) -> str:
    """Write the rose diagrams of crack dip and azimuth; return the path."""
    cracks = cracks_80(run)
    dip, azimuth = sp.orientation_deg(cracks), sp.azimuth_deg(cracks)
    counts = {mode: int(np.count_nonzero(cracks["mode"] == mode))
              for mode, _, _ in MODES}
    figure, (left, right) = plt.subplots(
        1, 2, figsize=(10, 5), subplot_kw={"projection": "polar"})
    groups = [(dip[cracks["mode"] == mode], colour,
               f"{label} ({counts[mode]})") for mode, colour, label in MODES]
    spl.rose(left, groups, 90.0, 10.0, normalise,
             title="dip of crack normal (0 = horizontal, 90 = vertical)")
    groups = [(azimuth[cracks["mode"] == mode], colour, label)
              for mode, colour, label in MODES]
    spl.rose(right, groups, 180.0, 15.0, normalise, mirror=True,
             title="azimuth of crack normal in the x-y plane")
    left.legend(loc="upper left", bbox_to_anchor=(0.0, -0.05), fontsize=9)
    what = "fraction of each mode" if normalise else "cracks"
    figure.suptitle(f"{title_of(run)}\n{what} up to 80 % post-peak",
                    fontsize=10)
    return spl.save(figure, path, fmt, dpi)


def write_bending_csv(run: sp.Run, summary: Dict[str, Any], path: str) -> bool:
    """bending_share.csv: the distribution at the peak and at 80 %."""
    at_peak = sp.bending_share_histogram(run.cracks, summary["peak_step"])
    if at_peak is None:
        return False
    edges, n_peak = at_peak
    _, n_80 = sp.bending_share_histogram(run.cracks, summary["step_80"])
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["bin_lo", "bin_hi", "n_peak", "n_80"])
        for k in range(len(n_peak)):
            writer.writerow([f"{edges[k]:g}", f"{edges[k + 1]:g}",
                             int(n_peak[k]), int(n_80[k])])
    return True


def text_or_dash(value: Optional[float], template: str) -> str:
    """value formatted by template; '-' for None."""
    return "-" if value is None else template.format(value)


def strength_lines(summary: Dict[str, Any]) -> List[str]:
    """The report lines of the peak strength (or K_IC) of a summary."""
    test = summary["test"]
    at = f" at strain {summary['peak_strain']:.4e}"
    if test == "brazilian":
        load = summary.get("peak_load_n")
        load_text = "" if load is None else f", peak load {load:.4g} N"
        return [f"  peak: BTS sigma_t = 2P/(pi D t) = "
                f"{summary['bts_mpa']:.3f} MPa{at}{load_text}"]
    if test == "triaxial":
        return [f"  peak: sigma1 = {summary['sigma1_peak_mpa']:.3f} MPa at "
                f"sigma3 = {text_or_dash(summary['sigma3_mpa'], '{:.3f}')} "
                f"MPa, deviator {summary['deviator_peak_mpa']:.3f} MPa{at}"]
    if test == "extension":
        return [f"  failure: sigma3 = {summary['sigma3_failure_mpa']:.3f} MPa"
                f" (compression positive) at sigma1 = "
                f"{text_or_dash(summary['sigma1_mpa'], '{:.3f}')} MPa{at}"]
    if test in sp.TOUGHNESS_TESTS:
        return [f"  peak load P = {summary['peak_load_n']:.4g} N{at}: K_IC = "
                f"{summary['kic_mpa_sqrt_m']:.4g} MPa m^0.5 (notch {summary['notch_m'] * 1e3:.3g} mm;"
                f" process zone {summary['fpz_length_m'] * 1e3:.3g} mm ahead of the tip,"
                f" {summary['fpz_width_m'] * 1e3:.3g} mm wide, {summary['fpz_cracks']} cracks)"]
    key = sp.STRENGTH_KEY[test]
    return [f"  peak: {key[:3].upper()} = {summary[key]:.3f} MPa{at}"]


ELASTIC_NAME = {"triaxial": "secant 50 % of deviator from seating-corrected "
                            "origin",
                "extension": "secant 50 % of the rise from -sigma1"}


def elastic_lines(summary: Dict[str, Any]) -> List[str]:
    """The report lines of the moduli and Poisson's ratios of a summary."""
    if summary["test"] in ("brazilian",) + sp.TOUGHNESS_TESTS:
        return []
    name = ELASTIC_NAME.get(summary["test"], "secant 50 %")
    lines = [f"  E: {name} = {text_or_dash(summary['young_gpa'], '{:.3f}')}"
             f" GPa, fit 20-50 % = "
             f"{text_or_dash(summary['young_fit_gpa'], '{:.3f}')} GPa;"
             f" nu = {text_or_dash(summary['poisson'], '{:.3f}')}"
             f" (fit {text_or_dash(summary['poisson_fit'], '{:.3f}')})"]
    if "seating_strain" in summary:
        lines.append(f"  seating strain (zero-stress intercept of the 20-50 %"
                     f" fit): {text_or_dash(summary['seating_strain'], '{:.3e}')}")
    return lines


def bending_lines(run: sp.Run, summary: Dict[str, Any]) -> List[str]:
    """The report lines of the bending share at the peak and at 80 %."""
    lines = []
    for label, step in (("peak", summary["peak_step"]),
                        ("80 %", summary["step_80"])):
        stats = sp.bending_share_stats(run.cracks, step)
        if stats is None:
            continue
        lines.append(
            f"  bending share at {label}: mean {stats['mean']:.3f}"
            f" (tensile {text_or_dash(stats['mean_tensile'], '{:.3f}')},"
            f" shear {text_or_dash(stats['mean_shear'], '{:.3f}')}),"
            f" quartiles {stats['q25']:.3f}/{stats['median']:.3f}/"
            f"{stats['q75']:.3f}, {stats['dominated_pct']:.1f} % of"
            f" {stats['n']} broken bonds bending-dominated (> 0.5)")
    return lines


def report(run: sp.Run, summary: Dict[str, Any]) -> None:
    """Print the run's summary to stdout."""
    lines = [f"run {run.path}: test={summary['test']} chi={summary['chi']} "
             f"tau/sigma={summary['tau_over_sigma']}"]
    lines += strength_lines(summary) + elastic_lines(summary)
    lines += [
        f"  80 % post-peak: strain {summary['strain_80']:.4e}, "
        f"stress {summary['stress_80_mpa']:.3f} MPa",
        f"  cracks at peak: {summary['n_tensile_peak']} tensile, "
        f"{summary['n_shear_peak']} shear, eta = "
        f"{text_or_dash(summary['eta_pct_peak'], '{:.2f}')} %",
        f"  cracks at 80 %: {summary['n_tensile_80']} tensile, "
        f"{summary['n_shear_80']} shear, eta = "
        f"{text_or_dash(summary['eta_pct_80'], '{:.2f}')} %",
    ]
    lines += bending_lines(run, summary)
    if summary["n_bonds_broken_before_loading"] is not None:
        lines.append(f"  bonds broken before loading: "
                     f"{summary['n_bonds_broken_before_loading']:.0f} "
                     f"({100 * summary['bond_loss_share']:.2f} % of the installed)")
    if not summary["reached_80_post_peak"]:
        lines.append("  WARNING: the stress never dropped to 80 % of the peak"
                     " after it; the '80 %' values use the last row")
    lines += [f"  WARNING: {text}" for text in summary["warnings"]]
    print("\n".join(lines))


def write_outputs(run: sp.Run, summary: Dict[str, Any], out_dir: str,
                  args: argparse.Namespace) -> None:
    """Write summary.json, the plots and the tables into out_dir."""
    with open(os.path.join(out_dir, "summary.json"), "w") as handle:
        json.dump(summary, handle, indent=2)
        handle.write("\n")
    fmt, dpi = args.format, args.dpi
    progress(f"plotting stress_strain.{fmt}")
    plot_stress_strain(run, os.path.join(out_dir, "stress_strain"), fmt, dpi)
    progress(f"plotting cracks_vs_strain.{fmt}")
    plot_cracks_vs_strain(run, os.path.join(out_dir, "cracks_vs_strain"), fmt,
                          dpi)
    progress(f"writing crack_orientation.csv/.{fmt}, crack_rose.{fmt}")
    table = orientation_table(run)
    write_orientation_csv(table, os.path.join(out_dir,
                                              "crack_orientation.csv"))
    plot_orientation(run, table, os.path.join(out_dir, "crack_orientation"),
                     fmt, dpi)
    plot_rose(run, os.path.join(out_dir, "crack_rose"), fmt, dpi,
              args.normalise)
    if write_bending_csv(run, summary, os.path.join(out_dir,
                                                    "bending_share.csv")):
        progress("wrote bending_share.csv")


def analyze(args: argparse.Namespace) -> None:
    """Load, summarise and write the outputs of the run args.run_dir."""
    progress(f"loading {args.run_dir}")
    run = sp.load_run(args.run_dir)
    progress(f"{len(run.curve[sp.STEP])} curve rows, "
             f"{len(run.cracks['step'])} cracks")
    summary = sp.summarize(run)
    for text in summary["warnings"]:
        progress(f"WARNING: {text}")
    out_dir = args.out or args.run_dir
    os.makedirs(out_dir, exist_ok=True)
    write_outputs(run, summary, out_dir, args)
    report(run, summary)


def positive_int(text: str) -> int:
    """text as an integer > 0; ArgumentTypeError otherwise."""
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got "
                                         f"{text}")
    return value


def parse_args(argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The options of softbond analyze."""
    parser = argparse.ArgumentParser(
        prog="softbond analyze", description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", metavar="DIR",
                        help="write summary.json, plots and tables here "
                             "(created if missing; default: RUN_DIR)")
    parser.add_argument("--format", choices=spl.FORMATS, default="png",
                        help="figure format (default png)")
    parser.add_argument("--dpi", type=positive_int, default=150,
                        help="figure resolution in dots per inch (default "
                             "150; 6.4x4.8 in figures are 960x720 px)")
    parser.add_argument("--normalise", action="store_true",
                        help="rose diagrams show each mode's fraction of its "
                             "own cracks instead of counts")
    return parser.parse_args(argv)


def main(argv: Optional[Sequence[str]]) -> int:
    """Exit code of softbond analyze: 0, or 2 on an unreadable run."""
    args = parse_args(argv)
    try:
        analyze(args)
    except (sp.RunError, OSError) as error:
        print(f"softbond analyze: error: {error}", file=sys.stderr)
        return 2
    return 0

