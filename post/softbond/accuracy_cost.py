"""softbond accuracy-cost: what accuracy costs in time, one knob at a time.

  examples/accuracy-cost/run [--quick | --tiny] [--jobs J] [--out DIR] [--knob LIST]
      [--report-only | --report-from CSV]
  examples/accuracy-cost/run --preset fast|standard|publication

From one reference setting, the study varies one knob at a time (loading rate,
time-step fraction of the printed critical step, local damping, resolution,
frame rotation, point-contact friction spring, effects off, MPI ranks) and
records, for the Berea baseline UCS and UTS (and a triaxial test at
sigma3 = 10 MPa and a Brazilian test), the error of every setting against the reference next to the seed scatter of the
reference (3 genesis seeds x 2 bond-strength seeds: the noise floor), and its
cost (wall, CPU, steps, peak memory).  Then it runs the three presets on the
quick Berea pair.  The runs go through the shared study engine
(post/softbond/engine.py): resumable, one progress line per finished
test.  Outputs in DIR: results.csv, RESULTS.md and one error-against-cost PNG
per quantity.  `--preset NAME` prints that preset's scene variables as
`-var NAME VALUE` pairs and runs nothing.  See examples/accuracy-cost/README.md.
"""

from softbond import repo
import argparse
import csv
import os

from softbond import accuracy_report
from softbond import engine as sb

PROG = "softbond accuracy-cost"

# The scenes' dtfac is the fraction of the critical step the model computes; the fraction
# actually used (the walls lower the critical step) is read back from each run's log.lammps.
MEAN_DIAMETER_M = 2.128e-3  # radii U[0.8, 1.328] mm before the genesis servo

# Resolution: specimen diameter / mean particle diameter -> diameter [m].
RESOLUTION_D = {8: 0.017, 11.5: 0.024, 16: 0.034, 19: 0.04}

# Knobs: (scene variable or special, settings, reference) for the full study.
FULL = {
    "rate": ([8, 4, 2, 1, 0.5, 0.25], 0.25),
    "dtfrac": ([0.2, 0.3, 0.46, 0.7, 0.9], 0.46),
    "alpha": ([0.1, 0.3, 0.5, 0.7, 0.9], 0.7),
    "resolution": ([8, 11.5, 16, 19], 11.5),
    "rotation": (["exact", "project"], "exact"),
    "friction": (["history", "history/objective"], "history"),
    "effects": (["all on", "moments off", "shearfail off", "softening off"], "all on"),
    "np": ([1, 2], 1),
}
# --quick: a coarser specimen (D/d = 8) and the reference rate 2 /s for every
# knob; the rate knob also runs 1, 0.5 and 0.25 /s, and its table gives every
# rate's error against the slowest one as well (the converged answer).
QUICK = {
    "rate": ([8, 4, 2, 1, 0.5, 0.25], 2),
    "dtfrac": ([0.2, 0.3, 0.46, 0.7, 0.9], 0.46),
    "alpha": ([0.1, 0.3, 0.5, 0.7, 0.9], 0.7),
    "resolution": ([8, 11.5, 16, 19], 8),
    "rotation": (["exact", "project"], "exact"),
    "friction": (["history", "history/objective"], "history"),
    "effects": (["all on", "moments off", "shearfail off", "softening off"], "all on"),
    "np": ([1, 2], 1),
}
# --tiny (the CI test): 2 knobs x 2 settings on a 12 mm cylinder, fast rate.
TINY = {
    "rate": ([16, 8], 8),
    "dtfrac": ([0.46, 0.9], 0.46),
}
KNOB_ORDER = ("rate", "dtfrac", "alpha", "resolution", "rotation", "friction", "effects", "np")
EFFECT_VARS = {"all on": {}, "moments off": {"moments": "off"},
               "shearfail off": {"shearfail": "off"}, "softening off": {"softening": "off"}}
GENESIS_SEEDS = (1, 2, 3)
BOND_SEEDS = (4711, 4712)
CONFINING_PA = 10e6

# The presets (loading strain rate [1/s], time-step fraction of the printed
# critical step, local damping alpha, frame rotation), chosen from the measured
# study (RESULTS.md).  One file, read here and by tests/liggghts/test_hard_cases.cpp.
PRESETS_CSV = os.path.join(repo.EXAMPLES, "accuracy-cost", "presets.csv")


