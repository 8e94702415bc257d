"""softbond benchmark: cost per bond-step of the softbond model against stock LIGGGHTS and YADE.

  softbond benchmark [--repeats N] [--steps S] [--warm W] [--np "1 2"] [--configs "name ..."]
      [--regen] [--exe PATH] [--peers] [--instructions S] [--against EXE_B]
      [--out DIR] [--cache DIR] [--cells N]

Builds (or reuses) build/liggghts-softbond, copies it into the output directory (a rebuild
during the benchmark does not change the timed binary), builds once and caches a force-free
bonded-packing start (examples/benchmark/genesis.in -> build/benchmark-cache), then times every
configuration on every rank count N times with LIGGGHTS's own "Loop time" of the timed run
(after a warm-up) and prints, with the minimum loop time over the repeats,
  BENCH name=<config> np=<n> particles=<P> bonds=<B> steps=<S> loop_s=<t>
        ns_per_particle_step=<x> ns_per_bond_step=<y> pair_pct=<p>
  RATIO-STOCK name=<config> np=<n> particle_step_over_stock=<r>   (against stock-hooke)
  BYTES-PER-BOND <b>
and MEDIAN lines with the medians.  For stock-hooke, bonds= is the number of neighbour-list
entries (LIGGGHTS "Total # of neighbors").  Logs, runs.txt, summary.txt, table.md and
machine.txt: build/benchmark/<date-time>/ (--out DIR).
--peers also runs YADE JCFpm on the same packing, bonds, time step and loading (installs the
Debian package yade if missing): its BENCH line and RATIO lines (YADE / ours per bond-step).
--instructions S counts instructions per bond-step of every configuration over S steps on 1
rank with callgrind (INSTR lines, instructions.txt).
--against EXE_B times the build (or --exe) against EXE_B: both at the same time, one per core,
then with the cores swapped, N times per configuration (np 1), and prints
  AB name=<config> rounds=<N> a_ns_per_bond_step=<mean> b_ns_per_bond_step=<mean>
     b_over_a=<ratio> b_faster=<pairs>/<2N>
--cells N makes the packing of 4 N^3 spheres instead of 4 x 11^3 (cached separately): a
small packing for a quick correctness run, not for timing (examples/benchmark/README.md).
"""

import argparse
import datetime
import glob
import hashlib
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from typing import Dict, List, NamedTuple, Optional, Tuple

from softbond import engine
from softbond import interrupts
from softbond import repo

PROG = "softbond benchmark"
HERE = os.path.join(repo.EXAMPLES, "benchmark")
BUILD = os.path.join(repo.REPO, "build")
STOCK = "/usr/bin/liggghts"
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
GENESIS_CELLS = 11  # FCC cells per side of genesis.in
_SOFT = ["-var", "moments", "on", "-var", "shear", "on", "-var", "soft", "on",
         "-var", "sdfrac", "0.1"]


def _soft(**changes: str) -> List[str]:
    args = list(_SOFT)
    for key, value in changes.items():
        args[args.index(key) + 1] = value
    return args


# LIGGGHTS arguments of each configuration (bench.in variables)
CONFIGS: Dict[str, List[str]] = {
    "stock-hooke": ["-var", "model", "hooke"],
    "softbond-full": _soft(),
    "softbond-no-moments": _soft(moments="off"),
    "softbond-no-shear": _soft(shear="off"),
    "softbond-no-softening": _soft(soft="off"),
    "softbond-no-scatter": _soft(sdfrac="0"),
    "softbond-minimal": _soft(moments="off", shear="off", soft="off", sdfrac="0"),
    "softbond-project": _soft() + ["-var", "rotation", "project"],
}
DEFAULT_CONFIGS = " ".join(name for name in CONFIGS if name != "softbond-project")


class Packing(NamedTuple):
    path: str      # without suffix: PATH.data, PATH.genesis, PATH.log
    genesis: str   # the "GENESIS jammed:" line
    gap: str       # bond gap factor g = 3 (dilation - 1), at least 1e-3, as passed to bench.in


# ---------------------------------------------------------------------------------------
# arguments
# ---------------------------------------------------------------------------------------

