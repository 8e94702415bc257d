"""softbond run [options]: lab tests on one cached specimen, analysed and rendered.

  softbond run [--tests ucs,uts] [--diameter D] [--height H] [--seed N] [--bond-seed N]
      [--material FILE] [--preset fast|standard|publication] [--rate-ucs R] [--rate-uts R]
      [--alpha A] [--confining S] [--np N] [--genesis-np N] [--var NAME=VALUE ...]
      [--no-render] [--resume] [--out DIR] [--exe PATH] [--label TEXT]

The default is the README's quick Berea sandstone baseline (Ma & Huang Table 1): a cylinder
D = 24 mm, H = 48 mm (genesis seed 1), uniaxial compression (examples/lab/in.ucs) and direct
tension (in.uts) side by side on one core each, then `softbond analyze` and `softbond
render` of each test and OUT/summary.json (printed at the end).

Specimens, made once by `softbond sample` and cached: OUT/sample/ (the cylinder D x H of
ucs, uts, triaxial, extension), OUT/sample-disc/ (a disc of diameter D, thickness D/2, for
brazilian and scb), OUT/sample-prism/ (a beam of height and thickness W = D/2, length 5 W).
A cached specimen is reused; one whose spec.json records other genesis options is made anew.

Outputs: OUT/<test>/ per test (stress_strain.csv, cracks.csv, cracks.pvd + cracks_*.vtp,
particles/, summary.json, plots, cracks.png), OUT/<test>.stderr (the scene's stderr, also
shown on the terminal: its progress line of strain, stress, cracks, steps/s and ETA), and
OUT/summary.json.  With --np 1 the tests run side by side, with --np N > 1 one after the
other on N MPI ranks each.  --resume keeps finished tests (stop.json present) and continues
killed ones from their last checkpoint (ucs and uts write one every 20,000 steps); give it
the options of the interrupted run.  A specimen made anew runs every test again.

OUT/summary.json: for ucs and uts the keys examples/berea/EXPECTED.md lists (ucs_mpa, uts_mpa,
ratio, young_gpa, poisson, eta_sc_pct, eta_st_pct, ...); for every other test an entry named
after it (strength_mpa and the test's own values: sigma3_mpa, kic_mpa_sqrt_m, ...); the
reached_peak and stop_reason of every test; the specimen, time step and bond count of the
first test; the run times.

Exit codes: 0; 1 a scene, the genesis or the analysis failed (the scene's ERROR line is
printed); 2 a bad argument; 3 a test stopped before its peak and 80 % post-peak (stop.json
reached_peak false): it gets no strength, and no UCS/UTS ratio is written; 130 interrupted.
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from typing import BinaryIO, Dict, List, Optional

from softbond import engine, interrupts, repo

Args = argparse.Namespace

PROG = "softbond run"
TESTS = engine.TESTS
PRESETS = ("fast", "standard", "publication")
SHAPE_OF_TEST = {"ucs": "cylinder", "uts": "cylinder", "triaxial": "cylinder",
                 "extension": "cylinder", "brazilian": "disc", "scb": "disc", "beam": "prism"}
SAMPLE_DIR_OF_SHAPE = {"cylinder": "sample", "disc": "sample-disc", "prism": "sample-prism"}
CONFINED_TESTS = ("triaxial", "extension")
# Scene variables the output layout depends on: set by this command only.
RESERVED_VARS = ("labdir", "sampledir", "outdir", "np", "resume")
MPA = 1e6
EXIT_FAILED, EXIT_BAD_ARGUMENT, EXIT_NO_PEAK = 1, 2, 3


class RunFailed(Exception):
    """A step failed; its message is printed and the command exits 1."""


# ----------------------------------------------------------------------------
# Arguments
# ----------------------------------------------------------------------------

def build_parser(prog: str) -> argparse.ArgumentParser:
    """The options; the help's epilog is this module's docstring."""
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="\n\n".join(__doc__.split("\n\n")[2:]))
    p.add_argument("--tests", metavar="LIST", default="ucs,uts",
                   help="comma-separated, of: %s (ucs,uts)" % ",".join(TESTS))
    p.add_argument("--diameter", metavar="D", type=float, default=0.024,
                   help="specimen diameter D [m] (0.024)")
    p.add_argument("--height", metavar="H", type=float, default=0.048,
                   help="cylinder height H [m] (0.048)")
    p.add_argument("--seed", metavar="N", type=int, default=1,
                   help="genesis seed, integer >= 1 (1)")
    p.add_argument("--bond-seed", metavar="N", type=int, default=4711,
                   help="bond-strength seed of the scenes, integer >= 1 (4711)")
    p.add_argument("--material", metavar="FILE", help="material snippet (`variable NAME index "
                   "VALUE` lines, e.g. sigma, chi, tau) read by every scene before its defaults")
    p.add_argument("--preset", metavar="NAME", default="standard",
                   help="fast | standard | publication (standard: rate 2 /s, dtfac 0.46, "
                   "alpha 0.7; examples/lab/presets.in)")
    p.add_argument("--rate-ucs", metavar="R", type=float,
                   help="axial strain rate of ucs [1/s] (preset's)")
    p.add_argument("--rate-uts", metavar="R", type=float,
                   help="axial strain rate of uts [1/s] (preset's)")
    p.add_argument("--alpha", metavar="A", type=float,
                   help="local damping, in [0, 1) (preset's)")
    p.add_argument("--confining", metavar="S", type=float, help="confining stress of triaxial "
                   "(sigma3) and extension (sigma1) [MPa]; required by those two tests")
    p.add_argument("--np", metavar="N", type=int, default=1,
                   help="MPI ranks per test (1: side by side)")
    p.add_argument("--genesis-np", metavar="N", type=int, default=1,
                   help="MPI ranks of the genesis (1)")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="one more scene variable for every test (repeatable); the options "
                   "above win over a --var of the same name")
    p.add_argument("--no-render", action="store_true", help="no ParaView pictures")
    p.add_argument("--resume", action="store_true", help="keep finished tests, continue "
                   "killed ones from their checkpoint")
    p.add_argument("--out", metavar="DIR", help="output directory (out/berea-quick)",
                   default=os.path.join(repo.REPO, "out", "berea-quick"))
    p.add_argument("--exe", metavar="PATH", default=repo.DEFAULT_EXE, help="liggghts-softbond "
                   "executable (build/liggghts-softbond, or $SOFTBOND_EXECUTABLE)")
    p.add_argument("--label", metavar="TEXT", default="Berea quick",
                   help="title of the pictures ('Berea quick')")
    p.add_argument("--prog", default=prog, help=argparse.SUPPRESS)  # the name in messages
    return p


def program_name(argv: List[str]) -> str:
    """The name messages carry: the last --prog NAME (the wrapper scripts pass theirs), else
    PROG."""
    name = PROG
    for i, arg in enumerate(argv):
        if arg == "--prog" and i + 1 < len(argv):
            name = argv[i + 1]
        elif arg.startswith("--prog="):
            name = arg.split("=", 1)[1]
    return name


def parse_args(argv: List[str]) -> Args:
    """The checked options (exit code 2 on a bad one)."""
    a = build_parser(program_name(argv)).parse_args(argv)
    check_args(a)
    return a


def bad(a: Args, msg: str) -> None:
    """Stops with exit code 2 and the message, under the command's name."""
    engine.fail(a.prog, msg)


