"""The summary of `softbond scale` (also `softbond scale --summary DIR`): SCALE, EFFICIENCY and
MEMORY lines of an output directory.

Reads DIR/<part>/result.txt of the parts that finished; a part that did not finish (running or
stopped) gets a SCALE-PARTIAL line from its log so far, and its relaxation loop time, if it got
that far, still enters the strong efficiency.  Definitions (all times are LIGGGHTS loop times,
the sum of the "Loop time" lines of the run, so set-up and bonding are excluded; wall_s is the
whole process):
  steps_per_s          steps / loop_s
  ns_per_bond_step     1e9 loop_s / (steps bonds)
  bytes_per_particle   sum over ranks of VmHWM / particles (gross: includes the
                       executable, MPI and LIGGGHTS's fixed buffers)
  marginal bytes       (VmHWM of the 100k cylinder - VmHWM of the 12.5k one),
                       both on 1 rank, / (difference of particles or bonds)
  strong efficiency    T(1 rank) / (2 T(2 ranks)), T = loop time of the same
                       2000 relaxation steps (bonded, no walls)
  weak efficiency      c(12.5k, 1 rank) / c(100k, 2 ranks),
                       c = loop_s x ranks / (steps x particles)
"""

import os
from typing import Dict, List, Optional

UCS_PARTS = ("ucs100k-np2", "ucs12k-np1", "relax100k-np1", "relax12k-np2", "relax100k-np2")
RELAX_STEPS = 2000


def loop_lines(log: str) -> List[List[str]]:
    """The words of every "Loop time of T on N procs for S steps ..." line of a log."""
    if not os.path.exists(log):
        return []
    with open(log, errors="replace") as f:
        return [line.split() for line in f if line.startswith("Loop time of")]


def load(out: str, part: str) -> Optional[Dict]:
    """out/part/result.txt as a dict (None if the part has not finished)."""
    path = os.path.join(out, part, "result.txt")
    if not os.path.exists(path):
        return None
    r: Dict = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.strip().partition(" ")
            r[key] = value
    loop, steps = r["loop_s_steps"].split()
    r["loop_s"], r["steps"] = float(loop), int(steps)
    r["np"], r["particles"], r["bonds"] = int(r["np"]), int(r["particles"]), int(r["bonds"])
    r["vmhwm"] = [int(v) * 1024 for v in r["vmhwm_kb"].split()]
    r["relax"] = float(r["relax_loop_s"]) if r.get("relax_loop_s") else float("nan")
    words = r.get("done", "").split()
    r["lab"] = {k: words[words.index(k) + 1] if k in words else "-"
                for k in ("reason", "step", "peak_pa", "peak_strain")}
    return r


def relax_seconds(out: str, part: str, r: Optional[Dict]) -> Optional[float]:
    """Loop time of the 2000 relaxation steps: from result.txt, or from the log of an
    unfinished part."""
    if r:
        return r["relax"]
    for w in loop_lines(os.path.join(out, part, "ucs", "log.lammps")):
        if w[8] == str(RELAX_STEPS):
            return float(w[3])
    return None


def stress_rows(out: str, part: str) -> List[List[str]]:
    csv = os.path.join(out, part, "ucs", "stress_strain.csv")
    if not os.path.exists(csv):
        return []
    with open(csv) as f:
        return [line.strip().split(",") for line in f if line[0].isdigit()]


def partial_line(out: str, part: str) -> str:
    """Progress of a part that has not finished: its log and stress_strain.csv so far."""
    log = os.path.join(out, part, "ucs", "log.lammps")
    if not os.path.exists(log):
        return "SCALE part=%s missing (not run)" % part
    loops = loop_lines(log)
    loop, steps = sum(float(w[3]) for w in loops), sum(int(w[8]) for w in loops)
    rows = stress_rows(out, part)
    last = rows[-1] if rows else ["-"] * 4
    peak = max(rows, key=lambda r: float(r[3])) if rows else ["-"] * 4
    mpa = (lambda row: "%.2f" % (float(row[3]) / 1e6)) if rows else (lambda row: "-")
    return ("SCALE-PARTIAL part=%s steps_so_far=%d loop_s_so_far=%.1f steps_per_s=%s "
            "last_step=%s last_strain=%s last_stress_mpa=%s peak_so_far_mpa=%s "
            "peak_so_far_strain=%s (not finished)"
            % (part, steps, loop, "%.2f" % (steps / loop) if loop > 0 else "-", last[0],
               last[2], mpa(last), mpa(peak), peak[2]))