def parse_args(argv: List[str]) -> argparse.Namespace:
    """The options, checked (check_args)."""
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                epilog="examples/benchmark/README.md")
    p.add_argument("--repeats", default="3", help="repeats of every run (3)")
    p.add_argument("--steps", default="2000", help="timed steps (2000)")
    p.add_argument("--warm", default="200", help="warm-up steps before the timed run (200)")
    p.add_argument("--np", default="1 2", help='MPI rank counts ("1 2")')
    p.add_argument("--configs", default=DEFAULT_CONFIGS,
                   help="configurations (%s; also softbond-project)" % DEFAULT_CONFIGS)
    p.add_argument("--regen", action="store_true", help="make the cached packing again")
    p.add_argument("--exe", help="time this liggghts-softbond instead of building one")
    p.add_argument("--peers", action="store_true", help="also YADE JCFpm on the same packing")
    p.add_argument("--instructions", default="0",
                   help="also callgrind instructions per bond-step over S steps (0: no)")
    p.add_argument("--against", help="paired timing of the build (or --exe) against EXE_B")
    p.add_argument("--out", help="results directory (build/benchmark/<date-time>)")
    p.add_argument("--cache", default=os.path.join(BUILD, "benchmark-cache"),
                   help="packing cache (build/benchmark-cache)")
    p.add_argument("--cells", default=str(GENESIS_CELLS),
                   help="FCC cells per side of the packing, 4 N^3 spheres (11)")
    a = p.parse_args(argv)
    check_args(a)
    return a


def fail(msg: str) -> None:
    engine.fail(PROG, msg)


def integer(option: str, text: str, low: int, high: Optional[int] = None, why: str = "") -> int:
    """text as an integer in [low, high]; else an error naming option, value and range."""
    accepted = ("an integer >= %d" % low if high is None
                else "an integer in [%d, %d]" % (low, high)) + why
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value < low or (high is not None and value > high):
        fail("%s %s is not accepted; accepted: %s" % (option, text, accepted))
    return value


def words(text: str) -> List[str]:
    return text.replace(",", " ").split()


def executable(option: str, path: str) -> str:
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        fail("%s %s is not accepted; accepted: an executable file" % (option, path))
    return os.path.abspath(path)


def check_args(a: argparse.Namespace) -> None:
    """Converts and checks every option; a wrong one stops with exit code 2 (fail)."""
    a.repeats = integer("--repeats", a.repeats, 1)
    a.steps = integer("--steps", a.steps, 1)
    a.warm = integer("--warm", a.warm, 0)
    a.instructions = integer("--instructions", a.instructions, 0)
    a.cells = integer("--cells", a.cells, 3, 16, " (FCC cells per side)")
    cores = os.cpu_count() or 1
    a.nps = [integer("--np", n, 1, cores, " (MPI ranks, at most this machine's cores)")
             for n in words(a.np)]
    a.config_list = words(a.configs)
    if not a.nps or not a.config_list:
        fail("%s '%s' is not accepted; accepted: a list of one or more entries"
             % (("--np", a.np) if not a.nps else ("--configs", a.configs)))
    for name in a.config_list:
        if name not in CONFIGS:
            fail("--configs: %s is not accepted; accepted: %s" % (name, " ".join(CONFIGS)))
    if a.exe is not None:
        a.exe = executable("--exe", a.exe)
    if a.instructions and shutil.which("valgrind") is None:
        fail("--instructions %d needs valgrind (Debian package valgrind), not found"
             % a.instructions)
    if a.against is not None:
        check_against(a, cores)


def check_against(a: argparse.Namespace, cores: int) -> None:
    if a.peers or a.instructions:
        fail("--against times two builds only; run --peers / --instructions separately")
    a.against = executable("--against", a.against)
    if shutil.which("taskset") is None:
        fail("--against needs taskset (util-linux), not found")
    if cores < 2:
        fail("--against needs 2 cores; this machine has %d" % cores)


# ---------------------------------------------------------------------------------------
# child processes, machine, build, packing
# ---------------------------------------------------------------------------------------

def run_logged(cmd: List[str], screen: str, cwd: Optional[str] = None,
               append: bool = False) -> int:
    """Runs cmd with its output in screen (through softbond.interrupts); its exit code."""
    with open(screen, "a" if append else "w") as f:
        proc = interrupts.start(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=cwd)
        try:
            return proc.wait()
        finally:
            interrupts.done(proc)


