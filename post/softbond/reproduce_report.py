"""REPORT.md and plots of examples/reproduce/run (one study per call).

Our mean +- half range over the genesis seeds beside the paper's values, the ratio
ours/paper per point, the paper's qualitative claims checked with numbers, and PNG
plots that overlay the paper's values on ours.
"""

import math
import os
import time

from typing import Dict, List, Tuple

from softbond import engine as sb
from softbond.paper import paper_lookup

INF = float("inf")
QUANTITIES = (("ucs_mpa", "UCS (MPa)"), ("uts_mpa", "UTS (MPa)"), ("ratio", "UCS/UTS"),
              ("eta_sc_80_pct", "η_sc 80 % (%)"), ("eta_st_80_pct", "η_st 80 % (%)"))


def fmt(v):
    return "∞ (shear failure off)" if v == INF else "%g" % v


def val(ms):
    return ms[0] if ms and ms[0] is not None else None


def stats(rows: List[dict], key: str) -> Dict[Tuple, Tuple]:
    """{(chi, varpi): (mean, half range, n)} of column key over seeds."""
    return {k: sb.mean_spread([r[key] for r in g])
            for k, g in sb.group(rows, ("chi", "varpi")).items()}


def report(study: str, a, rows: List[dict], pv: List[dict], out_dir: str, wall_total: float,
           grid: List[Tuple[float, float]]) -> str:
    """REPORT.md of one study: rows (pair_row of each point and seed), pv (paper.paper_values),
    grid the study's (chi, varpi) points, so that points not run yet show as "–" and verdicts
    over a partial series say so."""
    keys = sorted({(r["chi"], r["varpi"]) for r in rows} | set(grid), key=lambda k: (k[1], k[0]))
    st = {q: stats(rows, q) for q, _ in QUANTITIES + (("young_gpa", ""),)}
    paper = {q: paper_lookup(pv, study, q) for q, _ in QUANTITIES}
    n_grid = len(grid) * a.seeds
    loads = [r.get("load") for r in rows if r.get("load") is not None]
    lines = [
        "# %s: our results beside Ma & Huang" % study,
        "",
        "Made by `examples/reproduce/run --study %s --scale %s --seeds %d%s` "
        "(%s UTC). %d of %d grid points × seeds have results; the sum of the tests' wall "
        "times is %s (tests ran side by side on a 2-core machine shared with other work, "
        "so wall times are upper bounds)."
        % (study, a.scale, a.seeds, " --material " + a.material if a.material else "",
           time.strftime("%Y-%m-%d %H:%M", time.gmtime()), len(rows), n_grid,
           sb.fmt_hms(wall_total)),
        "",
        "Values are our mean ± half range over the genesis seeds (a single number: one "
        "seed). `–`: the test did not get past its peak, or has not run yet. "
        "ours/paper is the ratio of the means.",
        "",
    ]
    lines += table(keys, st, paper)
    lines += ["", "## The paper's claims, checked", ""]
    lines += CLAIMS[study](keys, st, paper, rows)
    plots = PLOTS[study](keys, st, paper, rows, out_dir, a)
    lines += ["", "## Plots", ""] + ["![%s](%s)" % (p, p) for p in plots]
    lines += ["", "## Runs", "", "`results.csv` holds one row per point and seed (strengths, "
              "E, ν, peak strains, η at the peak and at 80 % post-peak, crack counts by mode, "
              "steps, stop reasons, wall and CPU time, porosity, coordination, bonds).", ""]
    return "\n".join(lines) + "\n"