def scale_line(part: str, r: Dict) -> str:
    mem = sum(r["vmhwm"])
    peak = r["lab"]["peak_pa"]
    return ("SCALE part=%s np=%d particles=%d bonds=%d rate_per_s=%s timestep_s=%s steps=%d "
            "wall_s=%s loop_s=%.1f steps_per_s=%.2f ns_per_bond_step=%.1f "
            "ns_per_particle_step=%.1f peak_mpa=%s peak_strain=%s stop=%s vmhwm_mb_per_rank=%s "
            "bytes_per_particle=%.0f bytes_per_bond=%.0f load_start=%s load_end=%s"
            % (part, r["np"], r["particles"], r["bonds"], r["rate_per_s"], r["timestep_s"],
               r["steps"], r["wall_s"], r["loop_s"], r["steps"] / r["loop_s"],
               1e9 * r["loop_s"] / (r["steps"] * r["bonds"]),
               1e9 * r["loop_s"] / (r["steps"] * r["particles"]),
               "%.2f" % (float(peak) / 1e6) if peak != "-" else "-", r["lab"]["peak_strain"],
               r["lab"]["reason"], ",".join("%.1f" % (m / 2**20) for m in r["vmhwm"]),
               mem / r["particles"], mem / r["bonds"], r["load_start"].replace(" ", ","),
               r["load_end"].replace(" ", ",")))


def bench5k(out: str) -> Optional[Dict[int, float]]:
    """Loop time of softbond-full per rank count from bench5k/result.txt (BENCH lines)."""
    path = os.path.join(out, "bench5k", "result.txt")
    if not os.path.exists(path):
        return None
    loop = {}
    with open(path) as f:
        for line in f:
            if line.startswith("BENCH "):
                kv = dict(w.split("=", 1) for w in line.split()[1:])
                if kv["name"] == "softbond-full":
                    loop[int(kv["np"])] = float(kv["loop_s"])
    return loop


def strong_lines(out: str, res: Dict[str, Optional[Dict]]) -> List[str]:
    """EFFICIENCY lines of the 100k and 12k cylinders and of the 5k benchmark packing."""
    # the 100k 2-rank relaxation: its own short part if it ran, else the UCS test's first steps
    two100k = ("relax100k-np2" if relax_seconds(out, "relax100k-np2", res["relax100k-np2"])
               else "ucs100k-np2")
    lines = []
    for case, one, two in (("100k", "relax100k-np1", two100k),
                           ("12k", "ucs12k-np1", "relax12k-np2")):
        t1, t2 = relax_seconds(out, one, res[one]), relax_seconds(out, two, res[two])
        if t1 and t2:
            lines.append("EFFICIENCY case=%s kind=strong np1_part=%s np2_part=%s "
                         "np1_relax_loop_s=%.2f np2_relax_loop_s=%.2f speedup=%.3f "
                         "efficiency_pct=%.1f" % (case, one, two, t1, t2, t1 / t2,
                                                  100 * t1 / (2 * t2)))
        else:
            lines.append("EFFICIENCY case=%s kind=strong missing" % case)
    b = bench5k(out)
    if b and 1 in b and 2 in b:
        lines.append("EFFICIENCY case=5k-benchmark kind=strong np1_loop_s=%.3f np2_loop_s=%.3f "
                     "speedup=%.3f efficiency_pct=%.1f"
                     % (b[1], b[2], b[1] / b[2], 100 * b[1] / (2 * b[2])))
    else:
        lines.append("EFFICIENCY case=5k-benchmark kind=strong missing")
    return lines


def weak_and_memory_lines(res: Dict[str, Optional[Dict]]) -> List[str]:
    """The weak efficiency (12.5k on 1 rank to 100k on 2) and the marginal memory."""
    lines = []
    small, big, one = res["ucs12k-np1"], res["ucs100k-np2"], res["relax100k-np1"]
    if small and big:
        c = [r["loop_s"] * r["np"] / (r["steps"] * r["particles"]) for r in (small, big)]
        lines.append("EFFICIENCY case=12k-np1_to_100k-np2 kind=weak "
                     "ns_per_particle_step_x_ranks=%.1f,%.1f efficiency_pct=%.1f"
                     % (1e9 * c[0], 1e9 * c[1], 100 * c[0] / c[1]))
    if small and one:
        dm = one["vmhwm"][0] - small["vmhwm"][0]
        lines.append("MEMORY marginal_bytes_per_particle=%.0f marginal_bytes_per_bond=%.0f "
                     "(1 rank: %d -> %d particles)"
                     % (dm / (one["particles"] - small["particles"]),
                        dm / (one["bonds"] - small["bonds"]), small["particles"],
                        one["particles"]))
    else:
        lines.append("MEMORY marginal missing")
    return lines


def summary_lines(out: str) -> List[str]:
    """The SCALE, EFFICIENCY and MEMORY lines of a scale output directory."""
    res = {p: load(out, p) for p in UCS_PARTS}
    lines = [scale_line(p, res[p]) if res[p] else partial_line(out, p) for p in UCS_PARTS
             if res[p] or p != "relax100k-np2" or os.path.isdir(os.path.join(out, p))]
    return lines + strong_lines(out, res) + weak_and_memory_lines(res)