def check_tests(a: Args) -> None:
    """--tests: a comma-separated subset of the lab scenes, each once (a.test_list)."""
    words = a.tests.split(",")
    for word in words:
        if word not in TESTS:
            bad(a, "--tests %s: %r is not accepted; accepted: a comma-separated subset of %s"
                % (a.tests, word, ",".join(TESTS)))
    if len(set(words)) != len(words):
        bad(a, "--tests %s: a test is named twice; accepted: each of %s at most once"
            % (a.tests, ",".join(TESTS)))
    a.test_list = words


def check_numbers(a: Args) -> None:
    """Sizes, seeds, ranks, rates and damping within their ranges."""
    for option, value in (("--diameter", a.diameter), ("--height", a.height)):
        if not (math.isfinite(value) and value > 0):
            bad(a, "%s %g is not accepted; accepted: a length > 0 m" % (option, value))
    for option, value in (("--seed", a.seed), ("--bond-seed", a.bond_seed), ("--np", a.np),
                          ("--genesis-np", a.genesis_np)):
        if value < 1:
            bad(a, "%s %d is not accepted; accepted: an integer >= 1" % (option, value))
    for option, value, test in (("--rate-ucs", a.rate_ucs, "ucs"),
                                ("--rate-uts", a.rate_uts, "uts")):
        if value is not None and not (math.isfinite(value) and value > 0):
            bad(a, "%s %g is not accepted; accepted: a strain rate > 0 /s" % (option, value))
        if value is not None and test not in a.test_list:
            bad(a, "%s %g: --tests %s has no %s test" % (option, value, a.tests, test))
    if a.alpha is not None and not 0 <= a.alpha < 1:
        bad(a, "--alpha %g is not accepted; accepted: local damping in [0, 1)" % a.alpha)


