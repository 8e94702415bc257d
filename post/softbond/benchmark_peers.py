"""The parts of `softbond benchmark` beyond the LIGGGHTS timing: YADE JCFpm on the same
sample (--peers) and instructions per bond-step counted by callgrind (--instructions).

YADE (examples/benchmark/peers/yade_jcfpm.py, run single-threaded WARM + STEPS steps,
--repeats times) gets the BENCH and MEDIAN lines of the LIGGGHTS rows, appended to
summary.txt, and every np = 1 row of the summary the line
  RATIO name=<config> np=1 yade_over_ours=<x> ours_over_yade=<y> cpu_yade_over_ours=<z>
Callgrind counts inside LAMMPS_NS::Verlet::run only (the time steps; set-up, bond installation
and the no-break check are not counted), so the count does not depend on the machine's load:
  INSTR name=<config> bonds=<B> neighbours=<N> steps=<S> instructions=<I>
        instructions_per_bond_step=<I/(S B)>
"""

import os
import re
import shutil
import subprocess
import sys
import time
from typing import Dict, List

from softbond import benchmark as bm

PEERS = os.path.join(bm.HERE, "peers")


def install_yade(peers_dir: str) -> None:
    """apt-get install -y yade when the yade command is missing."""
    if shutil.which("yade"):
        return
    print("== peers: installing YADE (apt-get install -y yade; about 4 min, 107 packages)",
          flush=True)
    t0 = time.time()
    log = os.path.join(peers_dir, "apt.txt")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    with open(log, "w") as f:
        proc = bm.interrupts.start(["apt-get", "install", "-y", "yade"], stdout=f,
                                   stderr=subprocess.STDOUT, env=env)
        code = proc.wait()
        bm.interrupts.done(proc)
    if code != 0:
        bm.tail_to_stderr(log, 20)
        bm.fail("--peers: apt-get install yade failed (see %s)" % log)
    print("yade installed in %d s" % (time.time() - t0))


def yade_version() -> str:
    proc = subprocess.run(["yade", "--version"], stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, universal_newlines=True)
    return next((line for line in proc.stdout.splitlines() if "Yade version" in line), "")


def export_bonds(out: str, pack: "bm.Packing", exe: str) -> str:
    """The bonds fix softbond/install makes on the packing (peers/export_bonds.in)."""
    bonds = os.path.join(out, "bonds.txt")
    cmd = [exe, "-in", os.path.join(PEERS, "export_bonds.in"), "-var", "here", bm.HERE,
           "-var", "data", pack.path + ".data", "-var", "gap", pack.gap, "-var", "out", bonds,
           "-echo", "none", "-log", os.path.join(out, "export.log")]
    if bm.run_logged(cmd, os.path.join(out, "export.screen")) != 0:
        bm.tail_to_stderr(os.path.join(out, "export.screen"), 20)
        bm.fail("--peers: the bond export failed (see %s/export.screen)" % out)
    return bonds


def yade_run(out: str, pack: "bm.Packing", bonds: str, steps: int, warm: int, rep: int) -> str:
    """One YADE run; its runs.txt line (YADE-MATCH, YADE-RUN and the load average)."""
    log = os.path.join(out, "yade-r%d.log" % rep)
    cmd = ["yade", "-n", "-x", "-j1", os.path.join(PEERS, "yade_jcfpm.py"),
           "data=" + pack.path + ".data", "bonds=" + bonds, "gap=" + pack.gap,
           "steps=%d" % steps, "warm=%d" % warm]
    code = bm.run_logged(cmd, log, cwd=out)
    lines = open(log, errors="replace").read().splitlines()
    found = {key: next((line for line in lines if line.startswith(key + " ")), None)
             for key in ("YADE-MATCH", "YADE-RUN")}
    if code != 0 or found["YADE-RUN"] is None:
        bm.tail_to_stderr(log, 20)
        bm.fail("--peers: YADE run %d failed, see %s" % (rep, log))
    return "%s %s loadavg=%s" % (found["YADE-MATCH"] or "", found["YADE-RUN"], bm.loadavg(1))


