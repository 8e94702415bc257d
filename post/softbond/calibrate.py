"""softbond calibrate: calibrate the micro-parameters to a material's E, nu, UCS and UTS.

  examples/calibrate/run --E 17.27e9 --nu 0.30 --ucs 87.16e6 --uts 6.90e6
      [--ratio R] [--peak-strain EPS] [--varpi 21.33] [--tol 0.03] [--budget 20]
      [--scale quick|paper|tiny] [--seed 1] [--start FILE] [--out DIR] [--name NAME]
      [--kic K [--kic-test scb|beam] [--kic-size M]] [--phi DEG [--phi-confining 0,10,20]]

Each run is a uniaxial compression and a direct tension test (in parallel) on one
sample (made once, cached).  Four parameters are adjusted, each against the
target it governs most, from the monotone dependences of the bonded-particle
model:
  E_c = Ebar_c  -> E        (E is proportional to the moduli at fixed kappa)
  kappa = kbar  -> nu       (nu rises with kn/ks)
  sigma_c       -> UTS      (strengths are proportional to the bond strength; tau_c =
                             varpi sigma_c and both SDs stay 10 % of the means)
  chi           -> UCS/UTS  (the ratio rises with chi below chi*)
and, with the optional targets (post/softbond/calibrate_targets.py), two more:
  radius factor -> K_IC     (K_IC ~ UTS sqrt(grain size): every specimen's rmin and rmax
                             scale by f; a notched SCB or beam test joins every run; f
                             moves once the other targets are met, outside Broyden's system)
  varpi or mu   -> phi      (--phi-by: a lower tau_c/sigma_c fails bonds in shear and lowers
                             the Mohr-Coulomb phi; the contact friction mu; triaxial tests
                             join every run)
Every step is a Newton step in log space (the ratio linearly) with a Jacobian that
starts from the priors below (PRIOR) and is corrected by Broyden's update after each
run; each parameter changes by at most a factor of 3 per step.  The run stops when every target is within --tol or after --budget runs.
A target that the model cannot reach stops the run with a message naming it and
the range measured so far (a ratio below the chi -> 0 floor or beyond the peak of
the ratio in chi, a nu beyond what kappa in [1, 10] gives).

Outputs in DIR (default out/calibrate/NAME): material.in (a snippet of `variable
NAME index VALUE` lines for every lab scene, `softbond run --material` (run-quick's MATERIAL=), and
examples/reproduce/run --material), calibration.json (every run), REPORT.md.
Resumable: re-running the same command reuses every finished test.
"""

from softbond import repo
import argparse
import json
import math
import os
import sys
import time

from softbond import calibrate_targets as extra
from softbond import engine as sb

PROG = "softbond calibrate"
# (parameter, the quantity it governs, its diagonal prior, bounds)
PARAMS = (("Ec", "E", 1.0, (1e8, 1e12)),
          ("kappa", "nu", 0.35, (1.0, 10.0)),
          ("sigma", "uts", 1.0, (1e5, 1e9)),
          ("chi", "ratio", 3.0, (0.001, 100.0))) + extra.PARAMS