def tail_to_stderr(path: str, lines: int) -> None:
    try:
        with open(path, errors="replace") as f:
            sys.stderr.writelines(f.readlines()[-lines:])
    except OSError:
        pass


def loadavg(fields: int = 3) -> str:
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:fields])


def sha256_prefix(path: str, n: int = 16) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()[:n]


def git(*args: str) -> str:
    proc = subprocess.run(["git", "-C", repo.REPO] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, universal_newlines=True)
    return proc.stdout if proc.returncode == 0 else ""


def cpu_model() -> str:
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def machine_lines(a: argparse.Namespace, note: str, sb_exe: str, stock: str) -> List[str]:
    dirty = [line.split()[1] for line in git("status", "--short").splitlines()
             if line.strip() and not line.startswith("??")]
    return ["date " + datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "host " + socket.gethostname(), "nproc %d" % (os.cpu_count() or 1),
            "cpu " + cpu_model(), "loadavg_start " + loadavg(),
            "git " + (git("rev-parse", "--short", "HEAD").strip() or "none"),
            "git_dirty " + "".join(name + " " for name in dirty),
            "softbond_binary " + note, "softbond_binary_sha256 " + sha256_prefix(sb_exe),
            "stock_binary " + stock,
            "repeats %d steps %d warm %d np %s" % (a.repeats, a.steps, a.warm,
                                                   " ".join(map(str, a.nps)))]


def build_executable(out: str) -> Tuple[str, str]:
    """(executable, note for machine.txt): build/liggghts-softbond, built from the work tree;
    if the build fails, an existing one with a warning."""
    print("== build", flush=True)
    exe = os.path.join(BUILD, "liggghts-softbond")
    log = os.path.join(out, "build.txt")
    ok = (run_logged(["cmake", "-S", repo.REPO, "-B", BUILD], log) == 0
          and run_logged(["make", "-C", BUILD, "liggghts-softbond"], log, append=True) == 0)
    if ok:
        return exe, "built from the work tree"
    if not os.access(exe, os.X_OK):
        tail_to_stderr(log, 40)
        sys.exit(1)
    sys.stderr.write("WARNING: build failed (see %s); reusing the existing %s\n" % (log, exe))
    return exe, "BUILD FAILED, reused existing build/liggghts-softbond"


def packing_path(cache: str, cells: int = GENESIS_CELLS) -> str:
    """cache/packing-<hash of genesis.in>[-cells<N>]: rebuilt when genesis.in changes."""
    with open(os.path.join(HERE, "genesis.in"), "rb") as f:
        key = hashlib.sha256(f.read()).hexdigest()[:16]
    suffix = "" if cells == GENESIS_CELLS else "-cells%d" % cells
    return os.path.join(cache, "packing-" + key + suffix)


def gap_factor(genesis: str) -> str:
    """g = 3 (dilation - 1), at least 1e-3: 1.5 x the dilation that removed the largest
    overlap, so that every contact of the jammed packing becomes a bond (genesis.in, step 5)."""
    dilation = float(re.search(r" dilation (\S+)", genesis).group(1))
    return "%.4f" % max(3.0 * (dilation - 1.0), 1e-3)


def packing(exe: str, cache: str, cells: int = GENESIS_CELLS, regen: bool = False) -> Packing:
    """The cached force-free packing of genesis.in, made with exe when missing or regen."""
    path = packing_path(cache, cells)
    os.makedirs(cache, exist_ok=True)
    if regen or not all(os.path.getsize(path + s) if os.path.exists(path + s) else 0
                        for s in (".data", ".genesis")):
        print("== genesis (once; cached as %s.data)" % path, flush=True)
        t0 = time.time()
        cells_args = [] if cells == GENESIS_CELLS else sum(
            (["-var", axis, str(cells)] for axis in ("nx", "ny", "nz")), [])
        cmd = [exe, "-in", os.path.join(HERE, "genesis.in"), "-var", "out", path] + cells_args \
            + ["-echo", "none", "-log", path + ".log"]
        if run_logged(cmd, path + ".screen", cwd=cache) != 0:
            tail_to_stderr(path + ".screen", 30)
            sys.exit(1)
        jammed = [line for line in open(path + ".log", errors="replace")
                  if line.startswith("GENESIS jammed:")]
        with open(path + ".genesis", "w") as f:
            f.write(jammed[-1] if jammed else "")
        print("genesis %d s" % (time.time() - t0))
    with open(path + ".genesis") as f:
        genesis = f.read().strip()
    return Packing(path, genesis, gap_factor(genesis))


