# YADE JCFpm on the benchmark sample (driven by `softbond benchmark --peers`,
# post/softbond/benchmark_peers.py).
#
#   yade -n -x -j1 yade_jcfpm.py data=PACKING.data bonds=BONDS.txt gap=G \
#        [steps=2000] [warm=200] [dt=1.45e-7] [v=0.02] [layer=0.003]
#
# The same spheres (write_data of examples/benchmark/genesis.in), the same
# loading and time step as bench.in: x and y periodic, a bottom layer
# (z < zlo + layer) held fixed, a top layer (z > zhi - layer) moving down at
# v [m/s], the rest free (NewtonIntegrator, no damping, no gravity).  Model:
# JCFpm (Law2_ScGeom_JCFpmPhys_JointedCohesiveFrictionalPM, no moments) with
# the softbond benchmark's numbers: E = 20 GPa [Pa], ks/kn = 0.25 [-],
# tensile strength 15 MPa [Pa], cohesion 320 MPa [Pa], friction 0.5 [-].
# Bonds: JCFpm bonds every pair that its collider and geometry functor find
# at the first step within the interaction factor 1 + G/2, i.e.
# d <= (1 + G/2)(R1 + R2), which is fix softbond/install's criterion
# g = d - R1 - R2 <= G (R1 + R2)/2; the factor is then set back to 1 (the
# usual JCFpm procedure).  The cohesive pairs are compared with the bonds
# that LIGGGHTS installed (BONDS.txt, export_bonds.in) and the counts printed.
#
# Prints (times from time.perf_counter around O.run of the timed steps):
#   YADE-MATCH ours=<n> yade=<m> common=<k>
#   YADE-RUN particles=<P> bonds=<B> steps=<S> loop_s=<t> cpu_s=<c> pair_pct=<p>
#            intact_after=<b> threads=<n>
import math
import sys
import time

from yade import O, utils
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, Ig2_Sphere_Sphere_ScGeom,
                          InsertionSortCollider, InteractionLoop, Ip2_JCFpmMat_JCFpmMat_JCFpmPhys,
                          JCFpmMat, Law2_ScGeom_JCFpmPhys_JointedCohesiveFrictionalPM,
                          NewtonIntegrator)


def fail(msg):
    sys.stderr.write("yade_jcfpm.py: error: " + msg + "\n")
    sys.exit(2)


def options(argv):
    opt = {"steps": "2000", "warm": "200", "dt": "1.45e-7", "v": "0.02", "layer": "0.003"}
    for arg in argv:
        key, sep, value = arg.partition("=")
        if not sep or key not in ("data", "bonds", "gap", "steps", "warm", "dt", "v", "layer"):
            fail("argument '%s': expected KEY=VALUE with KEY in data bonds gap steps warm dt v layer" % arg)
        opt[key] = value
    for key in ("data", "bonds", "gap"):
        if key not in opt:
            fail("missing %s=... (see the header of this script)" % key)
    for key in ("steps", "warm"):
        if not opt[key].isdigit() or int(opt[key]) < 1:
            fail("%s=%s: expected a whole number of steps >= 1" % (key, opt[key]))
    for key, lo, hi in (("gap", 0.0, 0.04), ("dt", 1e-12, 1e-3), ("v", 0.0, 10.0), ("layer", 0.0, 1.0)):
        try:
            x = float(opt[key])
        except ValueError:
            x = float("nan")
        if not lo <= x <= hi:
            fail("%s=%s: expected a number in [%g, %g]" % (key, opt[key], lo, hi))
    return opt


def read_data(path):
    """Box (lo, hi per axis) and the atoms (id, radius, x, y, z) sorted by ID."""
    box, atoms, section = {}, [], None
    with open(path) as f:
        for line in f:
            words = line.split()
            if len(words) == 4 and words[2].endswith("lo") and words[3].endswith("hi"):
                box[words[2][0]] = (float(words[0]), float(words[1]))
            elif len(words) == 1 and words[0] in ("Atoms", "Velocities"):
                section = words[0]
            elif section == "Atoms" and len(words) >= 7:
                # atom_style granular: id type diameter density x y z [ix iy iz]
                atoms.append((int(words[0]), 0.5 * float(words[2]), float(words[4]), float(words[5]), float(words[6])))
    if sorted(box) != ["x", "y", "z"] or not atoms:
        fail("%s: no box or no Atoms section (expected write_data of atom_style granular)" % path)
    return box, sorted(atoms)


