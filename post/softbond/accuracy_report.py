"""RESULTS.md, results.csv and the error-against-cost plots of examples/accuracy-cost/run.

Errors are relative to the reference setting (same sample, same bond seeds), in
per cent; eta_sc (the shear share of the cracks, already a per cent) is given
as a difference in percentage points.  The scatter beside every error is the
half range of the same quantity over the noise floor (3 genesis seeds x 2
bond-strength seeds at the reference), in the same unit; an error whose size is
below it is marked "n.s." (not significant).  Speed-ups are CPU-time ratios
(wall times on a loaded machine are upper bounds); "steps ratio" is the
reference's step count over the setting's, the load-independent part of the cost
on the same specimen.
"""

import math
import os
import platform
import re
import time
from typing import Any, Dict, List, NamedTuple, Optional, Tuple

from softbond import engine as sb

# quantity: (column, label, unit of the error, tests it is reported for)
QUANTITIES = [
    ("strength_mpa", "strength", "%", ("ucs", "uts", "triaxial", "brazilian")),
    ("young_gpa", "E", "%", ("ucs",)),
    ("poisson", "nu", "%", ("ucs",)),
    ("peak_strain", "peak strain", "%", ("ucs", "uts", "triaxial", "brazilian")),
    ("eta_sc_pct", "eta_sc", "pp", ("ucs", "triaxial")),
    ("cracks_80", "cracks", "%", ("ucs", "uts", "triaxial", "brazilian")),
]
CSV_COLUMNS = ["knob", "value", "test", "gseed", "bseed", "strength_mpa", "young_gpa",
               "poisson", "peak_strain", "eta_sc_pct", "cracks_80", "steps", "wall_s",
               "cpu_s", "rss_mb", "np", "dt_fraction", "critical_step_s", "timestep_s",
               "stop_reason", "n_particles", "d_over_dmean", "load_start", "load_end"]
KNOB_TITLES = {
    "rate": "Loading strain rate [1/s]",
    "dtfrac": "Time step [fraction of the printed critical step]",
    "alpha": "Local damping alpha [-]",
    "resolution": "Resolution: specimen diameter / mean particle diameter [-]",
    "rotation": "Frame rotation",
    "friction": "Point-contact friction spring (history: LIGGGHTS's, not spin-objective)",
    "effects": "Effects switched off",
    "np": "MPI ranks (cost only; strengths must agree within the scatter)",
}


class PresetRows(NamedTuple):
    """What the preset and model-option tables list (accuracy_cost's grid)."""
    presets: Dict[str, dict]             # name: {rate, dtfrac, alpha, rotation}
    preset_order: Tuple[str, ...]
    candidates: Tuple[Tuple[float, float], ...]   # (rate [1/s], time-step fraction)
    berea_options: Tuple[str, ...]       # names of the model options


CRIT_RE = re.compile(r"critical time step (\S+) s .*timestep (\S+) s = (\S+) of it")


def critical_step(res: dict) -> Tuple[Optional[float], Optional[float]]:
    """(critical step [s], used fraction of it) from the run's log.lammps: the
    first report made at the run's own time step (test.json timestep_s)."""
    log = os.path.join(res.get("run_dir", ""), "log.lammps")
    dt = res.get("test_json", {}).get("timestep_s")
    try:
        with open(log, errors="replace") as f:
            for line in f:
                m = CRIT_RE.search(line)
                if m and dt and abs(float(m.group(2)) - dt) <= 1e-5 * dt:
                    return float(m.group(1)), float(m.group(3))
    except OSError:
        pass
    return None, None