MAX_STEP = math.log(3.0)
# Scene variables that follow from the fitted parameters (material_vars); a --start file's
# other lines (dtfac, alpha, rate, mu, rho, ...) are passed to every test unchanged.
TIED = ("Eb", "kappab", "sigsd", "tau", "tausd")


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--E", type=float, help="target Young's modulus [Pa]")
    p.add_argument("--nu", type=float, help="target Poisson's ratio [-]")
    p.add_argument("--ucs", type=float, help="target UCS [Pa]")
    p.add_argument("--uts", type=float, help="target direct-tension strength [Pa]")
    p.add_argument("--ratio", type=float, help="target UCS/UTS (instead of --ucs or --uts)")
    p.add_argument("--peak-strain", type=float, help="UCS peak strain to report against [-]")
    p.add_argument("--varpi", type=float, default=21.33, help="tau_c/sigma_c, fixed (21.33)")
    p.add_argument("--tol", type=float, default=0.03, help="relative tolerance (0.03)")
    p.add_argument("--budget", type=int, default=20, help="maximum runs (20)")
    p.add_argument("--scale", default="quick", help="quick | paper | tiny (quick)")
    p.add_argument("--seed", type=int, default=1, help="genesis seed (1)")
    p.add_argument("--start", help="material snippet to start from (default: Table 1)")
    p.add_argument("--out", help="output directory (out/calibrate/NAME)")
    p.add_argument("--name", default="material", help="name of the calibration (material)")
    p.add_argument("--jobs", type=int, default=2, help="tests side by side (2)")
    extra.add_options(p)
    a = p.parse_args(argv)
    a.targets = targets(a)
    check(a)
    extra.check(PROG, a)
    a.out = a.out or os.path.join(sb.REPO, "out", "calibrate", a.name)
    return a


def targets(a):
    t = {}
    if a.E is not None:
        t["E"] = a.E / 1e9
    if a.nu is not None:
        t["nu"] = a.nu
    given = [k for k in ("ucs", "uts", "ratio") if getattr(a, k) is not None]
    if len(given) == 3:
        sb.fail(PROG, "--ucs, --uts and --ratio: give two of them (the third follows)")
    if "ratio" in given:
        t["ratio"] = a.ratio
        if "ucs" in given:
            t["uts"] = a.ucs / a.ratio / 1e6
        elif "uts" in given:
            t["uts"] = a.uts / 1e6
    else:
        if "uts" in given:
            t["uts"] = a.uts / 1e6
        if "ucs" in given and "uts" in given:
            t["ratio"] = a.ucs / a.uts
        elif "ucs" in given:
            sb.fail(PROG, "--ucs alone fixes neither parameter: give --uts or --ratio as well")
    if not t:
        sb.fail(PROG, "no target given: use --E, --nu, --ucs, --uts, --ratio")
    return t


def check(a):
    for name, lo, hi in (("E", 1e8, 1e12), ("nu", 0.01, 0.5), ("ucs", 1e4, 1e10),
                         ("uts", 1e3, 1e9), ("ratio", 1.0, 200.0), ("peak_strain", 1e-6, 0.5),
                         ("varpi", 0.01, 1e4), ("tol", 1e-4, 0.5)):  # fitted in log space: > 0
        v = getattr(a, name)
        if v is not None and not lo <= v <= hi:
            sb.fail(PROG, "--%s %g is outside the accepted range [%g, %g]"
                    % (name.replace("_", "-"), v, lo, hi))
    if a.budget < 1:
        sb.fail(PROG, "--budget %d is not accepted; accepted: an integer >= 1" % a.budget)
    if a.scale not in sb.SCALES:
        sb.fail(PROG, "--scale %s is not accepted; accepted: %s" % (a.scale, " | ".join(sb.SCALES)))
    if a.seed < 1:
        sb.fail(PROG, "--seed %d is not accepted; accepted: an integer >= 1" % a.seed)
    try:
        a.start_vars = sb.read_material(a.start) if a.start else {}
    except sb.StudyError as e:
        sb.fail(PROG, str(e).replace("--material", "--start"))
    fitted = [name for name, _, _, _ in PARAMS]
    a.passed = {k: v for k, v in a.start_vars.items() if k not in fitted and k not in TIED}
    tied = sorted(k for k in a.start_vars if k in TIED)
    if tied:
        print("%s: --start %s: %s follow from the fitted parameters (Eb = Ec, kappab = kappa, "
              "tau = varpi sigma, SDs 10 %%); those lines are not used" % (PROG, a.start,
                                                                        ", ".join(tied)))
    if a.passed:
        print("%s: --start %s: passed to every test unchanged: %s"
              % (PROG, a.start, ", ".join("%s %s" % kv for kv in sorted(a.passed.items()))))


# ----------------------------------------------------------------------------
# One run
# ----------------------------------------------------------------------------