def check_confining(a: Args) -> None:
    """--confining: given exactly when triaxial or extension is run, and >= 0 MPa."""
    confined = [t for t in a.test_list if t in CONFINED_TESTS]
    if a.confining is None and confined:
        bad(a, "--tests %s: %s needs --confining [MPa], a stress >= 0"
            % (a.tests, " and ".join(confined)))
    if a.confining is not None and not confined:
        bad(a, "--confining %g: only triaxial and extension take a confining stress; "
            "--tests %s has neither" % (a.confining, a.tests))
    if a.confining is not None and not (math.isfinite(a.confining) and a.confining >= 0):
        bad(a, "--confining %g is not accepted; accepted: a stress >= 0 MPa" % a.confining)


def check_vars(a: Args) -> None:
    """--var NAME=VALUE entries (a.scene_vars), none of the layout's own variables."""
    a.scene_vars = []
    for entry in a.var:
        name, sep, value = entry.partition("=")
        if not sep or not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", name) or not value:
            bad(a, "--var %s is not accepted; accepted: NAME=VALUE (a scene variable name, "
                "a non-empty value)" % entry)
        if name in RESERVED_VARS:
            bad(a, "--var %s: %s is set by %s itself (the output layout; see --out, --np, "
                "--resume); accepted: any other scene variable" % (entry, name, PROG))
        a.scene_vars.append((name, value))


def check_files(a: Args) -> None:
    """--preset, --material and --exe; the paths made absolute."""
    if a.preset not in PRESETS:
        bad(a, "--preset %s is not accepted; accepted: %s" % (a.preset, " | ".join(PRESETS)))
    if a.material is not None:
        if not os.path.isfile(a.material):
            bad(a, "--material %s: no such file; accepted: a material snippet of 'variable "
                "NAME index VALUE' lines (e.g. examples/calibrate/berea-quick.in)" % a.material)
        a.material = os.path.abspath(a.material)
    if not (os.path.isfile(a.exe) and os.access(a.exe, os.X_OK)):
        bad(a, "--exe %s: not an executable file; accepted: the liggghts-softbond "
            "executable (build it: cmake -S . -B build && cmake --build build -j2 --target "
            "liggghts-softbond)" % a.exe)
    a.exe, a.out = os.path.abspath(a.exe), os.path.abspath(a.out)


def check_args(a: Args) -> None:
    """Every check of the options; the first failing one stops with exit code 2."""
    check_tests(a)
    check_numbers(a)
    check_confining(a)
    check_vars(a)
    check_files(a)


# ----------------------------------------------------------------------------
# Progress
# ----------------------------------------------------------------------------