def table(keys, st, paper):
    head = "| χ | ϖ | UCS (MPa) | paper | UTS (MPa) | paper | UCS/UTS | paper | ours/paper | " \
           "E (GPa) | η_sc 80 % | paper | η_st 80 % | paper |"
    out = [head, "|" + "---|" * 14]
    for k in keys:
        pr = paper["ratio"].get(k)
        ours = val(st["ratio"].get(k))
        rel = "%.2f" % (ours / pr) if ours and pr else "–"
        cells = [fmt(k[0]), fmt(k[1])]
        for q in ("ucs_mpa", "uts_mpa", "ratio"):
            cells += [drv_pm(st[q].get(k)), pv_cell(paper[q].get(k))]
        cells += [rel, drv_pm(st["young_gpa"].get(k))]
        for q in ("eta_sc_80_pct", "eta_st_80_pct"):
            cells += [drv_pm(st[q].get(k)), pv_cell(paper[q].get(k))]
        out.append("| " + " | ".join(cells) + " |")
    return out


def drv_pm(ms, digits=3):
    if not ms or ms[0] is None:
        return "–"
    m, s, n = ms
    return ("%.*g ± %.2g" % (digits, m, s)) if n > 1 else "%.*g" % (digits, m)


def pv_cell(v):
    return "%g" % v if v is not None else ""


def verdict(ok):
    return "**holds**" if ok else "**does not hold**"


def unmeasured(keys, st, varpi):
    """A note naming the grid's χ at this ϖ that have no ratio yet: a verdict over a
    partial series is provisional."""
    miss = sorted(c for c, w in keys if w == varpi and not val(st["ratio"].get((c, w))))
    if not miss:
        return ""
    return " (provisional: no ratio yet at χ = %s)" % ", ".join("%g" % c for c in miss)


# ----------------------------------------------------------------------------
# Claims
# ----------------------------------------------------------------------------

def series(st, q, varpi=None, chi=None):
    """[(x, mean)] along chi (varpi fixed) or along varpi (chi fixed), sorted."""
    out = []
    for (c, w), ms in st[q].items():
        if ms[0] is None:
            continue
        if varpi is not None and w == varpi:
            out.append((c, ms[0]))
        if chi is not None and c == chi:
            out.append((w, ms[0]))
    return sorted(out)


# Where the measurements of what sets the factor ours/paper are (the attribution study, examples/genesis/STUDY.md).
WHY_FACTOR = (" The factor is the same with brittle bonds, at both specimen sizes and after "
              "calibration. What moves it (the bending term of Eq. 1: β̄ = 0 raises the ratio "
              "by 87 %; platen friction 0.5: +11.5 %) and what does not (size, radius range, "
              "carving, confining stress, damping) was measured in examples/genesis/STUDY.md; "
              "summary in examples/reproduce/results/README.md.")


def paper_peak(paper: Dict[str, Dict[Tuple, float]], varpi: float) -> Tuple[float, float]:
    """(chi*, ratio) of the paper's largest UCS/UTS at this varpi (paper_values.csv)."""
    return max(((c, v) for (c, w), v in paper["ratio"].items() if w == varpi),
               key=lambda x: x[1])


def paper_first_shear(paper: Dict[str, Dict[Tuple, float]], q: str, varpi: float) -> float:
    """Smallest chi at which the paper's shear share q exceeds 0 at this varpi."""
    return min(c for (c, w), v in paper[q].items() if w == varpi and v > 0)