def sig4(x):
    return float("%.4g" % x)


def material_vars(a, p):
    """Scene variables of a parameter set (moduli and ratios tied as in Table 1), with the
    --start file's other lines."""
    v = {"Ec": p["Ec"], "Eb": p["Ec"], "kappa": p["kappa"], "kappab": p["kappa"],
         "sigma": p["sigma"], "sigsd": sig4(0.1 * p["sigma"]),
         "tau": sig4(p.get("varpi", a.varpi) * p["sigma"]),
         "tausd": sig4(0.1 * p.get("varpi", a.varpi) * p["sigma"]),
         "chi": p["chi"], "mu": sb.TABLE1["mu"], "rho": sb.TABLE1["rho"]}
    v.update(a.passed)
    v.update(extra.scene_vars(p))
    return v


def evaluate(study, a, p):
    v = dict(sb.BASELINE_VARS)
    v.update(material_vars(a, p))
    def stop(base):  # engine.hard_stop_strain with Eb = Ec (material_vars)
        return sb.hard_stop_strain(base, p["sigma"], p["chi"], p["Ec"])
    sample = extra.cylinder(a, p)
    jobs = [sb.Job("ucs", sample, dict(v, maxstrain=stop(0.03)), label="ucs"),
            sb.Job("uts", sample, dict(v, maxstrain=stop(0.01)), label="uts")]
    jobs += extra.jobs(a, p, v, sample)
    res = study.run(jobs, lambda j, r: "%s=%s" % (j.test, "%.4g MPa" % sb.strength_mpa(r)
                                                  if sb.strength_mpa(r) else "no peak"))
    row = sb.pair_row({}, res[jobs[0].key], res[jobs[1].key])
    measured = {"E": row["young_gpa"], "nu": row["poisson"], "ucs": row["ucs_mpa"],
            "uts": row["uts_mpa"], "ratio": row["ratio"], "peak_strain": row["ucs_peak_strain"],
            "wall_s": row["wall_s"], "cpu_s": row["cpu_s"],
            "why": {j.label: sb.failure_reason(res[j.key]) for j in jobs
                    if sb.failure_reason(res[j.key])}}
    extra.measure(a, jobs[2:], res, measured)
    return measured


def distance(targets, m):
    """Relative error per target (None if the quantity was not measured)."""
    out = {}
    for k, t in targets.items():
        q = m.get(k)
        if k == "ucs":
            continue
        out[k] = None if q is None else (q - t) / t
    if "ratio" in targets and m.get("uts") and m.get("ratio") and "uts" in targets:
        out["ucs"] = (m["ratio"] * m["uts"]) / (targets["ratio"] * targets["uts"]) - 1.0
    return out


# ----------------------------------------------------------------------------
# The update
# ----------------------------------------------------------------------------

def response(q, value):
    """Quantities are matched in log space, the ratio linearly (d ratio / d ln chi)."""
    return value if q == "ratio" else math.log(value)


# Prior Jacobian d response(q) / d ln(p): E is proportional to the moduli and
# stiffens with kn/ks (lower kappa); nu rises with kappa; UTS is proportional to
# sigma_c and rises with chi (d ln UTS / d ln chi ~ 0.3 from Table 3); the
# ratio rises with chi (about 3 per unit of ln chi near chi = 6.67).
PRIOR = {("E", "Ec"): 1.0, ("E", "kappa"): -0.2, ("nu", "kappa"): 0.35,
         ("uts", "sigma"): 1.0, ("uts", "chi"): 0.3, ("ratio", "chi"): 3.0}
PRIOR.update(extra.PRIOR)


def solve(m, rhs):
    """Gaussian elimination with partial pivoting (small dense systems)."""
    n = len(rhs)
    aug = [list(row) + [r] for row, r in zip(m, rhs)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(aug[r][c]))
        if abs(aug[piv][c]) < 1e-12:
            raise ZeroDivisionError("singular Jacobian")
        aug[c], aug[piv] = aug[piv], aug[c]
        for r in range(n):
            if r != c:
                f = aug[r][c] / aug[c][c]
                aug[r] = [x - f * y for x, y in zip(aug[r], aug[c])]
    return [aug[i][n] / aug[i][i] for i in range(n)]


