"""softbond_study: the one engine behind every study driver of this repository.

A study is a list of lab tests (jobs).  Each job names a lab scene
(examples/lab/in.<test>), a sample (the options of examples/genesis/make-sample),
the scene variables and the number of MPI ranks.  The engine

- makes every sample once and caches it by its genesis options
  (<cache>/samples/<name>-<hash>/, shared by all studies; a lock file keeps two
  parallel jobs from making the same sample twice);
- runs the jobs over the cores (a queue of `--jobs` workers), each in its own run
  directory <study>/runs/<test>-<hash>/ named by the hash of the job;
- is resumable: a job whose run directory holds result.json is never run again;
  a run directory without result.json (a killed run) is removed and run anew;
- prints one progress line per finished job: `[k/N] label result (elapsed, eta)`;
- collects the results (post/analyze-run's summary.json plus stop.json, test.json,
  wall and CPU time, peak memory, steps, the executable's commit) for the driver.

A study driver only defines its grid (`Job`s) and its report.  Python standard
library only: drivers that plot import matplotlib themselves.
"""

import fcntl
from typing import Any, Dict, List, Optional, Sequence
import hashlib
from softbond import repo
import json
import os
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from softbond import interrupts

REPO, LAB, DEFAULT_EXE = repo.REPO, repo.LAB, repo.DEFAULT_EXE
MAKE_SAMPLE = repo.toolkit("sample")
# The sample cache of the studies' default outputs (out/<study>/ -> out/samples/); a driver
# whose study directory is deeper (out/calibrate/NAME) names it so as to share it.
SAMPLES_DIR = os.path.join(REPO, "out", "samples")
ANALYZE = repo.toolkit("analyze")
TESTS = ("ucs", "uts", "triaxial", "extension", "brazilian", "scb", "beam")

# Specimen sizes [m]: cylinders for ucs/uts/triaxial/extension, discs for the
# Brazilian test (thickness = D/2).  quick = the README's baseline, paper = Ma &
# Huang's 40 x 80 mm cylinder, tiny = the CI specimen.
SCALES = {
    "tiny": {"diameter": 0.012, "height": 0.024},
    "quick": {"diameter": 0.024, "height": 0.048},
    "paper": {"diameter": 0.04, "height": 0.08},
}

# Scene settings of the README's baseline (softbond run, post/softbond/labrun.py).
BASELINE_VARS = {"rate": 2, "alpha": 0.7, "seed": 4711, "vtkevery": 1000000000}
# Passed to every test but not part of its identity: the engine re-runs a killed
# test from its start, so the scenes' own checkpoints (which re-run LIGGGHTS's
# setup and so move the round-off) are off, and a study's results do not depend
# on whether it was interrupted.
RUN_VARS = {"restartevery": 0}


class StudyError(Exception):
    """A wrong argument or a failed step: the driver prints it and exits 2."""


def fail(prog, msg):
    sys.stderr.write("%s: error: %s\n" % (prog, msg))
    sys.exit(2)


def canonical(obj):
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))


def digest(obj, n=10):
    return hashlib.sha1(canonical(obj).encode()).hexdigest()[:n]


def fmt_hms(seconds):
    seconds = int(round(max(0.0, seconds)))
    h, rem = divmod(seconds, 3600)
    m, s = divmod(rem, 60)
    return "%d:%02d:%02d" % (h, m, s) if h else "%d:%02d" % (m, s)


def write_json_atomic(path, doc):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)


def read_material(path: str, literal_ints: bool = False) -> Dict[str, Any]:
    """Variables of a material snippet (`variable NAME index VALUE` lines)."""
    if not os.path.isfile(path):
        raise StudyError("--material %s: no such file (a snippet of 'variable NAME index "
                         "VALUE' lines, e.g. examples/calibrate/berea-quick.in)" % path)
    out = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if len(words) != 4 or words[0] != "variable" or words[2] not in ("index", "equal"):
                raise StudyError("--material %s line %d: expected 'variable NAME index VALUE', "
                                 "got: %s" % (path, n, line.strip()))
            out[words[1]] = _value(words[3], literal_ints)
    return out


def _value(text, literal_ints):
    """A snippet's value: a float when it is a number (an int for an integer literal when
    literal_ints: 2630 stays 2630, as the value is part of a job's identity), else the text."""
    if literal_ints:
        try:
            return int(text)
        except ValueError:
            pass
    return float(text) if _is_number(text) else text