# ---------------------------------------------------------------------------------------
# one measurement
# ---------------------------------------------------------------------------------------

def bench_command(exe: str, pack: Packing, steps: int, warm: int, config: str) -> List[str]:
    return [exe, "-in", os.path.join(HERE, "bench.in"), "-var", "here", HERE,
            "-var", "data", pack.path + ".data", "-var", "gap", pack.gap,
            "-var", "steps", str(steps), "-var", "warm", str(warm)] + CONFIGS[config]


def timed_run(log: str) -> Dict[str, str]:
    """The BENCH-* values and the timed run's figures (the run after BENCH-TIMED) of a log."""
    found = {"intact": "-", "softened": "-"}
    timed = False
    for line in open(log, errors="replace"):
        w = line.split()
        if not w:
            continue
        marks = {"BENCH-BONDS": "bonds", "BENCH-INTACT": "intact", "BENCH-SOFTENED": "softened"}
        if w[0] in marks and len(w) > 1:
            found[marks[w[0]]] = w[1]
        timed = {"BENCH-TIMED": True, "BENCH-END": False}.get(w[0], timed)
        if timed and line.startswith("Loop time of"):
            found.update(loop=w[3], steps=w[w.index("steps") - 1], atoms=w[w.index("with") + 1])
        elif timed and line.startswith("Pair  time"):
            found["pair"] = w[-1].strip("()")
        elif timed and line.startswith("Total # of neighbors"):
            found["neighbours"] = w[-1]
        elif timed and line.startswith("Neighbor list builds"):
            found["builds"] = w[-1]
    return found


def cpu_window(path: str) -> float:
    """CPU seconds of rank 0 between the start and end lines that cputime wrote."""
    marks = {}
    for line in open(path):
        w = line.split()
        if len(w) == 2:
            marks[w[0]] = float(w[1])
    return marks["end"] - marks["start"]


def run_one(a: argparse.Namespace, exes: Dict[str, str], pack: Packing, out: str,
            config: str, np: int, rep: int) -> str:
    """One timed run; its runs.txt row."""
    log = os.path.join(out, "logs", "%s-np%d-r%d.log" % (config, np, rep))
    exe = exes["stock" if config == "stock-hooke" else "softbond"]
    mpi = MPIRUN + ["-np", str(np)] if np > 1 else []
    if os.path.exists(log + ".cpu"):
        os.remove(log + ".cpu")
    cmd = mpi + bench_command(exe, pack, a.steps, a.warm, config) + [
        "-var", "cpu", "1", "-var", "cpufile", log + ".cpu", "-echo", "none", "-log", log]
    if run_logged(cmd, log + ".screen") != 0:
        sys.stderr.write("%s: %s np=%d failed, see %s.screen\n" % (PROG, config, np, log))
        tail_to_stderr(log + ".screen", 20)
        sys.exit(1)
    r = timed_run(log)
    return "%s %d %d %s %s %s %.6g %s %s %s %s %s %.2f %s" % (
        config, np, rep, r.get("atoms", 0), r.get("bonds", 0), r.get("steps", 0),
        float(r.get("loop", 0)), r.get("pair", ""), r.get("neighbours", ""),
        r.get("builds", ""), r["intact"], loadavg(1), cpu_window(log + ".cpu"), r["softened"])


RUNS_HEADER = ("# config np rep particles bonds steps loop_s pair_pct neighbours neigh_builds "
               "intact_after loadavg1 cpu_s_rank0 softened_after")


# ---------------------------------------------------------------------------------------
# summary: min and median over the repeats
# ---------------------------------------------------------------------------------------

def fields(line: str) -> Dict[str, str]:
    """The key=value words of a result line."""
    return dict(w.split("=", 1) for w in line.split()[1:] if "=" in w)


def per_step_ns(seconds: float, steps: float, count: float) -> float:
    return 1e9 * seconds / (steps * count) if steps * count > 0 else float("nan")