def active(a, history):
    m = history[-1]["measured"]
    return [(name, q, bounds) for name, q, _, bounds in PARAMS
            if q in a.targets and m.get(q) is not None and name in history[-1]["params"]]


def jacobian(act, history):
    """Prior Jacobian, corrected by Broyden's update after every run."""
    names = [n for n, _, _ in act]
    qs = [q for _, q, _ in act]
    jac = [[PRIOR.get((q, n), 0.0) for n in names] for q in qs]
    for h0, h1 in zip(history, history[1:]):
        if any(h["measured"].get(q) is None for h in (h0, h1) for q in qs):
            continue
        dp = [math.log(h1["params"][n] / h0["params"][n]) for n in names]
        dq = [response(q, h1["measured"][q]) - response(q, h0["measured"][q]) for q in qs]
        norm = sum(x * x for x in dp)
        if norm < 1e-8:
            continue
        for i in range(len(qs)):
            resid = dq[i] - sum(jac[i][k] * dp[k] for k in range(len(dp)))
            for k in range(len(dp)):
                jac[i][k] += resid * dp[k] / norm
    return jac


def next_params(a, history):
    p = dict(history[-1]["params"])
    m = history[-1]["measured"]
    act = active(a, history)
    rhs = [response(q, a.targets[q]) - response(q, m[q]) for _, q, _ in act]
    try:
        steps = solve(jacobian(act, history), rhs)
    except ZeroDivisionError:
        steps = [r / PRIOR[(q, n)] for (n, q, _), r in zip(act, rhs)]
    for (name, _, (lo, hi)), step in zip(act, steps):
        step = max(-MAX_STEP, min(MAX_STEP, step))
        p[name] = sig4(min(hi, max(lo, p[name] * math.exp(step))))
    return p


def unreachable(a, history):
    """A message naming a target the model cannot reach, or None."""
    last = history[-1]
    for name, q, _, (lo, hi) in PARAMS:
        if q not in a.targets or last["measured"].get(q) is None or name not in last["params"]:
            continue
        at_bound = last["params"][name] in (lo, hi)
        err = (last["measured"][q] - a.targets[q]) / a.targets[q]
        if at_bound and abs(err) > a.tol:
            seen = [h["measured"][q] for h in history if h["measured"].get(q) is not None]
            return ("target %s = %g cannot be reached: %s is at its bound %g and the measured "
                    "%s ranges %.4g - %.4g over the runs so far"
                    % (q, a.targets[q], name, last["params"][name], q, min(seen), max(seen)))
    if "ratio" in a.targets and len(history) >= 3:
        return ratio_limits(a, history)
    return None


def ratio_limits(a, history):
    """The ratio target is below the chi -> 0 floor or above the ratio's peak in chi."""
    pts = sorted((h["params"]["chi"], h["measured"]["ratio"]) for h in history
                 if h["measured"].get("ratio"))
    t = a.targets["ratio"]
    lowest = pts[0]
    if lowest[0] <= 0.01 and t < lowest[1] * (1 - a.tol):
        return ("target ratio = %g cannot be reached: it is below the chi -> 0 floor, UCS/UTS = "
                "%.4g at chi = %g (measured range %.4g - %.4g)"
                % (t, lowest[1], lowest[0], min(r for _, r in pts), max(r for _, r in pts)))
    top = max(pts, key=lambda x: x[1])
    beyond = [c for c, r in pts if c > top[0] * 1.5 and r < top[1]]
    if beyond and t > top[1] * (1 + a.tol) and len(beyond) >= 2:
        return ("target ratio = %g cannot be reached: UCS/UTS peaks at %.4g near chi = %g and "
                "falls for larger chi (measured range %.4g - %.4g)"
                % (t, top[1], top[0], min(r for _, r in pts), max(r for _, r in pts)))
    return None