class Progress:
    """The command's lines: `PROG [k/4] stage (elapsed N s)` and `PROG: message`."""

    def __init__(self, prog: str) -> None:
        self.prog, self.t0 = prog, int(time.time())

    def stage(self, k: int, what: str) -> None:
        self.say("%s [%d/4] %s (elapsed %d s)" % (self.prog, k, what, int(time.time()) - self.t0))

    def info(self, msg: str) -> None:
        self.say("%s: %s" % (self.prog, msg))

    def warn(self, msg: str) -> None:
        sys.stdout.flush()
        sys.stderr.write("%s: %s\n" % (self.prog, msg))
        sys.stderr.flush()

    @staticmethod
    def say(line: str) -> None:
        sys.stdout.write(line + "\n")
        sys.stdout.flush()


# ----------------------------------------------------------------------------
# 1. Specimens
# ----------------------------------------------------------------------------

def sample_of_shape(a: Args, shape: str) -> engine.Sample:
    """The specimen of a shape: the cylinder D x H, the disc D x D/2, the beam 5W x W x W."""
    if shape == "disc":
        return engine.Sample("quick", a.seed, shape="disc", diameter=a.diameter)
    if shape == "prism":
        w = 0.5 * a.diameter
        return engine.Sample("quick", a.seed, shape="prism", width=5 * w, depth=w, height=w)
    return engine.Sample("quick", a.seed, diameter=a.diameter, height=a.height)


def describe_sample(sample: engine.Sample) -> str:
    """The specimen's shape and size, for the genesis line."""
    size = sample.size
    if sample.shape == "disc":
        return "D = %g m, thickness %g m disc" % (size["diameter"], 0.5 * size["diameter"])
    if sample.shape == "prism":
        return "%g x %g x %g m prism" % (size["width"], size["depth"], size["height"])
    return "D = %g m, H = %g m cylinder" % (size["diameter"], size["height"])


def cached(path: str, sample: engine.Sample, progress: Progress) -> bool:
    """True if path holds this sample (a sample without spec.json is taken as it is)."""
    if not all(os.path.isfile(os.path.join(path, f)) for f in ("sample.json", "sample.data")):
        return False
    spec = engine.read_json(os.path.join(path, "spec.json"))
    if spec is not None and spec != json.loads(engine.canonical(sample.spec)):
        progress.info("the cached sample %s was made with other genesis options (its "
                      "spec.json); making it anew" % path)
        return False
    progress.info("using the cached sample %s" % path)
    return True