def read_presets(path=PRESETS_CSV):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = {r["name"]: {"rate": number(r["rate_per_s"]), "dtfrac": number(r["dt_fraction"]),
                       "alpha": number(r["alpha"]), "rotation": r["rotation"]} for r in rows}
    return out, tuple(r["name"] for r in rows)


def number(text):
    """An int when integral (8, not 8.0: the value is part of a job's identity)."""
    v = float(text)
    return int(v) if v.is_integer() else v


PRESETS, PRESET_ORDER = read_presets()


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="the reduced grid (RESULTS.md)")
    p.add_argument("--tiny", action="store_true", help="2 knobs x 2 settings, CI specimen")
    p.add_argument("--jobs", type=int, default=1, help="tests run side by side (1)")
    p.add_argument("--out", help="output directory (out/accuracy-cost[-quick|-tiny])")
    p.add_argument("--knob", help="comma-separated subset of the knobs: " + ", ".join(KNOB_ORDER))
    p.add_argument("--preset", help="print the scene variables of a preset and exit")
    sb.add_report_options(p, "DIR/RESULTS.md and its plots")
    a = p.parse_args(argv)
    check_args(a)
    return a


def check_args(a):
    if a.preset is not None and a.preset not in PRESETS:
        sb.fail(PROG, "--preset %s is not accepted; accepted: %s"
                % (a.preset, " | ".join(PRESET_ORDER)))
    if a.quick and a.tiny:
        sb.fail(PROG, "--quick and --tiny are not accepted together; choose one")
    if a.jobs < 1:
        sb.fail(PROG, "--jobs %d is not accepted; accepted: an integer >= 1" % a.jobs)
    a.mode = "tiny" if a.tiny else "quick" if a.quick else "full"
    a.grid = {"tiny": TINY, "quick": QUICK, "full": FULL}[a.mode]
    knobs = [k for k in KNOB_ORDER if k in a.grid]
    if a.knob:
        for k in a.knob.split(","):
            if k not in knobs:
                sb.fail(PROG, "--knob %s: %s is not accepted; accepted (%s grid): %s"
                        % (a.knob, k, a.mode, ", ".join(knobs)))
        knobs = [k for k in knobs if k in a.knob.split(",")]
    a.knobs = knobs
    suffix = "" if a.mode == "full" else "-" + a.mode
    a.out = a.out or os.path.join(sb.REPO, "out", "accuracy-cost" + suffix)


def preset_vars(name):
    p = PRESETS[name]
    v = {"rate": p["rate"], "alpha": p["alpha"], "dtfac": dtfac(p["dtfrac"])}
    v.update(guard_vars(p["dtfrac"]))
    if p["rotation"] != "exact":
        v["rotation"] = p["rotation"]
    return v


def dtfac(fraction):
    return round(fraction, 6)


def guard_vars(fraction):
    """The model's time-step guard (dtSafety, 0.6 in the scenes) stops a run above it:
    a step of 0.5 or more of the critical step raises it to just above the fraction."""
    return {"dtsafety": round(min(2.0, fraction + 0.05), 6)} if fraction >= 0.5 else {}


# ----------------------------------------------------------------------------
# The grid
# ----------------------------------------------------------------------------