def claims_table3(keys, st, paper, rows):
    out = []
    rel = [(k, val(st["ratio"].get(k)) / paper["ratio"][k]) for k in keys
           if val(st["ratio"].get(k)) and paper["ratio"].get(k)]
    if rel:
        worst = max(rel, key=lambda x: abs(x[1] - 1))
        within = sum(1 for _, r in rel if abs(r - 1) <= 0.15)
        out.append("- Each ratio within 15 %% of Table 3 (the reproduction's target): %d of %d points; "
                   "ours/paper ranges %.2f – %.2f (worst at χ = %g). %s%s"
                   % (within, len(rel), min(r for _, r in rel), max(r for _, r in rel),
                      worst[0][0], verdict(within == len(rel)),
                      "" if within == len(rel) else WHY_FACTOR))
    s = series(st, "ratio", varpi=10.0)
    chi_star, top = paper_peak(paper, 10.0)
    if len(s) >= 3:
        best = max(s, key=lambda x: x[1])
        out.append("- The ratio peaks at χ* ≈ %g for ϖ = 10 (paper: %g at χ = %g): ours "
                   "peaks at χ = %g with %.3g. %s%s" % (chi_star, top, chi_star, best[0], best[1],
                                                        verdict(15 <= best[0] <= 25),
                                                        unmeasured(keys, st, 10.0)))
    u = series(st, "ucs_mpa", varpi=10.0)
    t = series(st, "uts_mpa", varpi=10.0)
    if len(u) >= 2:
        mono = all(b[1] >= a[1] for a, b in zip(u, u[1:]))
        out.append("- UCS rises with χ at ϖ = 10: %s (%s)." % (
            "yes" if mono else "no", ", ".join("%g: %.3g" % x for x in u)))
    if len(t) >= 2:
        out.append("- UTS along χ at ϖ = 10: %s MPa." % ", ".join("%g: %.3g" % x for x in t))
    es = series(st, "eta_st_80_pct", varpi=10.0)
    first = [c for c, e in es if e > 0]
    if es:
        out.append("- η_st first exceeds 0 at χ = %s (paper: %g, i.e. above χ* = %g)."
                   % ("%g" % first[0] if first else "none in the grid",
                      paper_first_shear(paper, "eta_st_80_pct", 10.0), chi_star))
    return out or ["- No finished points yet."]


# (chi, varpi from which the paper's Fig. 6 ratio is on its plateau): the §4 rows of
# paper_values.csv, which give the plateau's value.
PLATEAU_REACHED_AT = ((0.0, 2.0), (2.0, 6.67), (6.67, 10.0))


def claims_fig6(keys, st, paper, rows):
    out = []
    for chi, wp in PLATEAU_REACHED_AT:
        pv = paper["ratio"][(chi, wp)]
        s = series(st, "ratio", chi=chi)
        if len(s) < 2:
            continue
        top = s[-1][1]
        reach = min((w for w, r in s if all(r2 >= 0.95 * top for w2, r2 in s if w2 >= w)),
                    default=None)
        out.append("- χ = %g: plateau (ratio at the largest ϖ) %.3g (paper %.3g), reached "
                   "(every larger ϖ within 5 %% of it) from ϖ = %s (paper %g). %s"
                   % (chi, top, pv, "%g" % reach if reach is not None else "–", wp,
                      verdict(reach is not None and abs(math.log(reach / wp)) <= math.log(2.1))))
    for w in (1.0, 0.33):
        vals = [r for (c, ww), ms in st["ratio"].items() if ww == w and ms[0] for r in [ms[0]]]
        if len(vals) >= 2:
            spread = (max(vals) - min(vals)) / (sum(vals) / len(vals))
            out.append("- ϖ = %g: the ratio is independent of χ (paper): spread over χ %.1f %% "
                       "of the mean (criterion 15 %%). %s" % (w, 100 * spread,
                                                             verdict(spread <= 0.15)))
    sc = [ms[0] for (c, w), ms in st["eta_sc_80_pct"].items() if w == 0.33 and ms[0] is not None]
    stt = [ms[0] for (c, w), ms in st["eta_st_80_pct"].items() if w == 0.33 and ms[0] is not None]
    if sc or stt:
        low = min(sc + stt)
        out.append("- ϖ = 0.33 gives ≈ 100 %% shear cracks: η_sc %s, η_st %s. %s"
                   % (", ".join("%.1f" % x for x in sc), ", ".join("%.1f" % x for x in stt),
                      verdict(low >= 90)))
    for chi in (0, 2, 6.67):
        zc = zero_from(series(st, "eta_sc_80_pct", chi=chi))
        zt = zero_from(series(st, "eta_st_80_pct", chi=chi))
        if zc is not None or zt is not None:
            out.append("- χ = %g: η_st is 0 from ϖ = %s, η_sc from ϖ = %s (paper: η_st reaches "
                       "0 at a smaller ϖ). %s" % (chi, fmt_opt(zt), fmt_opt(zc), verdict(
                           zt is not None and (zc is None or zt <= zc))))
    return out or ["- No finished points yet."]