def make_sample(a: Args, sample: engine.Sample, path: str, progress: Progress) -> None:
    """`softbond sample` into path (its output in OUT/genesis*.log), then spec.json."""
    name = os.path.basename(path)
    log_path = os.path.join(a.out, "genesis.log" if name == "sample" else "genesis-%s.log"
                            % sample.shape)
    progress.info("genesis of a %s (seed %d) -> %s" % (describe_sample(sample), a.seed, path))
    shutil.rmtree(path, ignore_errors=True)
    cmd = (repo.toolkit("sample") + sample.make_args()
           + ["--out", path, "--exe", a.exe, "--np", str(a.genesis_np)])
    with open(log_path, "w") as log:
        proc = interrupts.start(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            rc = proc.wait()
        finally:
            interrupts.done(proc)
    if rc != 0:
        raise RunFailed("genesis failed, see %s" % log_path)
    engine.write_json_atomic(os.path.join(path, "spec.json"), sample.spec)


def ensure_samples(a: Args, progress: Progress) -> Dict[str, dict]:
    """{shape: {"path", "made"}} of the specimens the tests need, made where not cached."""
    samples = {}
    for shape in sorted({SHAPE_OF_TEST[t] for t in a.test_list}):
        path = os.path.join(a.out, SAMPLE_DIR_OF_SHAPE[shape])
        sample = sample_of_shape(a, shape)
        made = not cached(path, sample, progress)
        if made:
            make_sample(a, sample, path, progress)
        samples[shape] = {"path": path, "made": made}
    return samples


# ----------------------------------------------------------------------------
# 2. The scenes
# ----------------------------------------------------------------------------

def scene_command(a: Args, test: str, sample_dir: str, resume: bool) -> List[str]:
    """The scene's command line, in the order examples/berea/run-quick always used."""
    d0 = engine.sample_info(sample_dir).get("diameter_m")   # None for a prism
    cmd = []
    if a.np > 1:
        cmd += ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(a.np)]
    cmd += [a.exe, "-in", os.path.join(repo.LAB, "in.%s" % test), "-var", "labdir", repo.LAB,
            "-var", "sampledir", sample_dir, "-var", "outdir", os.path.join(a.out, test)]
    cmd += (["-var", "D0", repr(d0)] if d0 else []) + ["-var", "seed", str(a.bond_seed)]
    cmd += ["-var", "np", str(a.np), "-var", "preset", a.preset]
    cmd += ["-var", "resume", "1"] if resume else []
    rate = {"ucs": a.rate_ucs, "uts": a.rate_uts}.get(test)
    cmd += ["-var", "rate", repr(rate)] if rate is not None else []
    cmd += ["-var", "alpha", repr(a.alpha)] if a.alpha is not None else []
    cmd += ["-var", "material", a.material] if a.material else []
    if test in CONFINED_TESTS:
        cmd += ["-var", "confining", repr(a.confining * MPA)]
    for name, value in a.scene_vars:
        cmd += ["-var", name, value]
    # -screen /dev/null, not none: LIGGGHTS 3.8 crashes reading the platen STL without a
    # screen; -log none: the scenes open OUT/<test>/log.lammps themselves
    return cmd + ["-log", "none", "-screen", "/dev/null"]


def plan_test(a: Args, test: str, sample: dict, progress: Progress) -> Optional[bool]:
    """None if the test is kept from before, else whether it resumes from its checkpoint
    (a test that starts afresh has its directory removed)."""
    run_dir = os.path.join(a.out, test)
    if a.resume and not sample["made"]:
        if os.path.isfile(os.path.join(run_dir, "stop.json")):
            progress.info("%s finished before, kept (%s)" % (test, os.path.join(run_dir,
                                                                                "stop.json")))
            return None
        if os.path.isfile(os.path.join(run_dir, "restart", "state.in")):
            progress.info("%s resumes from its checkpoint (%s)"
                          % (test, os.path.join(run_dir, "restart")))
            return True
    shutil.rmtree(run_dir, ignore_errors=True)
    return False


def pump(stream: BinaryIO, path: str) -> None:
    """Copies a child's stderr to path and to this process's stderr, as it comes."""
    with open(path, "wb") as copy:
        while True:
            chunk = stream.read1(65536)
            if not chunk:
                return
            copy.write(chunk)
            copy.flush()
            sys.stderr.buffer.write(chunk)
            sys.stderr.buffer.flush()