# The Berea sandstone material of Ma & Huang Table 1 in the scenes' variable names: the
# lab scenes' defaults, read from the one file that states them.  SI units.
TABLE1_SNIPPET = os.path.join(LAB, "table1.in")


def hard_stop_strain(base: float, sigma_pa: float, chi: float, eb_pa: float, failmult: float = 3.0,
                     tau_pa: Optional[float] = None, kappab: Optional[float] = None) -> float:
    """The hard stop on a test's loading strain [-]: failmult x the strain at which a bond
    has lost all its normal strength, sigma (1 + chi)/Eb (Eq. 1 with softening), but at
    least base.  With tau_pa and kappab it is the scenes' own rule for `maxstrain 0`
    (fix softbond/labtest, examples/lab/material.in), which also takes failmult x the
    shear failure strain tau kappab/Eb (Eq. 2).  The study drivers pass the tension-only
    stop as `maxstrain`: the shear term (0.192 on Table 1, ten times the tensile one) would
    run their tests far past the peak."""
    if tau_pa is None:
        return max(base, failmult * (sigma_pa * (1.0 + chi) / eb_pa))
    # the scenes' rule as contact_models/physics/lab_test_rule.h computes it
    return max(base, failmult * sigma_pa * (1.0 + chi) / eb_pa, failmult * tau_pa * kappab / eb_pa)


def material_hard_stop(v: Dict[str, Any], base: float) -> float:
    """hard_stop_strain (tension only, failmult 3) of the scene variables v, Table 1 where
    v has no value."""
    def get(name):
        return float(v.get(name, TABLE1[name]))
    return hard_stop_strain(base, get("sigma"), get("chi"), get("Eb"))


def read_materials(entries):
    """[(name, variables)] of --material entries: `table1` (Table 1, the scenes' defaults) or
    a material snippet, named after its file."""
    out = []
    for entry in entries:
        if entry == "table1":
            out.append(("table1", {}))
        else:
            out.append((os.path.splitext(os.path.basename(entry))[0], read_material(entry)))
    return out


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


TABLE1 = read_material(TABLE1_SNIPPET, literal_ints=True)


def git_commit():
    try:
        return subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True).stdout.strip()
    except OSError:
        return "unknown"


def load_average():
    try:
        return os.getloadavg()[0]
    except OSError:
        return float("nan")


# ----------------------------------------------------------------------------
# Samples
# ----------------------------------------------------------------------------

def material_options(materials: Optional[Sequence[str]]) -> List[str]:
    """The words `--material M` of a driver's --material values, a file as its path relative to
    the repository (for the command line a report gives)."""
    words = []
    for m in materials or []:
        path = os.path.abspath(m)
        words += ["--material", os.path.relpath(path, REPO) if os.path.exists(path) else m]
    return words


class Sample:
    """A specimen made by make-sample: shape, size, seed and genesis options (a disc's
    thickness, if not given, is half its diameter)."""

    def __init__(self, scale="quick", seed=1, shape="cylinder", **options):
        if scale not in SCALES:
            raise StudyError("scale %s is not accepted; accepted: %s"
                             % (scale, " | ".join(SCALES)))
        size = dict(SCALES[scale])
        size.update({k: options.pop(k) for k in ("diameter", "height", "width", "depth",
                                                 "thickness") if k in options})
        self.scale, self.shape, self.seed = scale, shape, int(seed)
        self.size = size
        self.options = options
        self.spec = {"shape": shape, "seed": self.seed, "size": size, "options": options}

    def name(self):
        return "%s-%s-s%d-%s" % (self.scale, self.shape, self.seed, digest(self.spec, 8))

    def make_args(self):
        args = ["--shape", self.shape, "--seed", str(self.seed)]
        if self.shape == "disc":
            args += ["--diameter", repr(self.size["diameter"]),
                     "--thickness", repr(self.size.get("thickness", 0.5 * self.size["diameter"]))]
        elif self.shape == "prism":
            args += ["--width", repr(self.size["width"]), "--depth", repr(self.size["depth"]),
                     "--height", repr(self.size["height"])]
        else:
            args += ["--diameter", repr(self.size["diameter"]),
                     "--height", repr(self.size["height"])]
        for key, value in sorted(self.options.items()):
            args += ["--" + key.replace("_", "-"), str(value)]
        return args


