"""softbond scale: a ~100,000-particle bonded cylinder in uniaxial compression to the peak on 2
MPI ranks, a ~12,500-particle cylinder (the paper's specimen size) on 1 rank, memory per
particle and bond, and the parallel efficiency on 2 ranks (examples/scale/README.md).

  softbond scale [--rate R] [--out DIR] [--exe PATH] [--parts "P ..."]
  softbond scale --summary DIR

  --rate R   axial strain rate of the UCS tests [1/s] (default 8)
  --out DIR  results (default <repo>/out/scale); every finished part leaves
             DIR/<part>/result.txt and is skipped when the command is run again
             (resumable; delete DIR/<part> to redo one part)
  --exe PATH liggghts-softbond to use (default <repo>/build/liggghts-softbond)
  --parts    subset and order of: carve ucs100k-np2 ucs12k-np1 relax100k-np1
             relax12k-np2 bench5k relax100k-np2   (default: all but relax100k-np2,
             in this order; relax100k-np2 re-measures the 100k efficiency in
             about a minute without the 18-minute UCS test)
  --summary DIR  only print the summary of DIR (also of parts still running)

Prints SCALE, EFFICIENCY and MEMORY lines (post/softbond/scale_summary.py) and writes them to
DIR/summary.txt.
"""

import argparse
import datetime
import math
import os
import re
import shutil
import sys
import time
from typing import List, NamedTuple

from softbond import benchmark as bm
from softbond import engine
from softbond import repo
from softbond import scale_summary

PROG = "softbond scale"
HERE = os.path.join(repo.EXAMPLES, "scale")
DEFAULT_PARTS = "carve ucs100k-np2 ucs12k-np1 relax100k-np1 relax12k-np2 bench5k"
# cylinder diameters [m], H = 2 D: ~12,500 and ~100,000 spheres lie wholly inside
DIAMETERS = {"12k": "0.0423", "100k": "0.0828"}


class UcsPart(NamedTuple):
    np: int          # MPI ranks
    sample: str      # 12k | 100k
    maxstrain: str   # stop of the loading [-]
    nrelax: int      # bonded relaxation steps before the loading


UCS_PARTS = {
    "ucs100k-np2": UcsPart(2, "100k", "0.03", 2000),
    "ucs12k-np1": UcsPart(1, "12k", "0.03", 2000),
    # strong scaling: the 2000 relaxation steps (bonded, no walls) on the other rank count
    "relax100k-np1": UcsPart(1, "100k", "1e-5", 2000),
    "relax12k-np2": UcsPart(2, "12k", "1e-5", 2000),
    "relax100k-np2": UcsPart(2, "100k", "1e-5", 2000),
}
PARTS = ("carve", "ucs100k-np2", "ucs12k-np1", "relax100k-np1", "relax12k-np2", "bench5k",
         "relax100k-np2")


def parse_args(argv: List[str]) -> argparse.Namespace:
    """The options, checked (check_args; --summary needs only a directory)."""
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                epilog="examples/scale/README.md")
    p.add_argument("--rate", default="8", help="axial strain rate of the UCS tests [1/s] (8)")
    p.add_argument("--out", default=os.path.join(repo.REPO, "out", "scale"),
                   help="results directory (out/scale)")
    p.add_argument("--exe", default=repo.DEFAULT_EXE, help="liggghts-softbond executable")
    p.add_argument("--parts", default=DEFAULT_PARTS, help="parts in this order (%s)"
                   % DEFAULT_PARTS)
    p.add_argument("--summary", metavar="DIR", help="only print the summary of DIR")
    a = p.parse_args(argv)
    if a.summary is None:
        check_args(a)
    elif not os.path.isdir(a.summary):
        engine.fail(PROG, "--summary %s is not accepted; accepted: a directory of a scale run"
                    % a.summary)
    return a


def check_args(a: argparse.Namespace) -> None:
    """--rate, --parts and --exe; a wrong one stops with exit code 2."""
    try:
        rate = float(a.rate)
    except ValueError:
        rate = float("nan")
    if not (math.isfinite(rate) and rate > 0):
        engine.fail(PROG, "--rate %s is not accepted; accepted: a strain rate > 0 [1/s]" % a.rate)
    a.part_list = bm.words(a.parts)
    for part in a.part_list or [""]:
        if part not in PARTS:
            engine.fail(PROG, "--parts: '%s' is not accepted; accepted: %s"
                        % (part, " ".join(PARTS)))
    if not (os.path.isfile(a.exe) and os.access(a.exe, os.X_OK)):
        engine.fail(PROG, "--exe %s is not accepted; accepted: an executable file (build it: "
                    "cmake -S . -B build && make -C build liggghts-softbond)" % a.exe)
    a.exe = os.path.abspath(a.exe)