def zero_from(s):
    """Smallest x from which every value is 0 (None if the last is not 0)."""
    best = None
    for x, v in reversed(s):
        if v > 0:
            break
        best = x
    return best


def fmt_opt(v):
    return "%g" % v if v is not None else "never (in the grid)"


def claims_fig11(keys, st, paper, rows):
    out = []
    for w in (3.33, 10.0):
        chi_p = paper_peak(paper, w)[0]
        s = series(st, "ratio", varpi=w)
        if len(s) >= 3:
            best = max(s, key=lambda x: x[1])
            out.append("- ϖ = %g: the ratio peaks at χ* ≈ %g (paper): ours at χ = %g (%.3g). %s%s"
                       % (w, chi_p, best[0], best[1],
                          verdict(0.5 * chi_p <= best[0] <= 2.5 * chi_p and best[0] != s[-1][0]),
                          unmeasured(keys, st, w)))
    for w in (20.0, INF):
        s = series(st, "ratio", varpi=w)
        if len(s) >= 3:
            mono = all(b[1] >= 0.98 * a[1] for a, b in zip(s, s[1:]))
            out.append("- ϖ = %s: the ratio rises monotonically with χ (paper; 2 %% slack for "
                       "seed noise): %s. %s%s" % (fmt(w), ", ".join("%g: %.3g" % x for x in s),
                                                  verdict(mono), unmeasured(keys, st, w)))
    worst = None
    for chi in (0, 1, 2, 5, 10, 20):
        vals = [ms[0] for (c, w), ms in st["uts_mpa"].items() if c == chi and ms[0]]
        if len(vals) >= 2:
            spread = (max(vals) - min(vals)) / (sum(vals) / len(vals))
            worst = max(worst or (0, 0), (spread, chi))
    if worst:
        out.append("- UTS does not depend on ϖ for χ ≤ 20 (paper): the largest spread over ϖ "
                   "is %.1f %% of the mean, at χ = %g (criterion 10 %%, about twice our "
                   "seed scatter). %s" % (100 * worst[0], worst[1], verdict(worst[0] <= 0.10)))
    return out or ["- No finished points yet."]


CLAIMS = {"table3": claims_table3, "fig6": claims_fig6, "fig11": claims_fig11}


# ----------------------------------------------------------------------------
# Plots
# ----------------------------------------------------------------------------

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def line_plot(out_dir, name, title, xlabel, ylabel, curves, logx=False):
    """curves: [(label, [(x, mean, spread)], [(x, paper)])]; returns the file name."""
    from softbond import plots
    fig, ax = _plt().subplots(figsize=(7, 4.8), dpi=110)
    for i, (label, ours, paper) in enumerate(curves):
        xs, ys, es = zip(*ours) if ours else ((), (), ())
        px, py = zip(*paper) if paper else (None, None)
        plots.overlay(xs, ys, es, px, py, xlabel, ylabel, title, "ours, %s" % label,
                      "paper, %s" % label, axes=ax, colour_ours="C%d" % i,
                      colour_paper="C%d" % i, paper_marker_size=7, legend_fontsize=8)
    if logx:
        ax.set_xscale("symlog", linthresh=1.0)
    plots.save(fig, os.path.join(out_dir, name), dpi=110)
    return name