# ----------------------------------------------------------------------------
# Outputs
# ----------------------------------------------------------------------------

def write_outputs(a, history, status, t0):
    best = min(history, key=lambda h: h["worst"] if h["worst"] is not None else 1e9)
    p = material_vars(a, best["params"])
    lines = [material_headline(a, history, status, best), "# status: %s" % status,
             "# targets: %s" % ", ".join("%s %g" % kv for kv in sorted(a.targets.items())),
             "# measured: %s" % ", ".join("%s %.4g" % (k, v) for k, v in
                                          sorted(best["measured"].items())
                                          if v is not None and k not in ("wall_s", "cpu_s", "why")),
             "# scale %s, genesis seed %d, bond seed %d" % (a.scale, a.seed,
                                                             sb.BASELINE_VARS["seed"])]
    written = ("Ec", "Eb", "kappa", "kappab", "mu", "sigma", "sigsd", "tau", "tausd", "chi", "rho")
    for k in written:
        lines.append("variable %-6s index %s" % (k, repr(p[k])))
    for k in sorted(set(a.passed) - set(written)):
        lines.append("variable %-6s index %s" % (k, a.passed[k]))
    lines += extra.material_lines(a, best["params"])
    with open(os.path.join(a.out, "material.in"), "w") as f:
        f.write("\n".join(lines) + "\n")
    doc = {"status": status, "targets": a.targets, "tol": a.tol, "budget": a.budget,
           "varpi": a.varpi, "scale": a.scale, "seed": a.seed, "runs": history,
           "best_run": best["run"], "wall_s": time.time() - t0,
           "test_wall_s": sum(h["measured"]["wall_s"] for h in history),
           "test_cpu_s": sum(h["measured"]["cpu_s"] for h in history),
           "load_average": os.getloadavg()[0]}
    doc.update(extra.doc_fields(a))
    sb.write_json_atomic(os.path.join(a.out, "calibration.json"), doc)
    with open(os.path.join(a.out, "REPORT.md"), "w") as f:
        f.write(report(a, history, status, best, doc))


def material_headline(a, history, status, best):
    """First line of material.in: 'every target within' only for a converged calibration."""
    head = "# Calibrated material (bin/softbond calibrate --name %s): run %d of %d, " % (
        a.name, best["run"], len(history))
    if best["worst"] is None:
        return head + "NOT calibrated: no run measured every target"
    worst = "worst error %.2f %%" % (100 * best["worst"])
    if status == "converged":
        return head + "every target within %.1f %% (%s)" % (100 * a.tol, worst)
    return head + "NOT converged: %s, tolerance %.1f %%" % (worst, 100 * a.tol)


def report(a, history, status, best, doc):
    qs = [q for q in ("E", "nu", "ucs", "uts", "ratio") if q in a.targets or q == "ucs"]
    qs += extra.quantities(a)
    added = extra.param_headers(a)
    out = ["# Calibration `%s`" % a.name, "",
           "Status: **%s**. %d runs (budget %d), tolerance %.1f %%, ϖ %s %g, %s scale, genesis "
           "seed %d; the tests took %s of CPU time in all (%s of wall time, two side by side; "
           "load average %.1f at the end)."
           % (status, len(history), a.budget, 100 * a.tol,
              "fitted from" if a.phi is not None and a.phi_by == "varpi" else "=", a.varpi,
              a.scale, a.seed,
              sb.fmt_hms(doc["test_cpu_s"]), sb.fmt_hms(doc["test_wall_s"]),
              doc["load_average"]), "",
           "Targets: " + ", ".join("%s = %g" % kv for kv in sorted(a.targets.items())) +
           (" (UCS %.4g MPa)" % (a.targets["ratio"] * a.targets["uts"])
            if "ratio" in a.targets and "uts" in a.targets else ""), "",
           "| run | E_c = Ē_c (GPa) | κ = κ̄ | σ̄c (MPa) | χ | " + "".join(h + " | " for h in added) +
           " | ".join(qs) + " | peak strain | worst error |",
           "|---|---|---|---|---|" + "---|" * (len(added) + len(qs)) + "---|---|"]
    for h in history:
        p, m = h["params"], h["measured"]
        cells = ["%d" % h["run"], "%.4g" % (p["Ec"] / 1e9), "%.4g" % p["kappa"],
                 "%.4g" % (p["sigma"] / 1e6), "%.4g" % p["chi"]] + extra.param_cells(a, p)
        cells += ["%.4g" % m[q] if m.get(q) is not None else "–" for q in qs]
        cells += ["%.3g %%" % (100 * m["peak_strain"]) if m.get("peak_strain") else "–",
                  "%.2f %%" % (100 * h["worst"]) if h["worst"] is not None else "–"]
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "Best: run %d; its parameters are in `material.in`." % best["run"]]
    out += extra.report_lines(a, best)
    if a.peak_strain:
        ps = best["measured"].get("peak_strain")
        out.append("UCS peak strain %s against the requested %.3g %% (reported, not adjusted: "
                   "no parameter of the four governs it alone)."
                   % ("%.3g %%" % (100 * ps) if ps else "–", 100 * a.peak_strain))
    return "\n".join(out) + "\n"