def utc_now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).strftime("%H:%M:%S")


def nonempty(path: str) -> bool:
    return os.path.isfile(path) and os.path.getsize(path) > 0


def carve(a: argparse.Namespace, pack: bm.Packing, name: str) -> None:
    """out/sample-<name>/sample.data: the cylinder cut out of the replicated packing."""
    folder = os.path.join(a.out, "sample-" + name)
    if nonempty(os.path.join(folder, "sample.data")):
        return
    os.makedirs(folder, exist_ok=True)
    diameter = DIAMETERS[name]
    tmp = os.path.join(folder, "sample.data.tmp")
    cmd = [a.exe, "-in", os.path.join(HERE, "carve.in"), "-var", "block", pack.path + ".data",
           "-var", "D", diameter, "-var", "H", "%.6g" % (2 * float(diameter)), "-var", "out", tmp,
           "-echo", "none", "-log", os.path.join(folder, "carve.log"), "-screen", "/dev/null"]
    if bm.run_logged(cmd, os.devnull) != 0:
        bm.tail_to_stderr(os.path.join(folder, "carve.log"), 20)
        sys.exit(1)
    os.replace(tmp, os.path.join(folder, "sample.data"))


def carve_both(a: argparse.Namespace, pack: bm.Packing) -> None:
    for name in ("12k", "100k"):
        carve(a, pack, name)
    for name in ("12k", "100k"):
        with open(os.path.join(a.out, "sample-" + name, "sample.data")) as f:
            atoms = next((line.strip() for line in f if line.rstrip().endswith(" atoms")), "")
        print("sample-%s: %s" % (name, atoms))


def running_elsewhere(folder: str) -> int:
    """The process ID recorded in folder/pid if that process still runs, else 0."""
    try:
        pid = int(open(os.path.join(folder, "pid")).read())
        os.kill(pid, 0)
        return pid
    except (OSError, ValueError):
        return 0


def ucs_command(a: argparse.Namespace, pack: bm.Packing, lab: str, folder: str,
                spec: UcsPart) -> List[str]:
    mpi = bm.MPIRUN + ["-np", str(spec.np)] if spec.np > 1 else []
    return mpi + [os.path.join(HERE, "vmhwm"), os.path.join(folder, "vmhwm"), a.exe,
                  "-in", os.path.join(lab, "in.ucs"), "-var", "labdir", lab,
                  "-var", "sampledir", os.path.join(a.out, "sample-" + spec.sample),
                  "-var", "outdir", os.path.join(folder, "ucs"), "-var", "rate", a.rate,
                  "-var", "D0", DIAMETERS[spec.sample], "-var", "gap", pack.gap,
                  "-var", "np", str(spec.np), "-var", "nrelax", str(spec.nrelax),
                  "-var", "maxstrain", spec.maxstrain, "-var", "vtkevery", "1000000000",
                  "-log", "none", "-screen", "/dev/null"]


def json_field(text: str, key: str) -> str:
    """The raw JSON text of a scalar field (numbers as the scene wrote them)."""
    found = re.search(r'"%s":\s*([^,}\s]+)' % re.escape(key), text)
    return found.group(1) if found else ""


def result_lines(a: argparse.Namespace, part: str, spec: UcsPart, folder: str,
                 wall_s: float, load0: str) -> List[str]:
    """result.txt of a finished UCS part (scale_summary.py reads it)."""
    log = os.path.join(folder, "ucs", "log.lammps")
    loops = scale_summary.loop_lines(log)
    done = [line.strip() for line in open(log, errors="replace") if line.startswith("LAB_DONE")]
    relax = next((w[3] for w in loops if int(w[8]) == spec.nrelax), "")
    test = open(os.path.join(folder, "ucs", "test.json")).read()
    hwm = [open(os.path.join(folder, "vmhwm.%d" % r)).read().strip() for r in range(spec.np)]
    return ["part " + part, "np %d" % spec.np, "rate_per_s " + a.rate,
            "particles " + json_field(test, "n_particles"), "bonds " + json_field(test, "n_bonds"),
            "timestep_s " + json_field(test, "timestep_s"), "wall_s %.1f" % wall_s,
            "loop_s_steps %.6g %d" % (sum(float(w[3]) for w in loops),
                                      sum(int(w[8]) for w in loops)),
            "relax_loop_s " + relax, "vmhwm_kb " + "".join(v + " " for v in hwm),
            "exe_sha256 " + bm.sha256_prefix(a.exe), "load_start " + load0,
            "load_end " + bm.loadavg(), "done " + (done[-1] if done else "")]