def along(st, paper, q, varpi=None, chi=None):
    ours = []
    for (c, w), ms in sorted(st[q].items()):
        if ms[0] is None:
            continue
        if varpi is not None and w == varpi:
            ours.append((c, ms[0], ms[1] or 0.0))
        if chi is not None and c == chi:
            ours.append((w, ms[0], ms[1] or 0.0))
    pp = [(c if varpi is not None else w, v) for (c, w), v in sorted(paper.get(q, {}).items())
          if (varpi is not None and w == varpi) or (chi is not None and c == chi)]
    return sorted(ours), sorted(pp)


def plots_table3(keys, st, paper, rows, out_dir, a):
    out = []
    for q, ylabel, name in (("ratio", "UCS/UTS", "ratio_vs_chi.png"),
                            ("ucs_mpa", "UCS (MPa)", "ucs_vs_chi.png"),
                            ("uts_mpa", "UTS (MPa)", "uts_vs_chi.png")):
        o, p = along(st, paper, q, varpi=10.0)
        out.append(line_plot(out_dir, name, "Table 3 (ϖ = 10): %s vs χ" % ylabel, "χ", ylabel,
                             [("ϖ = 10", o, p)], logx=True))
    curves = []
    for q, lab in (("eta_sc_80_pct", "η_sc"), ("eta_st_80_pct", "η_st")):
        o, p = along(st, paper, q, varpi=10.0)
        curves.append((lab, o, p))
    out.append(line_plot(out_dir, "eta_vs_chi.png", "Table 3 (ϖ = 10): shear cracks at 80 % "
                         "post-peak", "χ", "shear micro-cracks (%)", curves, logx=True))
    return out


def plots_fig6(keys, st, paper, rows, out_dir, a):
    out = []
    curves = [("χ = %g" % chi,) + along(st, paper, "ratio", chi=chi) for chi in (0, 2, 6.67)]
    out.append(line_plot(out_dir, "ratio_vs_varpi.png", "Fig. 6: UCS/UTS vs ϖ", "ϖ = τ̄c/σ̄c",
                         "UCS/UTS", curves, logx=True))
    for q, lab, name in (("eta_sc_80_pct", "η_sc (compression)", "eta_sc_vs_varpi.png"),
                         ("eta_st_80_pct", "η_st (tension)", "eta_st_vs_varpi.png")):
        curves = [("χ = %g" % chi,) + along(st, paper, q, chi=chi) for chi in (0, 2, 6.67)]
        out.append(line_plot(out_dir, name, "Fig. 7: %s at 80 %% post-peak" % lab, "ϖ",
                             "shear micro-cracks (%)", curves, logx=True))
    out += rose_plots(rows, out_dir, a)
    return out


def plots_fig11(keys, st, paper, rows, out_dir, a):
    out = []
    ws = (3.33, 10.0, 20.0, INF)
    for q, ylabel, name, title in (("ucs_mpa", "UCS (MPa)", "ucs_vs_chi.png", "Fig. 11a"),
                                   ("uts_mpa", "UTS (MPa)", "uts_vs_chi.png", "Fig. 11b"),
                                   ("ratio", "UCS/UTS", "ratio_vs_chi.png", "Fig. 13")):
        curves = [("ϖ = %s" % ("∞" if w == INF else "%g" % w),) + along(st, paper, q, varpi=w)
                  for w in ws]
        out.append(line_plot(out_dir, name, "%s: %s vs χ" % (title, ylabel), "χ", ylabel,
                             curves, logx=True))
    curves = []
    for w in (3.33, 10.0):
        for q, lab in (("eta_sc_80_pct", "η_sc"), ("eta_st_80_pct", "η_st")):
            curves.append(("%s, ϖ = %g" % (lab, w),) + along(st, paper, q, varpi=w))
    out.append(line_plot(out_dir, "eta_vs_chi.png", "Fig. 12: shear cracks at 80 % post-peak",
                         "χ", "shear micro-cracks (%)", curves, logx=True))
    return out


PLOTS = {"table3": plots_table3, "fig6": plots_fig6, "fig11": plots_fig11}