def row_of(job, point, res):
    s = (res or {}).get("summary", {}) if res and "error" not in res else {}
    strength = sb.strength_mpa(res) if res else None
    ok = strength is not None
    crit, frac = critical_step(res) if res and "error" not in res else (None, None)
    smp = (res or {}).get("sample", {})
    rmean = smp.get("radius_mean_m")
    tj = (res or {}).get("test_json", {})
    cracks = None
    if ok and s.get("n_tensile_80") is not None:
        cracks = s["n_tensile_80"] + s.get("n_shear_80", 0)
    return {
        "knob": point["knob"], "value": point["value"], "test": job.test,
        "gseed": point["gseed"], "bseed": point["bseed"], "strength_mpa": strength,
        "young_gpa": s.get("young_gpa") if ok else None,
        "poisson": s.get("poisson") if ok else None,
        "peak_strain": s.get("peak_strain") if ok else None,
        "eta_sc_pct": s.get("eta_pct_80") if ok else None,
        "cracks_80": cracks,
        "steps": (res or {}).get("stop", {}).get("final_step"),
        "wall_s": (res or {}).get("wall_s"), "cpu_s": (res or {}).get("cpu_s"),
        "rss_mb": (res or {}).get("peak_rss_kb", 0) / 1024.0 if res and "peak_rss_kb" in res
        else None,
        "np": job.np, "dt_fraction": frac, "critical_step_s": crit,
        "timestep_s": tj.get("timestep_s"),
        "stop_reason": (res or {}).get("stop", {}).get("stop_reason",
                                                        "failed" if res else "not run"),
        "n_particles": smp.get("n_particles"),
        "d_over_dmean": smp["diameter_m"] / (2 * rmean) if rmean and "diameter_m" in smp
        else None,
        "load_start": (res or {}).get("load_start"), "load_end": (res or {}).get("load_end"),
        "done": res is not None and "error" not in res,
    }


def collect(jobs, results):
    rows = []
    for j in jobs:
        for p in j.points:
            rows.append(row_of(j, p, results.get(j.key)))
    return rows


def find(rows, knob, value, test):
    for r in rows:
        if r["knob"] == knob and r["value"] == value and r["test"] == test:
            return r
    return None


def reference(rows, test):
    return find(rows, "reference", "-", test)


def noise(rows, test, col):
    """(mean, half range, n) over the noise floor (reference included)."""
    vals = [r[col] for r in rows if r["test"] == test and r["knob"] in ("noise", "reference")
            and r[col] is not None]
    return sb.mean_spread(vals)


def error(value, ref, unit):
    if value is None or ref is None or (unit == "%" and ref == 0):
        return None
    return value - ref if unit == "pp" else 100.0 * (value - ref) / abs(ref)


def scatter(rows, test, col, unit):
    m, half, n = noise(rows, test, col)
    if m is None or n < 2:
        return None, n
    return (half if unit == "pp" else 100.0 * half / abs(m)), n


def fmt_err(err, sc):
    if err is None:
        return "–"
    text = "%+.2f" % err
    return text + " n.s." if sc is not None and abs(err) < sc else text


def fmt(v, spec="%.4g"):
    return "–" if v is None else spec % v


# ----------------------------------------------------------------------------
# Tables
# ----------------------------------------------------------------------------