def summary_lines(rows: List[List[str]]) -> List[str]:
    """BENCH (the fastest repeat) and MEDIAN lines of the runs.txt rows of one config and np."""
    rows = sorted(rows, key=lambda r: float(r[6]))
    n, m = len(rows), (len(rows) + 1) // 2 - 1
    name, np = rows[0][0], int(rows[0][1])
    bonds = [float(r[8] if name == "stock-hooke" else r[4]) for r in rows]
    steps, loop = [float(r[5]) for r in rows], [float(r[6]) for r in rows]
    particles = [float(r[3]) for r in rows]
    cpu = sorted(float(r[12]) for r in rows)
    broke = any(r[10] != "-" and float(r[10]) != float(r[4]) for r in rows)
    best = ("BENCH name=%s np=%d particles=%d bonds=%d steps=%d loop_s=%.4g "
            "ns_per_particle_step=%.1f ns_per_bond_step=%.1f pair_pct=%.1f"
            % (name, np, particles[0], bonds[0], steps[0], loop[0],
               per_step_ns(loop[0], steps[0], particles[0]),
               per_step_ns(loop[0], steps[0], bonds[0]), float(rows[0][7] or "nan")))
    median = ("MEDIAN name=%s np=%d loop_s=%.4g ns_per_particle_step=%.1f ns_per_bond_step=%.1f "
              "pair_pct=%.1f repeats=%d neighbours=%d intact_after=%s softened_after=%s broke=%s "
              "cpu_s_min=%.2f cpu_s_median=%.2f cpu_ns_per_bond_step_min=%.1f "
              "cpu_ns_per_bond_step_median=%.1f loadavg=%s"
              % (name, np, loop[m], per_step_ns(loop[m], steps[m], particles[m]),
                 per_step_ns(loop[m], steps[m], bonds[m]), float(rows[m][7] or "nan"), n,
                 int(rows[m][8] or 0), rows[m][10], rows[m][13], "yes" if broke else "no",
                 cpu[0], cpu[m], per_step_ns(cpu[0], steps[0], bonds[0]),
                 per_step_ns(cpu[m], steps[0], bonds[0]), ",".join(r[11] for r in rows)))
    return [best, median]


def ratio_stock_lines(summary: List[str]) -> List[str]:
    """Per particle-step against stock-hooke of the same rank count (same run)."""
    bench = [fields(line) for line in summary if line.startswith("BENCH ")]
    stock = {f["np"]: float(f["ns_per_particle_step"]) for f in bench
             if f["name"] == "stock-hooke"}
    return ["RATIO-STOCK name=%s np=%s particle_step_over_stock=%.2f "
            "(target for softbond-full: <= 2.5)"
            % (f["name"], f["np"], float(f["ns_per_particle_step"]) / stock[f["np"]])
            for f in bench if f["name"] != "stock-hooke" and stock.get(f["np"], 0) > 0]


def bytes_per_bond_lines(out: str) -> List[str]:
    for log in sorted(glob.glob(os.path.join(out, "logs", "*.log"))):
        for line in open(log, errors="replace"):
            if line.startswith("BENCH-BYTES-PER-BOND"):
                return ["BYTES-PER-BOND %s (bond store: history columns, IDs, partner indices, "
                        "owner index)" % line.split()[1]]
    return []


TABLE_HEAD = ("| configuration | np | particles | bonds (stock: neighbour-list entries) | "
              "neighbour-list entries | loop s (min / median) | ns per particle-step (min / "
              "median) | ns per bond-step (min / median) | Pair % | CPU ns per bond-step, rank 0 "
              "(min / median) | load average | bond broke |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n")


def table_md(summary: List[str]) -> str:
    """The markdown table of RESULTS.md from the BENCH and MEDIAN lines."""
    medians = {(f["name"], f["np"]): f for f in
               (fields(line) for line in summary if line.startswith("MEDIAN "))}
    rows = []
    for b in (fields(line) for line in summary if line.startswith("BENCH ")):
        m = medians.get((b["name"], b["np"]), {})
        broke = "-" if b["name"] == "stock-hooke" else m.get("broke", "")
        rows.append("| %s | %s | %s | %s | %s | %s / %s | %s / %s | %s / %s | %s | %s / %s | %s | "
                    "%s |\n" % (b["name"], b["np"], b["particles"], b["bonds"],
                                m.get("neighbours", ""), b["loop_s"], m.get("loop_s", ""),
                                b["ns_per_particle_step"], m.get("ns_per_particle_step", ""),
                                b["ns_per_bond_step"], m.get("ns_per_bond_step", ""),
                                b["pair_pct"], m.get("cpu_ns_per_bond_step_min", ""),
                                m.get("cpu_ns_per_bond_step_median", ""), m.get("loadavg", ""),
                                broke))
    return TABLE_HEAD + "".join(rows)