class Grid:
    def __init__(self, a):
        self.a = a
        self.ref = {k: ref for k, (_, ref) in a.grid.items()}
        for k in KNOB_ORDER:
            self.ref.setdefault(k, QUICK[k][1])
        if a.mode == "tiny":
            self.ref["resolution"] = None

    def sample(self, resolution, seed, shape="cylinder"):
        if resolution is None:
            return sb.Sample("tiny", seed, shape=shape)
        d = RESOLUTION_D[resolution]
        scale = "quick" if d == 0.024 else "paper" if d == 0.04 else "r%g" % resolution
        sb.SCALES.setdefault(scale, {"diameter": d, "height": 2 * d})
        return sb.Sample(scale, seed, shape=shape, diameter=d, height=2 * d)

    def setting(self, **change):
        s = dict(self.ref)
        s.update(change)
        s.setdefault("gseed", 1)
        s.setdefault("bseed", BOND_SEEDS[0])
        return s

    def scene_vars(self, s, test):
        v = dict(sb.BASELINE_VARS)
        v.update({"rate": s["rate"], "alpha": s["alpha"], "dtfac": dtfac(s["dtfrac"]),
                  "seed": s["bseed"]})
        v.update(guard_vars(s["dtfrac"]))
        v.update(EFFECT_VARS[s["effects"]])
        if s["rotation"] != "exact":
            v["rotation"] = s["rotation"]
        if s["friction"] != "history":
            v["friction"] = s["friction"]
        if test == "triaxial":
            v["confining"] = CONFINING_PA
        return v

    def job(self, test, s, knob, value):
        shape = "disc" if test == "brazilian" else "cylinder"
        point = {"knob": knob, "value": value, "gseed": s["gseed"], "bseed": s["bseed"]}
        label = "%s=%s seeds %d/%d" % (knob, value, s["gseed"], s["bseed"])
        return sb.Job(test, self.sample(s["resolution"], s["gseed"], shape),
                      self.scene_vars(s, test), np=s["np"], point=point, label=label)

    def pair(self, s, knob, value, tests=("ucs", "uts")):
        return [self.job(t, s, knob, value) for t in tests]


def jobs_for(a):
    """Jobs in priority order, the cheapest and most informative first: the
    reference, the settings cheaper than it, the noise floor and the presets
    (interleaved), the settings as costly as the reference, the Brazilian and
    triaxial tests, and last the settings costlier than the reference."""
    g = Grid(a)
    ref = g.setting()
    cheap, same, costly = [], [], []
    for k in a.knobs:
        values, refv = a.grid[k]
        for v in values:
            if v == refv:
                continue
            jobs = g.pair(g.setting(**{k: v}), k, v)
            if k in ("rate", "dtfrac"):
                (cheap if v > refv else costly).append((k, -v, jobs))
            elif k == "resolution":
                costly.append((k, v, jobs))
            else:
                same.append((k, 0, jobs))
    cheap.sort(key=lambda e: (e[0] != "rate", e[1]))
    costly.sort(key=lambda e: (e[0] != "rate", -e[1]))
    jobs = g.pair(ref, "reference", "-")
    jobs += [j for _, _, js in cheap for j in js]
    if a.mode != "tiny":
        pair = ("ucs", "uts")
        jobs += noise_jobs(g, pair, bond_seeds=BOND_SEEDS[:1])
        jobs += preset_jobs(g, ("fast", "standard", "publication"))
        jobs += berea_option_jobs(g)
        jobs += candidate_jobs(g)[:4]  # the first two candidates' pairs
        if "alpha" in a.knobs:
            for alpha in (0.5, 0.9):
                jobs += g.pair(g.setting(alpha=alpha), "alpha", alpha)
        jobs += noise_jobs(g, pair, bond_seeds=BOND_SEEDS[1:])
        jobs += g.pair(ref, "reference", "-", tests=("brazilian",))
        jobs += g.pair(g.setting(rate=max(a.grid["rate"][0])), "rate",
                       max(a.grid["rate"][0]), tests=("brazilian",))
    jobs += [j for _, _, js in costly if js[0].point["knob"] == "rate" for j in js]
    jobs += [j for _, _, js in same for j in js]
    if a.mode != "tiny":
        jobs += candidate_jobs(g)
        jobs += noise_jobs(g, ("brazilian",), bond_seeds=BOND_SEEDS[:1])
        jobs += g.pair(ref, "reference", "-", tests=("triaxial",))
        jobs += g.pair(g.setting(dtfrac=0.9), "dtfrac", 0.9, tests=("triaxial", "brazilian"))
        jobs += g.pair(g.setting(rate=max(a.grid["rate"][0])), "rate",
                       max(a.grid["rate"][0]), tests=("triaxial",))
        if "friction" in a.knobs:
            jobs += g.pair(g.setting(friction="history/objective"), "friction",
                           "history/objective", tests=("triaxial", "brazilian"))
    jobs += [j for _, _, js in costly if js[0].point["knob"] != "rate" for j in js]
    return unique(jobs)