def start_params(a):
    p = {k: sb.TABLE1[k] for k in ("Ec", "kappa", "sigma", "chi")}
    for k in p:
        if k in a.start_vars:
            p[k] = float(a.start_vars[k])
    return p


def main(argv):
    a = parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    try:
        study = sb.Study("calibrate", a.out, jobs=a.jobs, stream=open(os.devnull, "w"),
                         cache_dir=sb.SAMPLES_DIR)
    except sb.StudyError as e:
        sb.fail(PROG, str(e))
    t0, history, status = time.time(), [], "budget exhausted"
    params = extra.start_params(a, start_params(a))
    for run in range(1, a.budget + 1):
        measured = evaluate(study, a, params)
        err = distance(a.targets, measured)
        worst = None if any(v is None for v in err.values()) else max(abs(v) for v in err.values())
        history.append({"run": run, "params": dict(params), "measured": measured,
                        "error": err, "worst": worst})
        progress(a, run, params, measured, err, t0)
        write_outputs(a, history, "running", t0)
        if worst is not None and worst <= a.tol:
            status = "converged"
            break
        why = extra.unreachable(a, history) or unreachable(a, history)
        if why:
            status = "unreachable: " + why
            break
        if any(measured.get(q) is None for q in ["E", "uts", "ratio"] + extra.quantities(a)):
            status = "stopped at run %d: %s (%s)" % (
                run, "; ".join("%s: %s" % kv for kv in sorted(measured["why"].items())),
                os.path.join(a.out, "runs"))
            break
        params = extra.next_params(a, history, next_params)
    write_outputs(a, history, status, t0)
    print("%s: %s after %d runs -> %s/material.in" % (PROG, status, len(history), a.out))
    return 0 if status == "converged" else (3 if status.startswith("unreachable") else 1)


def progress(a, run, p, m, err, t0):
    elapsed = time.time() - t0
    eta = elapsed / run * (a.budget - run)
    res = " ".join("%s=%s" % (k, "%.4g" % m[k] if m.get(k) is not None else "–")
                   for k in ["E", "nu", "ucs", "uts", "ratio"] + extra.quantities(a))
    dist = " ".join("%s%+.1f%%" % (k, 100 * v) for k, v in sorted(err.items()) if v is not None)
    print("[run %d/%d] Ec=%.4g GPa kappa=%.4g sigma=%.4g MPa chi=%.4g%s -> %s | error %s "
          "(elapsed %s, eta at most %s)" % (run, a.budget, p["Ec"] / 1e9, p["kappa"],
                                            p["sigma"] / 1e6, p["chi"], extra.progress_text(p),
                                            res, dist,
                                            sb.fmt_hms(elapsed), sb.fmt_hms(eta)), flush=True)