def measure(a: argparse.Namespace, exes: Dict[str, str], pack: Packing, out: str) -> List[str]:
    """Every configuration on every rank count, --repeats times: runs.txt; the summary lines."""
    runs = os.path.join(out, "runs.txt")
    with open(runs, "w") as f:
        f.write(RUNS_HEADER + "\n")
    print("== timing (%d x [%s] x np [%s], %d + %d steps each)"
          % (a.repeats, " ".join(a.config_list), " ".join(map(str, a.nps)), a.warm, a.steps),
          flush=True)
    rows: Dict[Tuple[str, int], List[List[str]]] = {}
    for rep in range(1, a.repeats + 1):
        for np in a.nps:
            for config in a.config_list:
                line = run_one(a, exes, pack, out, config, np, rep)
                with open(runs, "a") as f:
                    f.write(line + "\n")
                print("RUN " + line, flush=True)
                rows.setdefault((config, np), []).append(line.split())
    summary = []
    for np in a.nps:
        for config in a.config_list:
            summary += summary_lines(rows[(config, np)])
    return summary + ratio_stock_lines(summary) + bytes_per_bond_lines(out)


# ---------------------------------------------------------------------------------------
# paired A/B timing (--against)
# ---------------------------------------------------------------------------------------

def ab_ns_per_bond_step(log: str) -> float:
    r = timed_run(log)
    return float("%.2f" % per_step_ns(float(r["loop"]), float(r["steps"]), float(r["bonds"])))


def ab_pair(a: argparse.Namespace, pack: Packing, out: str, config: str, rnd: int,
            cores: Tuple[int, int]) -> Tuple[float, float]:
    """A on cores[0] and B on cores[1] at the same time; their ns per bond-step."""
    procs, logs = [], []
    for side, exe, core in (("a", a.sb_exe, cores[0]), ("b", a.against, cores[1])):
        log = os.path.join(out, "logs", "ab-%s-%s-r%d-c%d.log" % (config, side, rnd, core))
        cmd = ["taskset", "-c", str(core)] + bench_command(exe, pack, a.steps, a.warm, config) \
            + ["-var", "check", "0", "-echo", "none", "-log", log]
        screen = open(log + ".screen", "w")
        procs.append((interrupts.start(cmd, stdout=screen, stderr=subprocess.STDOUT), screen))
        logs.append(log)
    codes = []
    for proc, screen in procs:
        codes.append(proc.wait())
        interrupts.done(proc)
        screen.close()
    for code, log, exe in zip(codes, logs, (a.sb_exe, a.against)):
        if code != 0:
            fail("%s %s failed, see %s.screen" % (exe, config, log))
    return ab_ns_per_bond_step(logs[0]), ab_ns_per_bond_step(logs[1])


def ab_config(a: argparse.Namespace, pack: Packing, out: str, config: str) -> str:
    """--repeats rounds of both core orders; the AB line."""
    pairs = []
    for rnd in range(1, a.repeats + 1):
        for cores in ((0, 1), (1, 0)):
            ns_a, ns_b = ab_pair(a, pack, out, config, rnd, cores)
            line = ("AB-RUN name=%s round=%d a_core=%d a_ns=%.2f b_core=%d b_ns=%.2f"
                    % (config, rnd, cores[0], ns_a, cores[1], ns_b))
            with open(os.path.join(out, "ab.txt"), "a") as f:
                f.write(line + "\n")
            sys.stderr.write(line + "\n")
            pairs.append((ns_a, ns_b))
    sum_a, sum_b = sum(p[0] for p in pairs), sum(p[1] for p in pairs)
    faster = sum(1 for ns_a, ns_b in pairs if ns_b < ns_a)
    return ("AB name=%s rounds=%d a_ns_per_bond_step=%.1f b_ns_per_bond_step=%.1f b_over_a=%.3f "
            "b_faster=%d/%d" % (config, a.repeats, sum_a / len(pairs), sum_b / len(pairs),
                                sum_b / sum_a, faster, len(pairs)))