def run_ucs(a: argparse.Namespace, pack: bm.Packing, lab: str, part: str) -> None:
    """examples/lab/in.ucs of one part: wall time, VmHWM per rank, loop time, LAB_DONE."""
    spec, folder = UCS_PARTS[part], os.path.join(a.out, part)
    if nonempty(os.path.join(folder, "result.txt")):
        print("== %s: done before, skipped" % part)
        return
    pid = running_elsewhere(folder)
    if pid:
        print("== %s: running in process %d, skipped" % (part, pid))
        return
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    with open(os.path.join(folder, "pid"), "w") as f:
        f.write("%d\n" % os.getpid())
    carve(a, pack, spec.sample)  # a part run on its own (--parts) carves its sample first
    load0 = bm.loadavg()
    print("== %s: %d rank(s), sample-%s, rate %s /s, maxstrain %s, nrelax %d (%s UTC, load %s)"
          % (part, spec.np, spec.sample, a.rate, spec.maxstrain, spec.nrelax, utc_now(), load0),
          flush=True)
    t0 = time.time()
    if bm.run_logged(ucs_command(a, pack, lab, folder, spec),
                     os.path.join(folder, "stderr.txt")) != 0:
        engine.fail(PROG, "%s failed, see %s/stderr.txt and %s/ucs/log.lammps"
                    % (part, folder, folder))
    lines = result_lines(a, part, spec, folder, time.time() - t0, load0)
    with open(os.path.join(folder, "result.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(folder, "result.tmp"), os.path.join(folder, "result.txt"))
    print("\n".join(lines), flush=True)


def bench5k(a: argparse.Namespace) -> None:
    """softbond benchmark --configs softbond-full --np "1 2": the 5k packing's efficiency."""
    folder = os.path.join(a.out, "bench5k")
    if nonempty(os.path.join(folder, "result.txt")):
        print("== bench5k: done before, skipped")
        return
    os.makedirs(folder, exist_ok=True)
    print('== bench5k: softbond benchmark --configs softbond-full --np "1 2" --exe ' + a.exe,
          flush=True)
    log = os.path.join(folder, "bench.txt")
    cmd = repo.toolkit("benchmark", "--configs", "softbond-full", "--np", "1 2", "--exe", a.exe)
    if bm.run_logged(cmd, log) != 0:
        bm.tail_to_stderr(log, 20)
        sys.exit(1)
    lines = [line for line in open(log) if line.startswith(("BENCH ", "MEDIAN "))]
    with open(os.path.join(folder, "result.tmp"), "w") as f:
        f.writelines(lines)
    os.replace(os.path.join(folder, "result.tmp"), os.path.join(folder, "result.txt"))
    sys.stdout.writelines(lines)


def summarize(out: str, write: bool) -> int:
    lines = scale_summary.summary_lines(out)
    print("\n".join(lines), flush=True)
    if write:
        with open(os.path.join(out, "summary.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
    return 0


def main(argv: List[str]) -> int:
    """softbond scale: the frozen lab scenes, the packing, the parts in order, the summary."""
    a = parse_args(argv)
    if a.summary is not None:
        return summarize(a.summary, write=False)
    a.out = os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    # LIGGGHTS reads its input while it runs: a frozen, content-named copy of examples/lab
    lab = engine.lab_snapshot(a.out)
    pack = bm.packing(a.exe, os.path.join(repo.REPO, "build", "benchmark-cache"))
    print("block %s.data (%s); bond gap factor %s" % (pack.path, pack.genesis, pack.gap),
          flush=True)
    for part in a.part_list:
        if part == "carve":
            carve_both(a, pack)
        elif part == "bench5k":
            bench5k(a)
        else:
            run_ucs(a, pack, lab, part)
    return summarize(a.out, write=True)