def noise_jobs(g, tests, bond_seeds=BOND_SEEDS):
    out = []
    for gs in GENESIS_SEEDS:
        for bs in bond_seeds:
            if (gs, bs) != (1, BOND_SEEDS[0]):
                out += g.pair(g.setting(gseed=gs, bseed=bs), "noise", "seeds", tests=tests)
    return out


# Other combinations measured on the quick Berea pair beside the presets
# (rate [1/s], time-step fraction): the candidates the presets were chosen from.
CANDIDATES = ((8, 0.7), (8, 0.46), (8, 0.9))


def preset_jobs(g, names):
    """Presets on the quick Berea pair (D = 24 mm, seeds 1/4711)."""
    out = []
    for name in names:
        p = PRESETS[name]
        s = g.setting(resolution=11.5, rate=p["rate"], dtfrac=p["dtfrac"], alpha=p["alpha"],
                      rotation=p["rotation"])
        out += g.pair(s, "preset", name)
    return out


# Model options run on the quick Berea pair besides the D/d = 8 knobs: scene variables.
BEREA_OPTIONS = {"rotation project": {"rotation": "project"},
                 "friction history/objective": {"friction": "history/objective"}}


def berea_option_jobs(g):
    out = []
    for name, change in BEREA_OPTIONS.items():
        out += g.pair(g.setting(resolution=11.5, **change), "berea option", name)
    return out


def candidate_jobs(g):
    out = []
    for rate, frac in CANDIDATES:
        s = g.setting(resolution=11.5, rate=rate, dtfrac=frac)
        out += g.pair(s, "candidate", "rate %g, dt %g" % (rate, frac))
    return out


def unique(jobs):
    """One job per identity; `points` lists every grid point it stands for (the
    publication preset is the quick grid's resolution-11.5 point)."""
    seen, out = {}, []
    for j in jobs:
        if j.key in seen:
            if j.point not in seen[j.key].points:
                seen[j.key].points.append(j.point)
            continue
        j.points = [j.point]
        seen[j.key] = j
        out.append(j)
    return out


# ----------------------------------------------------------------------------
# Results
# ----------------------------------------------------------------------------

def describe(job, res):
    s = sb.strength_mpa(res)
    value = "%.4g MPa" % s if s is not None else \
        "no peak (%s)" % res.get("stop", {}).get("stop_reason", "?")
    return "%s %s %s steps=%s cpu=%.0fs" % (job.test, job.label, value,
                                            res.get("stop", {}).get("final_step", "?"),
                                            res.get("cpu_s", 0.0))


def preset_rows() -> accuracy_report.PresetRows:
    """What the preset and model-option tables list."""
    return accuracy_report.PresetRows(PRESETS, PRESET_ORDER, CANDIDATES, tuple(BEREA_OPTIONS))


def report_from_csv(a) -> int:
    """RESULTS.md and the plots in --out from the results.csv --report-from."""
    rows = accuracy_report.rows_from_csv(
        sb.report_rows(PROG, a.report_from, accuracy_report.CSV_COLUMNS))
    out_dir = os.path.abspath(a.out)
    os.makedirs(out_dir, exist_ok=True)
    missing = accuracy_report.write_report(a, rows, out_dir, preset_rows())
    print("%s: %s/RESULTS.md from %s (%d of %d rows missing or failed)"
          % (PROG, out_dir, a.report_from, missing, len(rows)))
    return 0


def main(argv):
    a = parse_args(argv)
    if a.preset:
        print(" ".join("-var %s %s" % (k, v) for k, v in sorted(preset_vars(a.preset).items())))
        return 0
    if a.report_from:
        return report_from_csv(a)
    study = sb.open_study(PROG, "accuracy-cost", a.out, a.jobs)
    jobs = jobs_for(a)
    results = sb.results_of(study, jobs, a.report_only, describe)
    for j in jobs:
        r = results.get(j.key)
        if r is not None:
            r["run_dir"] = os.path.join(study.dir, "runs", j.key)
    missing = accuracy_report.write(a, jobs, results, study.dir, preset_rows())
    print("%s: %s/results.csv, RESULTS.md (%d of %d tests missing or failed)"
          % (PROG, study.dir, missing, len(jobs)))
    return 1 if missing and not a.report_only else 0