class SampleCache:
    """Samples made once, in <root>/<Sample.name()>/, by `softbond sample` with exe."""

    def __init__(self, root, exe):
        self.root, self.exe = root, exe
        os.makedirs(root, exist_ok=True)

    def path(self, sample):
        return os.path.join(self.root, sample.name())

    def ensure(self, sample, log):
        path = self.path(sample)
        with open(path + ".lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if os.path.isfile(os.path.join(path, "sample.json")):
                return path
            if os.path.isdir(path):
                shutil.rmtree(path)
            log("making sample %s" % sample.name())
            t0 = time.time()
            tmp = path + ".partial"
            shutil.rmtree(tmp, ignore_errors=True)
            cmd = MAKE_SAMPLE + sample.make_args() + ["--out", tmp, "--exe", self.exe]
            proc = interrupts.start(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                    universal_newlines=True, errors="replace")
            text = proc.communicate()[0]
            interrupts.done(proc)
            if interrupts.interrupted.is_set():
                raise StudyError("interrupted while making sample %s" % sample.name())
            made = os.path.isfile(os.path.join(tmp, "sample.json"))
            if proc.returncode not in (0, 3, 4) or not made:
                raise StudyError("genesis of %s failed (exit %d): %s"
                                 % (sample.name(), proc.returncode, text[-600:]))
            if proc.returncode:   # 3: not converged, 4: residual stress or broken bonds
                log("sample %s made with a warning (make-sample exit %d): %s"
                    % (sample.name(), proc.returncode, text.strip().splitlines()[-1]))
            with open(os.path.join(tmp, "spec.json"), "w") as f:
                json.dump(sample.spec, f, indent=2, sort_keys=True)
            os.replace(tmp, path)
            log("sample %s made in %s" % (sample.name(), fmt_hms(time.time() - t0)))
            return path


def sample_info(path):
    with open(os.path.join(path, "sample.json")) as f:
        return json.load(f)


# ----------------------------------------------------------------------------
# Jobs
# ----------------------------------------------------------------------------

class Job:
    """One lab test: scene `test` on `sample` with scene variables `vars`.

    `point` holds the driver's own description (grid coordinates, labels); it is
    stored with the result but is not part of the job's identity."""

    def __init__(self, test, sample, vars=None, np=1, point=None, label=""):
        if test not in TESTS:
            raise StudyError("test %s is not accepted; accepted: %s" % (test, " | ".join(TESTS)))
        self.test, self.sample, self.np = test, sample, int(np)
        self.vars = dict(vars or {})
        self.point = dict(point or {})
        self.label = label
        self.identity = {"test": test, "sample": sample.spec, "vars": self.vars, "np": self.np}
        self.key = "%s-%s" % (test, digest(self.identity))

    def command(self, exe, sample_dir, run_dir, lab=LAB):
        d0 = sample_info(sample_dir).get("diameter_m")   # None for a prism
        cmd = []
        if self.np > 1:
            cmd += ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(self.np)]
        cmd += [exe, "-in", os.path.join(lab, "in.%s" % self.test), "-var", "labdir", lab,
                "-var", "sampledir", sample_dir, "-var", "outdir", run_dir,
                "-var", "np", str(self.np)] + (["-var", "D0", repr(d0)] if d0 else [])
        for name, value in sorted(dict(RUN_VARS, **self.vars).items()):
            cmd += ["-var", name, value if isinstance(value, str) else repr(value)]
        return cmd + ["-log", "none", "-screen", "/dev/null"]


def run_measured(cmd, stdout_path, cwd=None):
    """Runs cmd; returns (exit code, wall s, CPU s of it and its children, peak RSS kB)."""
    t0 = time.time()
    with open(stdout_path, "w") as out:
        proc = interrupts.start(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=cwd)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        interrupts.done(proc)
    return (proc.returncode, time.time() - t0, usage.ru_utime + usage.ru_stime,
            usage.ru_maxrss)


def read_json(path, default=None):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def tail(path, n=800):
    try:
        with open(path, errors="replace") as f:
            return f.read()[-n:]
    except OSError:
        return ""


def lab_snapshot(study_dir):
    """A frozen copy of examples/lab for this study (named by its content hash):
    LIGGGHTS reads its input files while it runs, so editing a scene must never
    reach a running test."""
    files = sorted(f for f in os.listdir(LAB) if os.path.isfile(os.path.join(LAB, f)))
    h = hashlib.sha1()
    for name in files:
        with open(os.path.join(LAB, name), "rb") as f:
            h.update(name.encode() + b"\0" + f.read())
    dest = os.path.join(study_dir, "lab-" + h.hexdigest()[:10])
    if not os.path.isdir(dest):
        tmp = dest + ".partial"
        shutil.rmtree(tmp, ignore_errors=True)
        os.makedirs(tmp)
        for name in files:
            shutil.copy2(os.path.join(LAB, name), tmp)
        os.replace(tmp, dest)
    return dest