def crack_dips(run_dir, step_limit):
    """Dip of each crack normal from the horizontal plane [deg], by mode, up to a step."""
    import csv
    dips = {1: [], 2: []}
    path = os.path.join(run_dir, "cracks.csv")
    if not os.path.isfile(path):
        return dips
    with open(path) as f:
        for r in csv.DictReader(row for row in f if not row.startswith("#")):
            if step_limit is not None and float(r["step"]) > step_limit:
                continue
            nz = min(1.0, abs(float(r["nz"])))
            dips.setdefault(int(float(r["mode"])), []).append(math.degrees(math.asin(nz)))
    return dips


ROSE_CHI, ROSE_VARPI = 6.67, (3.33, 0.33)


def rose_name(varpi: float) -> str:
    """The file name of the Fig. 10 rose plot at varpi."""
    return "rose_dip_varpi_%g.png" % varpi


def rose_names_of_rows(rows: List[dict]) -> List[str]:
    """The rose plots rose_plots makes for these rows (results.csv): one per varpi whose
    seed-1 direct tension test at chi = 6.67 ran."""
    return [rose_name(w) for w in ROSE_VARPI
            if any(r["chi"] == ROSE_CHI and r["varpi"] == w and r["seed"] == 1
                   and r["uts_stop"] != "missing" for r in rows)]


def rose_plots(rows, out_dir, a):
    """Fig. 10: crack-normal dip in direct tension at chi = 6.67, varpi = 3.33 and 0.33 (with
    --report-from: the names of the plots the study makes for these rows, not made here)."""
    if getattr(a, "report_from", None):
        return rose_names_of_rows(rows)
    plt = _plt()
    runs = os.path.join(os.path.dirname(out_dir), "runs")
    out = []
    for w in ROSE_VARPI:
        found = None
        for d in sorted(os.listdir(runs)) if os.path.isdir(runs) else []:
            if not d.startswith("uts-"):
                continue
            res = sb.read_json(os.path.join(runs, d, "result.json"))
            if res and res["point"].get("chi") == ROSE_CHI and res["point"].get("varpi") == w \
                    and res["point"].get("seed") == 1 and res["identity"]["sample"]["size"] == \
                    sb.SCALES[a.scale]:
                found = (os.path.join(runs, d), res)
        if not found:
            continue
        step80 = found[1].get("summary", {}).get("step_80")
        dips = crack_dips(found[0], step80)
        fig = plt.figure(figsize=(8, 4), dpi=110)
        ax1 = fig.add_subplot(1, 2, 1, projection="polar")
        ax2 = fig.add_subplot(1, 2, 2)
        bins = [10 * i for i in range(10)]
        for mode, color, lab in ((1, "tab:blue", "tensile"), (2, "tab:green", "shear")):
            vals = dips.get(mode, [])
            counts = [sum(1 for v in vals if b <= v < b + 10 or (b == 80 and v == 90))
                      for b in bins[:-1]]
            theta = [math.radians(b + 5) for b in bins[:-1]]
            ax1.bar(theta, counts, width=math.radians(10), color=color, alpha=0.6, label=lab,
                    bottom=0)
            ax2.bar([b + 5 for b in bins[:-1]], counts, width=9, color=color, alpha=0.6,
                    label="%s (%d)" % (lab, len(vals)))
        ax1.set_thetamin(0)
        ax1.set_thetamax(90)
        ax1.set_title("dip of crack normals (deg)", fontsize=9)
        ax2.set_xlabel("angle between crack normal and horizontal plane (deg)")
        ax2.set_ylabel("micro-cracks")
        ax2.legend(fontsize=8)
        fig.suptitle("Fig. 10: direct tension, χ = 6.67, ϖ = %g, seed 1, 80 %% post-peak" % w)
        fig.tight_layout()
        name = rose_name(w)
        fig.savefig(os.path.join(out_dir, name))
        plt.close(fig)
        out.append(name)
    return out