def read_bonds(path):
    """Bonded ID pairs (smaller ID first) of a dump local of export_bonds.in."""
    pairs, entries = set(), False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM:"):
                entries = line.startswith("ITEM: ENTRIES")
            elif entries:
                i, j, state = line.split()[:3]
                if float(state) == 3.0:
                    pairs.add((min(int(i), int(j)), max(int(i), int(j))))
    return pairs


def build(opt, box, atoms):
    lx, ly, lz = (box[a][1] - box[a][0] for a in "xyz")
    O.periodic = True
    # z is not periodic in bench.in: a cell 3 lz high keeps the images apart
    O.cell.setBox(lx, ly, 3.0 * lz)
    mat = O.materials.append(JCFpmMat(type=1, young=20e9, poisson=0.25, density=2630.0,
                                      frictionAngle=math.atan(0.5), tensileStrength=15e6, cohesion=320e6))
    zbot = box["z"][0] + float(opt["layer"])
    ztop = box["z"][1] - float(opt["layer"])
    ids = {}
    for aid, r, x, y, z in atoms:
        b = utils.sphere((x - box["x"][0], y - box["y"][0], z - box["z"][0] + lz), r, material=mat)
        if z <= zbot or z >= ztop:
            b.dynamic = False
            if z >= ztop:
                b.state.vel = (0.0, 0.0, -float(opt["v"]))
        ids[O.bodies.append(b)] = aid
    factor = 1.0 + 0.5 * float(opt["gap"])
    aabb = Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)
    ig2 = Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=factor)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([aabb]),
        InteractionLoop([ig2],
                        [Ip2_JCFpmMat_JCFpmMat_JCFpmPhys(cohesiveTresholdIteration=1)],
                        [Law2_ScGeom_JCFpmPhys_JointedCohesiveFrictionalPM()]),
        NewtonIntegrator(damping=0.0, gravity=(0.0, 0.0, 0.0)),
    ]
    O.dt = float(opt["dt"])
    return ids, aabb, ig2


def cohesive_pairs(ids):
    out = set()
    for i in O.interactions:
        if i.isReal and i.phys.isCohesive:
            a, b = ids[i.id1], ids[i.id2]
            out.add((min(a, b), max(a, b)))
    return out


def main():
    opt = options(sys.argv[1:])
    box, atoms = read_data(opt["data"])
    ours = read_bonds(opt["bonds"])
    ids, aabb, ig2 = build(opt, box, atoms)
    O.step()  # bonds are made at the first step (cohesiveTresholdIteration = 1)
    aabb.aabbEnlargeFactor = 1.0
    ig2.interactionDetectionFactor = 1.0
    yade_pairs = cohesive_pairs(ids)
    print("YADE-MATCH ours=%d yade=%d common=%d" % (len(ours), len(yade_pairs), len(ours & yade_pairs)))
    O.run(int(opt["warm"]) - 1, True)
    O.timingEnabled = True
    loop_engine = [e for e in O.engines if isinstance(e, InteractionLoop)][0]
    pair0 = loop_engine.execTime
    c0, t0 = time.process_time(), time.perf_counter()
    O.run(int(opt["steps"]), True)
    t1, c1 = time.perf_counter(), time.process_time()
    pair_pct = 100.0 * (loop_engine.execTime - pair0) * 1e-9 / (t1 - t0)
    print("YADE-RUN particles=%d bonds=%d steps=%s loop_s=%.6g cpu_s=%.4g pair_pct=%.1f intact_after=%d threads=%d"
          % (len(O.bodies), len(yade_pairs), opt["steps"], t1 - t0, c1 - c0, pair_pct, len(cohesive_pairs(ids)),
             O.numThreads))


main()