def run_scene(cmd: List[str], stderr_path: str) -> int:
    """The scene's exit code; its stdout is dropped, its stderr teed to stderr_path."""
    proc = interrupts.start(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        pump(proc.stderr, stderr_path)
        return proc.wait()
    finally:
        proc.stderr.close()
        interrupts.done(proc)


def error_lines(stderr_path: str) -> List[str]:
    """Every ERROR line of a scene's stderr with the line after it, else its last 5 lines."""
    try:
        with open(stderr_path, errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        return []
    picked = []
    for i, line in enumerate(lines):
        if line.startswith("ERROR"):
            picked += [l for l in lines[i:i + 2] if l not in picked[-2:]]
    return picked or lines[-5:]


def report_failure(a: Args, test: str, rc: int, progress: Progress) -> None:
    """The failed test, its exit code and ERROR lines, and where its full output is."""
    stderr_path = os.path.join(a.out, "%s.stderr" % test)
    progress.warn("%s run failed (exit code %d); its error:" % (test, rc))
    sys.stderr.write("".join(line + "\n" for line in error_lines(stderr_path)))
    sys.stderr.write("  (full output: %s and %s)\n"
                     % (stderr_path, os.path.join(a.out, test, "log.lammps")))
    sys.stderr.flush()


def stage_name(a: Args, todo: List[str]) -> str:
    """'UCS and UTS in parallel (preset standard)', or with --np N > 1
    'UCS on N ranks (preset standard), then UTS'."""
    names = [t.upper() for t in (todo or a.test_list)]
    if a.np > 1:
        return "%s on %d ranks (preset %s)%s" % (names[0], a.np, a.preset, "".join(
            ", then " + n for n in names[1:]))
    if len(names) == 1:
        return "%s (preset %s)" % (names[0], a.preset)
    return "%s and %s in parallel (preset %s)" % (", ".join(names[:-1]), names[-1], a.preset)


def run_tests(a: Args, samples: Dict[str, dict], progress: Progress) -> None:
    """Runs the tests not kept from before: side by side with --np 1, else one by one."""
    plans = {t: plan_test(a, t, samples[SHAPE_OF_TEST[t]], progress) for t in a.test_list}
    todo = [t for t in a.test_list if plans[t] is not None]
    progress.stage(2, stage_name(a, todo))
    codes = {}

    def one(test):
        sample_dir = samples[SHAPE_OF_TEST[test]]["path"]
        codes[test] = run_scene(scene_command(a, test, sample_dir, plans[test]),
                                os.path.join(a.out, "%s.stderr" % test))

    if a.np <= 1:
        threads = [threading.Thread(target=one, args=(t,), daemon=True) for t in todo]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    else:
        for test in todo:
            one(test)
    failed = [t for t in todo if codes.get(t) != 0]
    for test in failed:
        report_failure(a, test, codes.get(test, -1), progress)
    if failed:
        raise RunFailed(None)


def print_done_lines(a: Args) -> None:
    """The scenes' LAB_DONE lines (their log.lammps), as run-quick printed them."""
    for test in a.test_list:
        try:
            with open(os.path.join(a.out, test, "log.lammps"), errors="replace") as f:
                for line in f:
                    if "LAB_DONE" in line and not line.startswith("print"):
                        sys.stdout.write(line)
        except OSError:
            pass
    sys.stdout.flush()


# ----------------------------------------------------------------------------
# 3. Post-processing and pictures
# ----------------------------------------------------------------------------

def run_tool(args: List[str], stdout_path: str, stderr_path: str, mode: str = "w") -> int:
    """The exit code of a toolkit subcommand run as a child, its output to the two files."""
    with open(stdout_path, mode) as out, open(stderr_path, mode) as err:
        proc = interrupts.start(repo.toolkit(*args), stdout=out, stderr=err)
        try:
            return proc.wait()
        finally:
            interrupts.done(proc)


def analyze_tests(a: Args) -> None:
    """`softbond analyze` of every test (OUT/<test>/analyze.txt, analyze.log)."""
    for test in a.test_list:
        run_dir = os.path.join(a.out, test)
        rc = run_tool(["analyze", run_dir], os.path.join(run_dir, "analyze.txt"),
                      os.path.join(run_dir, "analyze.log"))
        if rc != 0:
            raise RunFailed("analyze failed on %s (see analyze.log)" % run_dir)


def render_test(a: Args, test: str) -> None:
    """The picture at 80 % post-peak with the particles; without them if that fails."""
    run_dir = os.path.join(a.out, test)
    log = os.path.join(run_dir, "render.log")
    args = ["render", run_dir, os.path.join(run_dir, "cracks.png"), "--at", "80",
            "--view", "front", "--title", "%s %s" % (a.label, test)]
    if run_tool(args, log, log) != 0:
        run_tool(args[:5] + ["--particles", "none"] + args[5:], log, log, mode="a")


def render_tests(a: Args, progress: Progress) -> None:
    """The pictures of every test side by side; a line for each one that is missing."""
    threads = [threading.Thread(target=render_test, args=(a, t), daemon=True)
               for t in a.test_list]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for test in a.test_list:
        if not os.path.isfile(os.path.join(a.out, test, "cracks.png")):
            progress.warn("no picture for %s (see %s)"
                          % (test, os.path.join(a.out, test, "render.log")))


# ----------------------------------------------------------------------------
# 4. The summary
# ----------------------------------------------------------------------------

def load_test(out: str, test: str) -> dict:
    """A test's summary.json, test.json and stop.json."""
    run_dir = os.path.join(out, test)
    docs = {}
    for name in ("summary", "test", "stop"):
        with open(os.path.join(run_dir, name + ".json")) as f:
            docs[name] = json.load(f)
    docs["reached"] = bool(docs["stop"].get("reached_peak"))
    return docs


def report_no_peak(prog: str, test: str, stop: dict) -> None:
    """Why a test has no strength: its stop reason and strain."""
    sys.stderr.write("%s: %s stopped by %s at strain %.4g (max %.4g) before its peak and "
                     "80 %% post-peak: no strength, no ratio\n"
                     % (prog, test, stop["reason"], stop["strain"], stop["max_strain"]))


def if_reached(doc: dict, key: str) -> Optional[float]:
    """A peak value of a test's summary, or None when it stopped before its peak."""
    return doc["summary"][key] if doc["reached"] else None


def ucs_uts_keys(runs: Dict[str, dict]) -> dict:
    """The keys of the UCS and direct tension pair, in run-quick's order (null where absent)."""
    u, t = runs.get("ucs"), runs.get("uts")
    s = {}
    if u:
        s["ucs_mpa"] = if_reached(u, "ucs_mpa")
    if t:
        s["uts_mpa"] = if_reached(t, "uts_mpa")
    if u and t:
        c, ten = s["ucs_mpa"], s["uts_mpa"]
        s["ratio"] = c / ten if c is not None and ten is not None else None
    return s


def elastic_keys(runs: Dict[str, dict]) -> dict:
    """E, nu, the crack shares eta and the peak strains, in run-quick's order."""
    u, t = runs.get("ucs"), runs.get("uts")
    s = {}
    if u:
        s.update(young_gpa=u["summary"]["young_gpa"], poisson=u["summary"]["poisson"],
                 eta_sc_pct=if_reached(u, "eta_pct_80"))
    if t:
        s["eta_st_pct"] = if_reached(t, "eta_pct_80")
    if u:
        s.update(young_fit_gpa=u["summary"]["young_fit_gpa"],
                 poisson_fit=u["summary"]["poisson_fit"])
    if t:
        s["young_tension_gpa"] = t["summary"]["young_gpa"]
    if u:
        s["ucs_peak_strain"] = if_reached(u, "peak_strain")
    if t:
        s["uts_peak_strain"] = if_reached(t, "peak_strain")
    return s


# Peak values of such a test (null before its peak), and its set-up (always there).
OTHER_PEAK_KEYS = ("deviator_peak_mpa", "sigma3_failure_mpa", "kic_mpa_sqrt_m", "peak_load_n",
                   "peak_strain", "eta_pct_80")
OTHER_SETUP_KEYS = ("sigma3_mpa", "sigma1_mpa", "young_gpa", "poisson")


def other_test_entry(doc: dict) -> dict:
    """The summary of a test other than ucs and uts."""
    summary = doc["summary"]
    strength = engine.summary_strength_mpa(summary)
    entry = {"strength_mpa": strength if doc["reached"] else None}
    for key in OTHER_SETUP_KEYS + OTHER_PEAK_KEYS:
        if key in summary:
            entry[key] = summary[key] if doc["reached"] or key in OTHER_SETUP_KEYS else None
    entry["n_cracks_80"] = [summary.get("n_tensile_80"), summary.get("n_shear_80")]
    entry["strain_rate_per_s"] = doc["test"].get("strain_rate_per_s")
    return entry


def cracks_and_rates(runs: Dict[str, dict]) -> dict:
    """80 % post-peak reached by all, crack counts and strain rates of ucs and uts."""
    s = {"reached_80_post_peak": all(bool(d["summary"].get("reached_80_post_peak"))
                                     for d in runs.values())}
    for test in ("ucs", "uts"):
        if test in runs:
            summary = runs[test]["summary"]
            s["n_cracks_80_" + test] = [summary["n_tensile_80"], summary["n_shear_80"]]
    for test in ("ucs", "uts"):
        if test in runs:
            s["strain_rate_%s_per_s" % test] = runs[test]["test"]["strain_rate_per_s"]
    return s


def build_summary(a: Args, runs: Dict[str, dict], samples: Dict[str, dict],
                  times: List[int]) -> dict:
    """OUT/summary.json: run-quick's keys for ucs and uts, one entry per other test; the
    specimen, time step and bond count are those of the first test."""
    first = runs[a.test_list[0]]["test"]   # the specimen and set-up of the first test
    specimen = engine.sample_info(samples[SHAPE_OF_TEST[a.test_list[0]]]["path"])
    s = ucs_uts_keys(runs)
    s["reached_peak"] = {t: d["reached"] for t, d in runs.items()}
    s["stop_reason"] = {t: d["stop"]["reason"] for t, d in runs.items()}
    s["preset"], s["material_file"] = first.get("preset"), first.get("material_file")
    s.update(elastic_keys(runs))
    s.update(cracks_and_rates(runs))
    s["damping_alpha"], s["timestep_s"] = first["damping_alpha"], first["timestep_s"]
    for key in ("diameter_m", "height_m", "n_particles", "porosity"):
        s[key] = specimen[key]
    s["n_bonds"] = first["n_bonds"]
    s["n_bonds_broken_before_loading"] = {t: d["test"].get("n_bonds_broken_before_loading")
                                          for t, d in runs.items()}
    for test in a.test_list:
        if test not in ("ucs", "uts"):
            s[test] = other_test_entry(runs[test])
    s["runtime_genesis_s"] = times[1] - times[0]
    s["runtime_tests_s"] = times[2] - times[1]
    s["runtime_post_s"] = times[3] - times[2]
    return s


def write_summary(a: Args, samples: Dict[str, dict], times: List[int]) -> int:
    """Writes and prints OUT/summary.json; 0, or 3 if a test did not reach its peak."""
    runs = {t: load_test(a.out, t) for t in a.test_list}
    for test, doc in runs.items():
        if not doc["reached"]:
            report_no_peak(a.prog, test, doc["stop"])
    summary = build_summary(a, runs, samples, times)
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    print(json.dumps(summary, indent=2))
    return 0 if all(d["reached"] for d in runs.values()) else EXIT_NO_PEAK


# ----------------------------------------------------------------------------
# The command
# ----------------------------------------------------------------------------

def run(a: Args) -> int:
    """The four stages: genesis, the scenes, the analysis and pictures, the summary."""
    progress = Progress(a.prog)
    os.makedirs(a.out, exist_ok=True)
    stale = os.path.join(a.out, "summary.json")
    if os.path.isfile(stale):
        os.remove(stale)
    times = [progress.t0]
    progress.stage(1, "genesis")
    samples = ensure_samples(a, progress)
    times.append(int(time.time()))
    run_tests(a, samples, progress)
    times.append(int(time.time()))
    print_done_lines(a)
    progress.stage(3, "post-processing")
    analyze_tests(a)
    if not a.no_render:
        render_tests(a, progress)
    times.append(int(time.time()))
    progress.stage(4, "summary")
    return write_summary(a, samples, times)


def main(argv: List[str]) -> int:
    """`softbond run`: 0, 1 a failed step, 2 a bad argument, 3 a test without its peak."""
    a = parse_args(argv)
    try:
        return run(a)
    except RunFailed as e:
        if e.args and e.args[0]:
            sys.stdout.flush()
            sys.stderr.write("%s: %s\n" % (a.prog, e.args[0]))
        return EXIT_FAILED