def yade_summary(runs: List[Dict[str, str]]) -> List[str]:
    """BENCH and MEDIAN lines of the YADE runs, as the LIGGGHTS rows."""
    runs = sorted(runs, key=lambda f: float(f["loop_s"]))
    n, m = len(runs), (len(runs) + 1) // 2 - 1
    steps, particles, bonds = (float(runs[0][k]) for k in ("steps", "particles", "bonds"))
    cpu = sorted(float(f["cpu_s"]) for f in runs)
    loop = [float(f["loop_s"]) for f in runs]
    broke = any(f["intact_after"] != f["bonds"] for f in runs)
    ns = bm.per_step_ns
    return [("BENCH name=yade-jcfpm np=1 particles=%d bonds=%d steps=%d loop_s=%.4g "
             "ns_per_particle_step=%.1f ns_per_bond_step=%.1f pair_pct=%.1f"
             % (particles, bonds, steps, loop[0], ns(loop[0], steps, particles),
                ns(loop[0], steps, bonds), float(runs[0]["pair_pct"]))),
            ("MEDIAN name=yade-jcfpm np=1 loop_s=%.4g ns_per_particle_step=%.1f "
             "ns_per_bond_step=%.1f pair_pct=%.1f repeats=%d intact_after=%s broke=%s "
             "cpu_s_min=%.2f cpu_s_median=%.2f cpu_ns_per_bond_step_min=%.1f "
             "cpu_ns_per_bond_step_median=%.1f loadavg=%s bonds_ours=%d bonds_common=%d"
             % (loop[m], ns(loop[m], steps, particles), ns(loop[m], steps, bonds),
                float(runs[m]["pair_pct"]), n, runs[m]["intact_after"],
                "yes" if broke else "no", cpu[0], cpu[m], ns(cpu[0], steps, bonds),
                ns(cpu[m], steps, bonds), ",".join(f["loadavg"] for f in runs),
                int(runs[0].get("ours", 0)), int(runs[0].get("common", 0))))]


def ratio_lines(summary: List[str]) -> List[str]:
    """Every np = 1 softbond row of the summary against YADE (minimum over the repeats)."""
    bench, cpu, order = {}, {}, []
    for line in summary:
        f = bm.fields(line)
        if line.startswith("BENCH ") and f.get("np") == "1":
            bench[f["name"]] = float(f["ns_per_bond_step"])
            order.append(f["name"])
        elif line.startswith("MEDIAN ") and f.get("np") == "1":
            cpu[f["name"]] = float(f["cpu_ns_per_bond_step_min"])
    yade, yade_cpu = bench.get("yade-jcfpm"), cpu.get("yade-jcfpm")
    if not yade:
        return []
    return ["RATIO name=%s np=1 yade_over_ours=%.2f ours_over_yade=%.3f cpu_yade_over_ours=%.2f "
            "(target for softbond-full: yade_over_ours >= 10)"
            % (k, yade / bench[k], bench[k] / yade,
               yade_cpu / cpu[k] if cpu.get(k) else float("nan"))
            for k in order if k not in ("yade-jcfpm", "stock-hooke") and bench[k] > 0]


def run_yade(out: str, pack: "bm.Packing", steps: int, warm: int, repeats: int, exe: str,
             summary_path: str) -> None:
    """--peers: YADE JCFpm on the packing; its rows appended to summary_path, RATIO lines
    printed and written to out/peers/ratios.txt."""
    peers = os.path.join(out, "peers")
    os.makedirs(peers, exist_ok=True)
    install_yade(peers)
    print("== peers: " + yade_version(), flush=True)
    bonds = export_bonds(peers, pack, exe)
    runs = []
    with open(os.path.join(peers, "runs.txt"), "w") as f:
        for rep in range(1, repeats + 1):
            line = yade_run(peers, pack, bonds, steps, warm, rep)
            f.write(line + "\n")
            f.flush()
            print("RUN yade-jcfpm " + line, flush=True)
            runs.append(dict(w.split("=", 1) for w in line.split() if "=" in w))
    rows = yade_summary(runs)
    text = "".join(line + "\n" for line in rows)
    with open(os.path.join(peers, "summary.txt"), "w") as f:
        f.write(text)
    with open(summary_path, "a") as f:
        f.write(text)
    sys.stdout.write(text)
    ratios = ratio_lines(open(summary_path).read().splitlines())
    with open(os.path.join(peers, "ratios.txt"), "w") as f:
        f.write("".join(line + "\n" for line in ratios))
    print("\n".join(ratios), flush=True)


def instructions(exe: str, pack: "bm.Packing", steps: int, out: str, config: str) -> str:
    """--instructions: one configuration under callgrind on 1 rank; its INSTR line (printed)."""
    base = os.path.join(out, config + ".callgrind")
    cmd = ["valgrind", "--tool=callgrind", "--toggle-collect=LAMMPS_NS::Verlet::run(int)",
           "--callgrind-out-file=" + base + ".out"] \
        + bm.bench_command(exe, pack, steps, 0, config) \
        + ["-var", "check", "0", "-echo", "none", "-log", base + ".log", "-screen", "/dev/null"]
    if bm.run_logged(cmd, base + ".screen") != 0:
        bm.fail("--instructions: %s failed, see %s.screen" % (config, base))
    found = re.search(r"Collected : (\d+)", open(base + ".screen", errors="replace").read())
    count = int(found.group(1)) if found else 0
    bonds, neighbours = 0, 0
    for line in open(base + ".log", errors="replace"):
        if line.startswith("BENCH-BONDS"):
            bonds = int(line.split()[1])
        elif line.startswith("Total # of neighbors"):
            neighbours = int(line.split()[-1])
    per = bonds or neighbours  # stock: per neighbour pair
    line = ("INSTR name=%s bonds=%d neighbours=%d steps=%d instructions=%d "
            "instructions_per_bond_step=%.0f"
            % (config, per, neighbours, steps, count, count / (steps * per) if per else 0))
    print(line, flush=True)
    return line