def paired_timing(a: argparse.Namespace, pack: Packing, out: str, exe: str) -> None:
    print("== paired timing: A = %s, B = %s (%d rounds x 2 core orders, %d + %d steps, np 1, "
          "loadavg %s)" % (exe, a.against, a.repeats, a.warm, a.steps, loadavg()), flush=True)
    b_copy = os.path.join(out, "liggghts-softbond-b")
    shutil.copy2(a.against, b_copy)
    a.against = b_copy
    with open(os.path.join(out, "ab-summary.txt"), "w") as f:
        for config in a.config_list:
            if config != "stock-hooke":
                line = ab_config(a, pack, out, config)
                print(line, flush=True)
                f.write(line + "\n")


# ---------------------------------------------------------------------------------------
# the command
# ---------------------------------------------------------------------------------------

def prepare(a: argparse.Namespace) -> Tuple[str, str]:
    """The output directory and the executable to time; writes and prints machine.txt."""
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    out = os.path.abspath(a.out or os.path.join(BUILD, "benchmark", stamp))
    os.makedirs(os.path.join(out, "logs"), exist_ok=True)
    if a.exe:
        exe, note = a.exe, "given with --exe " + a.exe
    else:
        exe, note = build_executable(out)
    a.sb_exe = os.path.join(out, "liggghts-softbond")
    shutil.copy2(exe, a.sb_exe)  # private copy: a rebuild must not change the timed binary
    a.stock = STOCK if os.access(STOCK, os.X_OK) else a.sb_exe
    lines = machine_lines(a, note, a.sb_exe, a.stock)
    with open(os.path.join(out, "machine.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines), flush=True)
    return out, exe


def append_line(path: str, line: str) -> None:
    with open(path, "a") as f:
        f.write(line + "\n")


def main(argv: List[str]) -> int:
    """softbond benchmark: machine.txt, the packing, then the paired timing (--against) or
    the timing, summary and table, the peers and the instruction counts."""
    a = parse_args(argv)
    t_start = time.time()
    out, exe = prepare(a)
    pack = packing(a.sb_exe, os.path.abspath(a.cache), a.cells, a.regen)
    print(pack.genesis)
    print("bond gap factor " + pack.gap, flush=True)
    if a.against:
        paired_timing(a, pack, out, exe)
        print("== %d s; logs and ab.txt, ab-summary.txt in %s" % (time.time() - t_start, out))
        return 0
    exes = {"softbond": a.sb_exe, "stock": a.stock}
    summary = measure(a, exes, pack, out)
    machine = os.path.join(out, "machine.txt")
    append_line(machine, "loadavg_end " + loadavg())
    summary_path = os.path.join(out, "summary.txt")
    with open(summary_path, "w") as f:
        f.write("".join(line + "\n" for line in summary))
    print("== results (min over %d repeats; MEDIAN lines: medians)" % a.repeats)
    print("\n".join(summary), flush=True)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table_md(summary))
    from softbond import benchmark_peers  # it builds on this module
    if a.peers:
        print("== peers: YADE JCFpm (%d x, %d + %d steps, loadavg %s)"
              % (a.repeats, a.warm, a.steps, loadavg()), flush=True)
        benchmark_peers.run_yade(out, pack, a.steps, a.warm, a.repeats, a.sb_exe, summary_path)
        append_line(machine, "loadavg_end_peers " + loadavg())
    if a.instructions:
        print("== instructions per bond-step (callgrind, %d steps, np 1)" % a.instructions)
        lines = [benchmark_peers.instructions(a.stock if c == "stock-hooke" else a.sb_exe, pack,
                                              a.instructions, os.path.join(out, "logs"), c)
                 for c in a.config_list]
        with open(os.path.join(out, "instructions.txt"), "w") as f:
            f.write("".join(line + "\n" for line in lines))
    print("== %d s; logs, runs.txt, summary.txt, table.md, machine.txt in %s"
          % (time.time() - t_start, out))
    return 0