def execute(job, exe, cache, study_dir, log, lab=LAB):
    """Runs one job (sample, scene, analyze-run); returns its result document."""
    sample_dir = cache.ensure(job.sample, log)
    run_dir = os.path.join(study_dir, "runs", job.key)
    shutil.rmtree(run_dir, ignore_errors=True)
    os.makedirs(run_dir)
    write_json_atomic(os.path.join(run_dir, "job.json"),
                      {"identity": job.identity, "point": job.point, "label": job.label})
    load0 = load_average()
    rc, wall, cpu, rss = run_measured(job.command(exe, sample_dir, run_dir, lab),
                                      os.path.join(run_dir, "run.stdout"))
    result = {"key": job.key, "test": job.test, "point": job.point, "label": job.label,
              "identity": job.identity, "sample_dir": sample_dir,
              "sample": sample_info(sample_dir), "wall_s": wall, "cpu_s": cpu,
              "peak_rss_kb": rss, "exit_code": rc, "exe": exe, "lab": lab,
              "commit": os.environ.get("SOFTBOND_COMMIT") or git_commit(),
              "load_start": load0, "load_end": load_average(),
              "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    result["stop"] = read_json(os.path.join(run_dir, "stop.json"), {})
    result["test_json"] = read_json(os.path.join(run_dir, "test.json"), {})
    if rc != 0:
        result["error"] = "LIGGGHTS exit %d: %s" % (rc, tail(os.path.join(run_dir, "log.lammps")))
        return result
    arc, _, _, _ = run_measured(ANALYZE + [run_dir], os.path.join(run_dir, "analyze.log"))
    result["summary"] = read_json(os.path.join(run_dir, "summary.json"), {})
    if arc != 0:
        result["error"] = "analyze-run exit %d: %s" % (arc, tail(os.path.join(run_dir,
                                                                            "analyze.log")))
    return result


# ----------------------------------------------------------------------------
# The queue
# ----------------------------------------------------------------------------

class Study:
    """Runs a list of jobs over `jobs` workers, resumably, with progress lines."""

    def __init__(self, name, out_dir, jobs=None, exe=DEFAULT_EXE, cache_dir=None,
                 stream=sys.stdout):
        if jobs is not None and jobs < 1:
            raise StudyError("--jobs %d is not accepted; accepted: an integer >= 1" % jobs)
        if not os.access(exe, os.X_OK):
            raise StudyError("executable %s not found; build it first: bash "
                             "examples/berea/main-job, or cmake -S . -B build && cmake "
                             "--build build -j2" % exe)
        self.name, self.dir, self.exe = name, os.path.abspath(out_dir), exe
        self.workers = jobs or os.cpu_count() or 1
        cache = cache_dir or os.path.join(os.path.dirname(self.dir), "samples")
        self.cache = SampleCache(os.path.abspath(cache), exe)
        self.stream = stream
        self.lock = threading.Lock()
        os.makedirs(os.path.join(self.dir, "runs"), exist_ok=True)
        self.lab = os.environ.get("SOFTBOND_LAB_DIR") or lab_snapshot(self.dir)

    def log(self, msg):
        with self.lock:
            self.stream.write("%s: %s\n" % (self.name, msg))
            self.stream.flush()

    def result_path(self, job):
        return os.path.join(self.dir, "runs", job.key, "result.json")

    def result(self, job):
        return read_json(self.result_path(job))

    def run(self, jobs, describe=None):
        """Runs every job without a result; returns {key: result} for all jobs."""
        describe = describe or (lambda job, res: job.label)
        first = {}
        for j in jobs:   # a test shared by several points runs once, under its first label
            first.setdefault(j.key, j)
        unique = list(first.values())
        todo = [j for j in unique if self.result(j) is None]
        total, done0 = len(unique), len(unique) - len(todo)
        self.log("%d tests, %d already done, %d to run on %d workers (%s)"
                 % (total, done0, len(todo), min(self.workers, max(1, len(todo))), self.dir))
        state = {"done": done0, "total": total, "t0": time.time(), "walls": {}, "failed": 0}

        def work(job):
            if interrupts.interrupted.is_set():
                return
            try:
                res = execute(job, self.exe, self.cache, self.dir, self.log, self.lab)
            except (StudyError, OSError, ValueError) as e:
                res = {"key": job.key, "test": job.test, "point": job.point,
                       "label": job.label, "error": str(e)}
            if not interrupts.interrupted.is_set():  # a run cut short is run again on resume
                self.finish(job, res, todo, state, describe)

        with ThreadPoolExecutor(max_workers=self.workers) as pool:
            list(pool.map(work, todo))
        if state["failed"]:
            self.log("%d of %d tests failed; their run directories keep the logs"
                     % (state["failed"], len(todo)))
        return {j.key: self.result(j) or read_json(self.failed_path(j)) for j in unique}

    def failed_path(self, job):
        return os.path.join(self.dir, "runs", job.key, "failed.json")

    def finish(self, job, res, todo, state, describe):
        os.makedirs(os.path.dirname(self.failed_path(job)), exist_ok=True)  # failed before its run
        if "error" in res:
            write_json_atomic(self.failed_path(job), res)
        else:
            write_json_atomic(self.result_path(job), res)
        with self.lock:
            state["done"] += 1
            state["failed"] += "error" in res
            state["walls"].setdefault(job.test, []).append(res.get("wall_s", 0.0))
            if "error" in res:
                text = "%s FAILED: %s" % (job.label, res["error"].splitlines()[0][:200])
            else:
                text = describe(job, res)
            self.stream.write("[%d/%d] %s %s (elapsed %s, eta %s)\n"
                              % (state["done"], state["total"], self.name, text,
                                 fmt_hms(time.time() - state["t0"]), self.eta(todo, state)))
            self.stream.flush()

    def eta(self, todo, state):
        finished = sum(len(v) for v in state["walls"].values())
        left = [j for j in todo][finished:]
        if not left:
            return "0:00"
        mean_all = sum(sum(v) for v in state["walls"].values()) / max(1, finished)
        total = sum(_mean(state["walls"].get(j.test)) or mean_all for j in left)
        return fmt_hms(total / self.workers)


def open_study(prog: str, name: str, out_dir: str, jobs: Optional[int]) -> "Study":
    """The Study of a driver; a wrong argument stops the driver naming it (exit 2)."""
    try:
        return Study(name, out_dir, jobs=jobs)
    except StudyError as e:
        fail(prog, str(e))


def results_of(study: "Study", jobs: list, report_only: bool, describe=None) -> dict:
    """{key: result} of the jobs: the finished ones only with report_only, else after
    running every job without a result."""
    if report_only:
        return {j.key: study.result(j) for j in jobs}
    return study.run(jobs, describe)


def _mean(values):
    return sum(values) / len(values) if values else None


# ----------------------------------------------------------------------------
# Summary collection
# ----------------------------------------------------------------------------

def reached_post_peak(res):
    """True when the test stopped itself past its peak (its strength is a peak)."""
    return bool(res and "error" not in res and res.get("stop", {}).get("stop_reason") == "post_peak"
                and res.get("summary", {}).get("reached_80_post_peak"))


def failure_reason(res):
    """Why a test gave no strength: LIGGGHTS's first ERROR line, the analysis error or the
    scene's stop reason (stop.json); None when it stopped past its peak."""
    if reached_post_peak(res):
        return None
    if not res:
        return "not run"
    if "error" in res:
        errors = [ln.strip() for ln in res["error"].splitlines() if ln.strip().startswith("ERROR")]
        return errors[0] if errors else res["error"].splitlines()[0][:300]
    return "stopped: %s" % res.get("stop", {}).get("stop_reason", "no stop.json")


# The keys of a run summary that hold its test's peak strength [MPa]; a test has one of them.
STRENGTH_KEYS = ("ucs_mpa", "uts_mpa", "bts_mpa", "sigma1_peak_mpa", "nominal_peak_mpa")


def summary_strength_mpa(summary: dict):
    """The peak strength a run summary holds [MPa] (None if it holds none)."""
    return next((summary[k] for k in STRENGTH_KEYS if summary.get(k) is not None), None)


def strength_mpa(res):
    """The test's peak strength [MPa], or None when it did not get past its peak."""
    if not reached_post_peak(res):
        return None
    return summary_strength_mpa(res["summary"])


def pair_row(point, ucs, uts):
    """One row of a UCS + direct-tension study point (None where not reached)."""
    su = (ucs or {}).get("summary", {})
    st = (uts or {}).get("summary", {})
    c, t = strength_mpa(ucs), strength_mpa(uts)
    row = dict(point)
    row.update({
        "ucs_mpa": c, "uts_mpa": t, "ratio": c / t if c and t else None,
        "young_gpa": su.get("young_gpa") if c else None,
        "poisson": su.get("poisson") if c else None,
        "ucs_peak_strain": su.get("peak_strain") if c else None,
        "uts_peak_strain": st.get("peak_strain") if t else None,
        "eta_sc_peak_pct": su.get("eta_pct_peak"), "eta_sc_80_pct": su.get("eta_pct_80"),
        "eta_st_peak_pct": st.get("eta_pct_peak"), "eta_st_80_pct": st.get("eta_pct_80"),
        "ucs_tensile_80": su.get("n_tensile_80"), "ucs_shear_80": su.get("n_shear_80"),
        "uts_tensile_80": st.get("n_tensile_80"), "uts_shear_80": st.get("n_shear_80"),
        "bending_share_ucs": su.get("bending_share_mean_peak"),
        "bending_share_uts": st.get("bending_share_mean_peak"),
        "ucs_steps": (ucs or {}).get("stop", {}).get("final_step"),
        "uts_steps": (uts or {}).get("stop", {}).get("final_step"),
        "ucs_stop": (ucs or {}).get("stop", {}).get("stop_reason", "missing"),
        "uts_stop": (uts or {}).get("stop", {}).get("stop_reason", "missing"),
        "wall_s": sum((r or {}).get("wall_s", 0.0) for r in (ucs, uts)),
        "cpu_s": sum((r or {}).get("cpu_s", 0.0) for r in (ucs, uts)),
    })
    smp = (ucs or uts or {}).get("sample", {})
    row.update({"porosity": smp.get("porosity"), "coordination": smp.get("coordination"),
                "n_particles": smp.get("n_particles"),
                "n_bonds": (ucs or uts or {}).get("test_json", {}).get("n_bonds")})
    return row


def write_csv(path, rows, columns=None):
    """Plain CSV (one header line), atomically; None is written as an empty cell."""
    columns = columns or sorted({k for r in rows for k in r})
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(_cell(r.get(c)) for c in columns) + "\n")
    os.replace(tmp, path)


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return "%.6g" % v
    return str(v).replace(",", ";")