def knob_table(rows, knob, values, refv, tests):
    lines = ["### %s" % KNOB_TITLES.get(knob, knob), ""]
    head = ["setting", "test"] + ["%s (%s)" % (q[1], q[2]) for q in QUANTITIES] + \
        ["dt/crit", "steps", "CPU s", "wall s", "RSS MB", "steps ratio", "speed-up (CPU)"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for test in tests:
        ref = reference(rows, test)
        if ref is None or not ref["done"]:
            continue
        sc = {q[0]: scatter(rows, test, q[0], q[2])[0] for q in QUANTITIES}
        cells = ["scatter", test] + [fmt(sc[q[0]], "±%.2f") if test in q[3] else ""
                                     for q in QUANTITIES] + [""] * 7
        lines.append("| " + " | ".join(cells) + " |")
        for v in values:
            r = ref if v == refv else find(rows, knob, v, test)
            if r is None:
                continue
            name = "%s (reference)" % v if v == refv else str(v)
            if not r["done"]:
                lines.append("| %s | %s | %s |" % (name, test, r["stop_reason"]))
                continue
            errs = [("0" if v == refv else fmt_err(error(r[q[0]], ref[q[0]], q[2]), sc[q[0]]))
                    if test in q[3] else "" for q in QUANTITIES]
            speed = ref["cpu_s"] / r["cpu_s"] if r["cpu_s"] else None
            steps = ref["steps"] / r["steps"] if r["steps"] else None
            lines.append("| " + " | ".join(
                [name, test] + errs + [fmt(r["dt_fraction"], "%.3f"), fmt(r["steps"], "%d"),
                                       fmt(r["cpu_s"], "%.0f"), fmt(r["wall_s"], "%.0f"),
                                       fmt(r["rss_mb"], "%.0f"), fmt(steps, "%.2f"),
                                       fmt(speed, "%.2f")]) + " |")
    lines.append("")
    return lines


def convergence_table(rows, values, refv, tests):
    """The rate knob against its slowest rate: how far each rate is from the
    converged (quasi-static) answer, besides its error against the reference."""
    slow = min(values)
    lines = ["Against the slowest rate (%g /s), the closest to quasi-static loading:" % slow,
             "", "| rate [1/s] | test | strength (%%) | E (%%) | peak strain (%%) | "
             "CPU s | speed-up against %g /s |" % slow, "|---|---|---|---|---|---|---|"]
    for test in tests:
        get = {v: reference(rows, test) if v == refv else find(rows, "rate", v, test)
               for v in values}
        base = get[slow]
        if base is None or not base["done"]:
            continue
        cols = ("strength_mpa", "young_gpa", "peak_strain")
        reported = {q[0]: test in q[3] for q in QUANTITIES}
        sc = {q: scatter(rows, test, q, "%")[0] for q in cols}
        for v in values:
            r = get[v]
            if r is None or not r["done"]:
                continue
            errs = [fmt_err(error(r[q], base[q], "%"), sc[q]) if reported[q] else ""
                    for q in cols]
            speed = base["cpu_s"] / r["cpu_s"] if r["cpu_s"] else None
            lines.append("| " + " | ".join([str(v), test] + errs + [
                fmt(r["cpu_s"], "%.0f"), fmt(speed, "%.2f")]) + " |")
    return lines + [""]


def pair_cost(rows, knob, value):
    c = find(rows, knob, value, "ucs"), find(rows, knob, value, "uts")
    if not all(r and r["done"] for r in c):
        return None, None, None, None
    return (c[0]["strength_mpa"], c[1]["strength_mpa"], c[0]["cpu_s"] + c[1]["cpu_s"],
            c[0]["wall_s"] + c[1]["wall_s"])


def preset_table(rows, grid: PresetRows):
    lines = ["## Presets on the quick Berea pair (D = 24 mm, genesis seed 1, bond seed 4711)",
             "", "Errors and speed-ups against `publication`; the scatter is the noise "
             "floor's (D/d = 8 specimen, above).", ""]
    pub = pair_cost(rows, "preset", "publication")
    head = ["preset", "rate [1/s]", "dt / critical", "alpha", "UCS MPa", "UTS MPa",
            "UCS err %", "UTS err %", "steps (pair)", "CPU s (pair)", "wall s (pair)",
            "speed-up (CPU)"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    sc_c = scatter(rows, "ucs", "strength_mpa", "%")[0]
    sc_t = scatter(rows, "uts", "strength_mpa", "%")[0]
    entries = [("preset", n, grid.presets[n]) for n in grid.preset_order]
    entries += [("candidate", "rate %g, dt %g" % c, {"rate": c[0], "dtfrac": c[1],
                                                     "alpha": 0.7}) for c in grid.candidates]
    for knob, name, p in entries:
        c, t, cpu, wall = pair_cost(rows, knob, name)
        if c is None:
            lines.append("| %s | %g | %g | %g | not run yet |" % (name, p["rate"], p["dtfrac"],
                                                                  p["alpha"]))
            continue
        frac = find(rows, knob, name, "ucs")["dt_fraction"]
        steps = find(rows, knob, name, "ucs")["steps"] + find(rows, knob, name, "uts")["steps"]
        ec = error(c, pub[0], "%") if pub[0] else None
        et = error(t, pub[1], "%") if pub[1] else None
        speed = pub[2] / cpu if pub[2] else None
        lines.append("| " + " | ".join([
            name if knob == "preset" else "(%s)" % name, "%g" % p["rate"], fmt(frac, "%.3f"),
            "%g" % p["alpha"], fmt(c, "%.2f"), fmt(t, "%.3f"), fmt_err(ec, sc_c),
            fmt_err(et, sc_t), "%d" % steps, fmt(cpu, "%.0f"), fmt(wall, "%.0f"),
            fmt(speed, "%.2f")]) + " |")
    lines.append("")
    return lines


def berea_option_table(rows, grid: PresetRows):
    """Model options on the quick Berea pair against the same pair with the defaults
    (the `standard` preset's point: exact rotation, LIGGGHTS's friction spring)."""
    lines = ["## Model options on the quick Berea pair (D = 24 mm, standard preset)", "",
             "Errors against the same pair with the defaults (`standard`); the scatter is "
             "the noise floor's (D/d = 8 specimen).", "",
             "| option | UCS MPa | UTS MPa | UCS err % | UTS err % | CPU s (pair) | "
             "speed-up (CPU) |", "|---|---|---|---|---|---|---|"]
    base = pair_cost(rows, "preset", "standard")
    sc_c = scatter(rows, "ucs", "strength_mpa", "%")[0]
    sc_t = scatter(rows, "uts", "strength_mpa", "%")[0]
    for name in grid.berea_options:
        c, t, cpu, _ = pair_cost(rows, "berea option", name)
        if c is None or base[0] is None:
            lines.append("| %s | not run yet |" % name)
            continue
        lines.append("| " + " | ".join([
            name, fmt(c, "%.2f"), fmt(t, "%.3f"), fmt_err(error(c, base[0], "%"), sc_c),
            fmt_err(error(t, base[1], "%"), sc_t), fmt(cpu, "%.0f"),
            fmt(base[2] / cpu if cpu else None, "%.2f")]) + " |")
    return lines + [""]


def machine_lines(rows):
    loads = [r[k] for r in rows for k in ("load_start", "load_end") if r.get(k) is not None]
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    done = [r for r in rows if r["done"]]
    text = ["Machine: %s, %d cores (%s). Load average (1 min) at the start and end of "
            "the runs: %s to %s, mean %s: the machine was shared, so wall times are upper "
            "bounds and speed-ups use CPU time." % (
                cpu, os.cpu_count() or 0, platform.platform(),
                fmt(min(loads) if loads else None, "%.1f"),
                fmt(max(loads) if loads else None, "%.1f"),
                fmt(sum(loads) / len(loads) if loads else None, "%.1f")),
            "", "Tests finished: %d of %d grid points; CPU time in all %.0f s, wall %.0f s."
            % (len(done), len(rows), sum(r["cpu_s"] or 0 for r in done),
               sum(r["wall_s"] or 0 for r in done)), ""]
    return text


# ----------------------------------------------------------------------------
# Plots
# ----------------------------------------------------------------------------

MARKERS = {"rate": "o", "dtfrac": "s", "alpha": "^", "resolution": "D", "rotation": "v",
           "effects": "X", "np": "P"}


def pareto(points):
    """Points (cost, |error|) not dominated by a cheaper, more accurate one."""
    front, best = [], math.inf
    for c, e in sorted(points):
        if e < best:
            front.append((c, e))
            best = e
    return front


def plot(rows, col, label, unit, test, knobs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401
    ref = reference(rows, test)
    if ref is None or not ref["done"] or ref[col] is None:
        return False
    sc, n = scatter(rows, test, col, unit)
    fig, ax = plt.subplots(figsize=(7, 4.6))
    pts, shown = [], []
    for knob in knobs:
        xs, ys, names = [], [], []
        for r in rows:
            if r["knob"] != knob or r["test"] != test or not r["done"] or r[col] is None:
                continue
            e = error(r[col], ref[col], unit)
            xs.append(r["cpu_s"])
            ys.append(abs(e))
            names.append(str(r["value"]))
        if not xs:
            continue
        ax.scatter(xs, ys, marker=MARKERS.get(knob, "o"), s=46, label=knob, zorder=3)
        for x, y, t in zip(xs, ys, names):
            ax.annotate(t, (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
        if knob != "resolution":  # another specimen: its "error" is the size effect
            pts += list(zip(xs, ys))
        shown += ys
    ax.scatter([ref["cpu_s"]], [0.0], marker="*", s=160, color="k", label="reference", zorder=4)
    pts.append((ref["cpu_s"], 0.0))
    front = pareto(pts)
    ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1, zorder=2,
            drawstyle="steps-post", label="Pareto front (cheapest for its error)")
    if sc is not None:
        ax.axhspan(0, sc, color="0.85", zorder=1, label="seed scatter (n = %d)" % n)
    top = max(shown + [sc or 0.0])
    if top < 1e-9:
        top = 1.0
        ax.text(0.5, 0.5, "every setting equals the reference", transform=ax.transAxes,
                ha="center", fontsize=10)
    ax.set_ylim(-0.03 * top, 1.15 * top)
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 1.5, 2.0, 3.0, 5.0, 7.0)))
    ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("CPU time of the %s test [s]" % test.upper())
    ax.set_ylabel("|error| of %s against the reference [%s]"
                  % (label, "percentage points" if unit == "pp" else "%"))
    ax.set_title("%s %s: error against cost, one knob at a time" % (test.upper(), label))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


PLOTS = [("ucs", "strength_mpa", "strength"), ("uts", "strength_mpa", "strength"),
         ("ucs", "young_gpa", "E"), ("ucs", "poisson", "nu"),
         ("ucs", "peak_strain", "peak strain"), ("ucs", "eta_sc_pct", "eta_sc"),
         ("ucs", "cracks_80", "crack count")]


# ----------------------------------------------------------------------------
# The report
# ----------------------------------------------------------------------------

def write(a, jobs, results, out_dir: str, grid: PresetRows) -> int:
    """results.csv, RESULTS.md and the plots in out_dir; returns the number of tests that
    are missing or failed."""
    rows = collect(jobs, results)
    sb.write_csv(os.path.join(out_dir, "results.csv"), rows, CSV_COLUMNS)
    return write_report(a, rows, out_dir, grid)


# stop_reason of a row whose test did not finish (row_of): no result, or LIGGGHTS failed
# before writing stop.json.
NOT_DONE = ("not run", "failed")


def rows_from_csv(rows: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """The rows of a results.csv that write() wrote (engine.read_csv) as row_of made them:
    `done` (not a column) is True unless stop_reason says the test did not run or failed."""
    for r in rows:
        r["done"] = r["stop_reason"] not in NOT_DONE
    return rows


def write_report(a, rows: List[Dict[str, Any]], out_dir: str, grid: PresetRows) -> int:
    """RESULTS.md and the plots of the rows (row_of) in out_dir; returns the number of tests
    that are missing or failed."""
    knobs = [k for k in a.knobs if any(r["knob"] == k for r in rows)]
    units = {q[0]: q[2] for q in QUANTITIES}
    pngs = []
    for test, col, label in PLOTS:
        name = "error-cost-%s-%s.png" % (test, col.split("_")[0])
        if plot(rows, col, label, units[col], test, knobs, os.path.join(out_dir, name)):
            pngs.append((label, name))
    lines = ["# What accuracy costs: measured (%s grid)" % a.mode, "",
             "Generated by `bin/softbond accuracy-cost%s` on %s (commit %s)."
             % ({"full": "", "quick": " --quick", "tiny": " --tiny"}[a.mode],
                time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), sb.git_commit()), ""]
    lines += machine_lines(rows)
    lines += [__doc__.split("\n\n", 1)[1].strip(), ""]
    lines += ["## One knob at a time", ""]
    for knob in knobs:
        values, refv = a.grid[knob]
        lines += knob_table(rows, knob, values, refv, ("ucs", "uts", "triaxial", "brazilian"))
        if knob == "rate" and min(values) != refv:
            lines += convergence_table(rows, values, refv, ("ucs", "uts"))
    if a.mode != "tiny":
        lines += preset_table(rows, grid)
        lines += berea_option_table(rows, grid)
    if pngs:
        lines += ["## Error against cost", ""]
        lines += ["![%s](%s)" % (label, name) for label, name in pngs] + [""]
    missing = [r for r in rows if not r["done"]]
    if missing:
        lines += ["## Not run or failed", ""]
        lines += ["- %s %s=%s seeds %s/%s: %s" % (r["test"], r["knob"], r["value"], r["gseed"],
                                                 r["bseed"], r["stop_reason"]) for r in missing]
        lines.append("")
    tmp = os.path.join(out_dir, "RESULTS.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, os.path.join(out_dir, "RESULTS.md"))
    return len({(r["test"], r["knob"], str(r["value"]), r["gseed"], r["bseed"])
                for r in missing})