def read_csv(path: str) -> List[Dict[str, Any]]:
    """The rows of a results.csv written by write_csv, as the dicts it was given: an empty cell
    is None, an integer literal an int, another number a float (6 significant digits, as
    written), any other text a string with its commas back (write_csv writes them as ";")."""
    with open(path) as f:
        lines = f.read().splitlines()
    if not lines:
        return []
    columns = lines[0].split(",")
    return [dict(zip(columns, (_uncell(c) for c in line.split(",")))) for line in lines[1:]]


def add_report_options(parser, writes: str) -> None:
    """A study driver's --report-only and --report-from CSV, which write `writes` (e.g.
    "DIR/REPORT.md and its plots") without running a test."""
    parser.add_argument("--report-only", action="store_true",
                        help="write %s from the finished tests, run nothing" % writes)
    parser.add_argument("--report-from", metavar="CSV",
                        help="write %s from this results.csv (e.g. the committed rows) instead "
                             "of the run directories; run nothing" % writes)


def report_rows(prog: str, path: str, columns: List[str],
                option: str = "--report-from") -> List[Dict[str, Any]]:
    """read_csv of a study's results.csv given by a driver's option; exit 2 naming the option,
    the file and what is accepted when it cannot be read or lacks one of the columns."""
    try:
        rows = read_csv(path)
    except (OSError, UnicodeDecodeError) as e:
        fail(prog, "%s %s: %s; accepted: a results.csv of %s" % (
            option, path, getattr(e, "strerror", None) or str(e), prog))
    missing = [c for c in columns if rows and c not in rows[0]]
    if not rows or missing:
        fail(prog, "%s %s: %s; accepted: a results.csv of %s with the columns %s" % (
            option, path, "no rows" if not rows else "no column " + missing[0], prog,
            ",".join(columns)))
    return rows


def _uncell(text: str) -> Any:
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text.replace(";", ",")


def mean_spread(values):
    """(mean, half range, n) of the numbers among values (None ignored)."""
    vals = [v for v in values if v is not None]
    if not vals:
        return None, None, 0
    m = sum(vals) / len(vals)
    return m, 0.5 * (max(vals) - min(vals)), len(vals)


def group(rows, keys):
    """Rows grouped by the values of `keys` (order of first appearance)."""
    out = {}
    for r in rows:
        out.setdefault(tuple(r.get(k) for k in keys), []).append(r)
    return out
