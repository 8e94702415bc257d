"""softbond sample (formerly examples/genesis/make-sample): seeded, reproducible
bonded-particle sample genesis (examples/genesis/README.md).

Usage (see examples/genesis/README.md for every option, units and outputs):

  bin/softbond sample --shape cylinder --diameter 0.04 --height 0.08 --seed 1 --out DIR
  bin/softbond sample --shape disc     --diameter 0.04 --thickness 0.02 --seed 1 --out DIR
  bin/softbond sample --shape prism    --width 0.02 --depth 0.02 --height 0.04 --seed 1 --out DIR

Procedure
  1. Vessel: rigid frictionless walls (primitive LIGGGHTS walls, pfc/linear contacts),
     centred on the origin.  cylinder: axis z, z in [-H/2, H/2]; disc: axis y,
     y in [-T/2, T/2]; prism: |x| <= W/2, |y| <= Dp/2, |z| <= H/2.
  2. Radii R ~ U[rmin, rmax] are drawn (seeded) until the sphere volume reaches
     (1 - porosity) * vessel volume.  The spheres are placed at random, without
     overlap, at reduced radii s0 R (random sequential addition, largest first;
     this module, seeded), so the atom IDs do not depend on the MPI layout.
  3. LIGGGHTS (genesis.in, mu = 0, local damping alpha): all radii are expanded
     by a common factor to exactly the target porosity; then the mean wall stress
     is servoed to sigma0 by further uniform radius scaling, and floaters (fewer
     than 3 contacts, wall contacts included) are grown by a small factor, until
     the floater fraction is below the limit and the mean wall stress is within
     the tolerance of sigma0.
  4. The sample (unbonded, at rest) is written to DIR/sample.data; a dry run
     (bond_count.in) installs bonds with fix softbond/install to count them.
  5. This module measures porosity (with overlap volumes subtracted) and the
     coordination number from sample.data and writes DIR/sample.json.

Only the Python standard library is used.  The point-contact stiffness (time step, contact
stress) comes from point_contact.py, the statement of physics/point_contact.h.
"""

import argparse
import collections
import copy
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time
from typing import Any, Callable, Dict, List, Optional, Tuple

from softbond import interrupts, point_contact, repo
from softbond.engine import TABLE1

HERE = repo.GENESIS
REPO = repo.REPO
DEFAULT_EXE = os.path.join(REPO, "build", "liggghts-softbond")
Atom = Tuple[int, float, float, float, float]   # id, radius [m], x, y, z [m]
Args = argparse.Namespace                       # the parsed, validated options
Log = Callable[[str], None]                      # a progress-line writer (GenesisLog)
# radii drawn, radius factor s0 of the placement, positions [m], placed radii [m]
Packing = Tuple[int, float, List[Tuple[float, float, float]], List[float]]
BondCount = Tuple[int, Optional[float], int]    # bonds, bonded critical step [s], broken
FOUR_THIRDS_PI = 4.0 * math.pi / 3.0
RELAX_DT_FRACTION = 0.46  # time step of the bonded relaxation: fraction of the critical step [-]


def fail(msg):
    sys.stderr.write("softbond sample: error: " + msg + "\n")
    sys.exit(2)


# ----------------------------------------------------------------------------
# Command line
# ----------------------------------------------------------------------------

def parse_args(argv: List[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(
        prog="softbond sample",
        description="Seeded sample genesis for the softbond LIGGGHTS extension "
                    "(examples/genesis/README.md). Lengths in m, stresses in Pa.")
    p.add_argument("--shape", required=True, help="cylinder | disc | prism")
    p.add_argument("--diameter", type=float, help="cylinder/disc diameter D [m]")
    p.add_argument("--height", type=float, help="cylinder/prism height H (z) [m]")
    p.add_argument("--thickness", type=float, help="disc thickness T (along y) [m]")
    p.add_argument("--width", type=float, help="prism width W (x) [m]")
    p.add_argument("--depth", type=float, help="prism depth Dp (y) [m]")
    p.add_argument("--rmin", type=float, default=0.8e-3, help="minimum radius [m] (0.8e-3)")
    p.add_argument("--rmax", type=float, default=1.328e-3, help="maximum radius [m] (1.328e-3)")
    p.add_argument("--porosity", type=float, default=0.36, help="target porosity [-] (0.36)")
    p.add_argument("--sigma0", type=float, default=1e6,
                   help="locked-in isotropic stress [Pa] (1e6)")
    p.add_argument("--seed", type=int, required=True, help="random seed (integer >= 1)")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--np", type=int, default=1, help="MPI ranks (1)")
    # advanced settings (defaults are the project's choices)
    p.add_argument("--density", type=float, default=float(TABLE1["rho"]),
                   help="particle density [kg/m3] (Table 1: %g)" % TABLE1["rho"])
    p.add_argument("--contact-modulus", type=float, default=TABLE1["Ec"],
                   help="E_c of ball-ball and ball-wall contacts during genesis [Pa] (Table 1: %g)"
                   % TABLE1["Ec"])
    p.add_argument("--stiffness-ratio", type=float, default=TABLE1["kappa"],
                   help="kn/ks [-] (Table 1: %g)" % TABLE1["kappa"])
    p.add_argument("--alpha", type=float, default=0.7, help="local damping [-] (0.7)")
    p.add_argument("--floater-limit", type=float, default=0.01,
                   help="accepted floater fraction [-] (0.01)")
    p.add_argument("--stress-tol", type=float, default=0.05,
                   help="servo tolerance |sigma - sigma0|/sigma0 [-] (0.05)")
    p.add_argument("--floater-growth", type=float, default=0.01,
                   help="relative radius growth of a floater per iteration [-] (0.01)")
    p.add_argument("--max-iter", type=int, default=60, help="servo/floater iterations (60)")
    p.add_argument("--bond-gap", type=float, default=1e-6,
                   help="gap factor of the bond-count dry run [-] (1e-6)")
    # porosity control and network options (defaults: today's genesis)
    p.add_argument("--servo", default="stress",
                   help="stress: servo the mean wall stress to sigma0 (porosity follows); "
                        "porosity: hold the target porosity (stress follows) (stress)")
    p.add_argument("--porosity-tol", type=float, default=0.002,
                   help="--servo porosity: tolerance |porosity - target| [-] (0.002)")
    p.add_argument("--expand-friction", type=float, default=0.0,
                   help="ball-ball friction during the expansion, 0 afterwards [-] (0)")
    p.add_argument("--carve", type=float, default=0.0,
                   help="lateral margin [m] of a larger vessel the specimen is carved "
                        "out of; 0 = no carving (0)")
    p.add_argument("--relax-steps", type=int, default=2000,
                   help="steps of the bonded, wall-free relaxation of the dry run (2000)")
    p.add_argument("--residual-limit", type=float, default=1.5e6,
                   help="largest accepted residual contact stress after bonding [Pa] "
                        "(1.5e6 = 0.1 x Berea sigma_c)")
    p.add_argument("--exe", default=os.environ.get("SOFTBOND_EXECUTABLE", DEFAULT_EXE),
                   help="liggghts-softbond executable (build/liggghts-softbond)")
    a = p.parse_args(argv)
    validate(a)
    return a


def fmt(v):
    return "%d" % v if isinstance(v, int) else "%g" % v


def need_range(name, value, lo, hi, lo_open=False, hi_open=False):
    """Stops with a message naming the option, the value and the accepted range."""
    ok = (value > lo if lo_open else value >= lo) and (value < hi if hi_open else value <= hi)
    if not ok:
        rng = ("(" if lo_open else "[") + fmt(lo) + ", " + fmt(hi) + (")" if hi_open else "]")
        fail("--%s %s is outside the accepted range %s" % (name, fmt(value), rng))


def validate(a):
    shapes = ("cylinder", "disc", "prism")
    if a.shape not in shapes:
        fail("--shape %s is not accepted; accepted values: %s" % (a.shape, " | ".join(shapes)))
    required = {"cylinder": ("diameter", "height"), "disc": ("diameter", "thickness"),
                "prism": ("width", "depth", "height")}[a.shape]
    for name in ("diameter", "height", "thickness", "width", "depth"):
        v = getattr(a, name)
        if name in required and v is None:
            fail("--%s is required for --shape %s (a length in m, in (0, 10])" % (name, a.shape))
        if name not in required and v is not None:
            fail("--%s %g is not used by --shape %s (it takes --%s)"
                 % (name, v, a.shape, " --".join(required)))
    need_range("rmin", a.rmin, 0.0, 1.0, lo_open=True)
    need_range("rmax", a.rmax, a.rmin, 1.0)
    for name in required:
        # every vessel dimension must hold a few of the largest particles
        need_range(name, getattr(a, name), 4.0 * a.rmax, 10.0)
    need_range("porosity", a.porosity, 0.25, 0.7)
    need_range("sigma0", a.sigma0, 0.0, 1e9, lo_open=True)
    need_range("seed", a.seed, 1, 2**31 - 1)
    need_range("np", a.np, 1, 64)
    need_range("density", a.density, 0.0, 1e5, lo_open=True)
    need_range("contact-modulus", a.contact_modulus, 0.0, 1e13, lo_open=True)
    need_range("stiffness-ratio", a.stiffness_ratio, 0.0, 1e3, lo_open=True)
    need_range("alpha", a.alpha, 0.0, 1.0, hi_open=True)
    need_range("floater-limit", a.floater_limit, 0.0, 1.0, lo_open=True)
    need_range("stress-tol", a.stress_tol, 0.0, 0.5, lo_open=True)
    need_range("floater-growth", a.floater_growth, 0.0, 0.1, lo_open=True)
    need_range("max-iter", a.max_iter, 1, 10000)
    need_range("bond-gap", a.bond_gap, 0.0, 0.04)
    if a.servo not in ("stress", "porosity"):
        fail("--servo %s is not accepted; accepted values: stress | porosity" % a.servo)
    need_range("porosity-tol", a.porosity_tol, 0.0, 0.05, lo_open=True)
    need_range("expand-friction", a.expand_friction, 0.0, 2.0)
    if a.carve != 0.0:
        need_range("carve", a.carve, 2.0 * a.rmax, 1.0)
    need_range("relax-steps", a.relax_steps, 0, 10**7)
    need_range("residual-limit", a.residual_limit, 0.0, 1e15, lo_open=True)
    a.exe = os.path.abspath(a.exe)   # LIGGGHTS runs in DIR/work
    if not os.access(a.exe, os.X_OK):
        fail("--exe %s is not an executable file (build it with "
             "`make -C build liggghts-softbond`)" % a.exe)


# ----------------------------------------------------------------------------
# Vessel geometry
# ----------------------------------------------------------------------------

class Vessel:
    """Rigid vessel centred on the origin.  Lengths in m."""

    def __init__(self, a, margin=0.0):
        """margin [m] widens the vessel across its axis on every side (--carve)."""
        self.shape = a.shape
        m2 = 2.0 * margin
        # a carved specimen (--carve) has a cut, free lateral surface: only its
        # end walls are vessel walls (the genesis vessel, margin > 0, has all)
        self.free = set()
        if a.carve > 0.0 and margin == 0.0:
            self.free = set(("lateral",) if a.shape != "prism" else ("xlo", "xhi", "ylo", "yhi"))
        if a.shape == "cylinder":
            self.D, self.H = a.diameter + m2, a.height
            self.R = 0.5 * self.D
            self.volume = math.pi * self.R ** 2 * self.H
            self.half = (self.R, self.R, 0.5 * self.H)
            self.axis = "z"
        elif a.shape == "disc":
            self.D, self.T = a.diameter + m2, a.thickness
            self.R = 0.5 * self.D
            self.volume = math.pi * self.R ** 2 * self.T
            self.half = (self.R, 0.5 * self.T, self.R)
            self.axis = "y"
        else:
            self.W, self.Dp, self.H = a.width + m2, a.depth + m2, a.height
            self.volume = self.W * self.Dp * self.H
            self.half = (0.5 * self.W, 0.5 * self.Dp, 0.5 * self.H)
            self.axis = "z"

    def wall_gaps(self, x, y, z):
        """Distances (>0 inside) from a point to each wall: list of (name, distance)."""
        hx, hy, hz = self.half
        if self.shape == "cylinder":
            return [("lateral", self.R - math.hypot(x, y)),
                    ("bottom", z + hz), ("top", hz - z)]
        if self.shape == "disc":
            return [("lateral", self.R - math.hypot(x, z)),
                    ("front", y + hy), ("back", hy - y)]
        return [("xlo", x + hx), ("xhi", hx - x), ("ylo", y + hy), ("yhi", hy - y),
                ("zlo", z + hz), ("zhi", hz - z)]

    def fits(self, x, y, z, r):
        return all(d >= r for _, d in self.wall_gaps(x, y, z))

    def inside(self, x, y, z):
        return all(d > 0.0 for _, d in self.wall_gaps(x, y, z))

    def shrunk_region(self, offset):
        """A copy of the vessel moved inwards by offset [m] on every side."""
        inner = copy.copy(self)
        inner.half = tuple(h - offset for h in self.half)
        hx, hy, hz = inner.half
        if self.shape == "prism":
            inner.volume = 8.0 * hx * hy * hz
        else:
            inner.R = self.R - offset
            inner.volume = math.pi * inner.R ** 2 * 2.0 * (hy if self.shape == "disc" else hz)
        return inner


# ----------------------------------------------------------------------------
# Step 2: radii and random non-overlapping placement (seeded)
# ----------------------------------------------------------------------------

class Grid:
    """Uniform cell grid for neighbour searches (cell size >= largest diameter)."""

    def __init__(self, cell):
        self.cell = cell
        self.cells = {}

    def key(self, x, y, z):
        c = self.cell
        return (int(math.floor(x / c)), int(math.floor(y / c)), int(math.floor(z / c)))

    def add(self, i, x, y, z):
        self.cells.setdefault(self.key(x, y, z), []).append(i)

    def near(self, x, y, z):
        kx, ky, kz = self.key(x, y, z)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for i in self.cells.get((kx + dx, ky + dy, kz + dz), ()):
                        yield i


def draw_radii(rng, a, vessel):
    """Radii U[rmin, rmax] until their volume reaches (1 - porosity) V_vessel."""
    target = (1.0 - a.porosity) * vessel.volume
    radii, vol = [], 0.0
    while vol < target:
        r = a.rmin + (a.rmax - a.rmin) * rng.random()
        radii.append(r)
        vol += FOUR_THIRDS_PI * r ** 3
    return radii, vol


def place(rng, radii, vessel, s0, log):
    """Random sequential addition of spheres of radius s0*R, largest first."""
    order = sorted(range(len(radii)), key=lambda i: -radii[i])
    hx, hy, hz = vessel.half
    grid = Grid(2.0 * s0 * max(radii))
    pos, rad = [], []
    trials = 0
    max_trials = 20000
    for i in order:
        r = s0 * radii[i]
        for attempt in range(max_trials):
            trials += 1
            x = (2.0 * rng.random() - 1.0) * (hx - r)
            y = (2.0 * rng.random() - 1.0) * (hy - r)
            z = (2.0 * rng.random() - 1.0) * (hz - r)
            if not vessel.fits(x, y, z, r):
                continue
            ok = True
            for j in grid.near(x, y, z):
                px, py, pz = pos[j]
                rr = r + rad[j]
                if (px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2 < rr * rr:
                    ok = False
                    break
            if ok:
                grid.add(len(pos), x, y, z)
                pos.append((x, y, z))
                rad.append(r)
                break
        else:
            return None, None, trials
    log("placed %d spheres at radius factor s0 = %.4f in %d trials" % (len(pos), s0, trials))
    return pos, rad, trials


def write_init_data(path, pos, rad, density, vessel, margin,
                    title="make-sample initial packing (reduced radii)"):
    hx, hy, hz = vessel.half
    with open(path, "w") as f:
        f.write(title + "\n\n")
        f.write("%d atoms\n1 atom types\n\n" % len(pos))
        f.write("%.17g %.17g xlo xhi\n" % (-hx - margin, hx + margin))
        f.write("%.17g %.17g ylo yhi\n" % (-hy - margin, hy + margin))
        f.write("%.17g %.17g zlo zhi\n\nAtoms\n\n" % (-hz - margin, hz + margin))
        for i, ((x, y, z), r) in enumerate(zip(pos, rad)):
            # atom_style granular: id type diameter density x y z
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (i + 1, 2.0 * r, density, x, y, z))


# ----------------------------------------------------------------------------
# Step 5: measurements on sample.data
# ----------------------------------------------------------------------------

def read_data(path: str) -> List[Atom]:
    """Atoms of a granular write_data file: list of (id, radius, x, y, z)."""
    atoms = []
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines) and not lines[i].startswith("Atoms"):
        i += 1
    i += 2
    while i < len(lines) and lines[i].strip():
        w = lines[i].split()
        atoms.append((int(w[0]), 0.5 * float(w[2]), float(w[4]), float(w[5]), float(w[6])))
        i += 1
    return atoms


def lens_volume(r1, r2, d):
    """Volume of the intersection of two spheres at centre distance d."""
    if d >= r1 + r2:
        return 0.0
    if d <= abs(r1 - r2):
        return FOUR_THIRDS_PI * min(r1, r2) ** 3
    h = r1 + r2 - d
    return math.pi * h * h * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) ** 2) / (12.0 * d)


def cap_volume(r, gap):
    """Volume of a sphere beyond a plane at distance gap (< r) from its centre."""
    h = r - gap
    if h <= 0.0:
        return 0.0
    return math.pi * h * h * (3.0 * r - h) / 3.0


def neighbour_pairs(atoms):
    """Pairs (k, m, d) of atoms closer than 2.002 rmax, k < m, d = centre distance [m]."""
    rmax = max(a[1] for a in atoms)
    grid = Grid(2.0 * rmax * 1.001)
    for k, (_, r, x, y, z) in enumerate(atoms):
        grid.add(k, x, y, z)
    for k, (_, r, x, y, z) in enumerate(atoms):
        for m in grid.near(x, y, z):
            if m > k:
                _, r2, x2, y2, z2 = atoms[m]
                yield k, m, math.sqrt((x - x2) ** 2 + (y - y2) ** 2 + (z - z2) ** 2)


def coordination_without(nbr, keep):
    """Mean ball-ball coordination among the kept particles (contacts between kept ones)."""
    n = sum(keep)
    c = sum(1 for k in range(len(keep)) if keep[k] for m in nbr[k] if keep[m])
    return c / float(n) if n else 0.0


def non_rattlers(nbr, nwall):
    """True for particles with at least 4 contacts (ball + wall): the d + 1 = 4 a
    frictionless sphere needs to be in stable equilibrium (one pass, not
    iterated: at a carved surface the iteration would strip the whole specimen)."""
    return [len(nbr[k]) + nwall[k] >= 4 for k in range(len(nbr))]


# quadrature points of the unit ball: a cubic lattice of spacing 1/8 (2,109 points)
UNIT_BALL = [(i / 8.0, j / 8.0, k / 8.0) for i in range(-8, 9) for j in range(-8, 9)
             for k in range(-8, 9) if i * i + j * j + k * k <= 64]


def region_solid_volume(atoms, region):
    """Sphere volume inside region [m3]: spheres that cross its surface are
    integrated over UNIT_BALL (error below 1 % of such a sphere's volume)."""
    v = 0.0
    for _, r, x, y, z in atoms:
        gaps = [g for _, g in region.wall_gaps(x, y, z)]
        if min(gaps) <= -r:
            continue
        vol = FOUR_THIRDS_PI * r ** 3
        if min(gaps) >= r:
            v += vol
            continue
        hit = sum(1 for px, py, pz in UNIT_BALL
                  if region.inside(x + r * px, y + r * py, z + r * pz))
        v += vol * hit / float(len(UNIT_BALL))
    return v


class ContactCensus:
    """Contacts of a packing and the volumes and stress sums they give."""

    def __init__(self, n):
        self.nbr = [[] for _ in range(n)]   # ball-ball contact partners of each atom
        self.nwall = [0] * n                # wall contacts of each atom
        self.v_sph = 0.0                    # sphere volume [m3]
        self.v_lens = 0.0                   # ball-ball overlap volume [m3]
        self.v_out = 0.0                    # sphere volume beyond the vessel walls [m3]
        self.bonds = 0                      # pairs within the bond gap
        self.trace_fd = 0.0  # sum over contacts of F_n x arm [N m], compression positive


def add_wall_contacts(census, atoms, vessel, modulus_pa, walls):
    """Sphere volumes, the parts beyond the walls and, with walls=True, the wall contacts."""
    for k, (_, r, x, y, z) in enumerate(atoms):
        census.v_sph += FOUR_THIRDS_PI * r ** 3
        for name, gap in vessel.wall_gaps(x, y, z):
            if gap < r:
                # parts outside a plane wall; the cylinder wall is treated as a
                # plane (the error is of order (overlap / vessel radius))
                census.v_out += cap_volume(r, gap)
                if walls and name not in vessel.free:
                    census.nwall[k] += 1
                    census.trace_fd += (point_contact.kn_ball_wall(r, modulus_pa)
                                        * (r - gap) * gap)


def add_ball_contacts(census, atoms, bond_gap, modulus_pa):
    """Ball-ball contacts, their overlap volumes and the pairs within the bond gap."""
    for k, m, d in neighbour_pairs(atoms):
        r, r2 = atoms[k][1], atoms[m][1]
        if d < r + r2:
            census.nbr[k].append(m)
            census.nbr[m].append(k)
            census.v_lens += lens_volume(r, r2, d)
            census.trace_fd += point_contact.kn_ball_ball(r, r2, modulus_pa) * (r + r2 - d) * d
        if d - (r + r2) <= bond_gap * 0.5 * (r + r2):
            census.bonds += 1


def packing_measures(atoms, vessel, census):
    """Porosities, coordination numbers, floaters, radii and the contact stress."""
    n = len(atoms)
    nbr, nwall = census.nbr, census.nwall
    nball = [len(b) for b in nbr]
    v_solid = census.v_sph - census.v_lens - census.v_out
    floater = [nball[k] + nwall[k] < 3 for k in range(n)]
    radii = [a[1] for a in atoms]
    nc = sum(nball) // 2
    return {
        "n_particles": n,
        "porosity": 1.0 - v_solid / vessel.volume,
        "porosity_no_overlap_correction": 1.0 - census.v_sph / vessel.volume,
        # every sphere whose centre lies inside counts in full (parts beyond the
        # vessel surface included): for a carved specimen an unbiased estimate of
        # the porosity of the packing it was cut from
        "porosity_centre_based": 1.0 - (census.v_sph - census.v_lens) / vessel.volume,
        "overlap_volume_fraction": (census.v_lens + census.v_out) / vessel.volume,
        "coordination": 2.0 * nc / float(n),
        "coordination_with_walls": (sum(nball) + sum(nwall)) / float(n),
        "coordination_no_floaters": coordination_without(nbr, [not f for f in floater]),
        "coordination_no_rattlers": coordination_without(nbr, non_rattlers(nbr, nwall)),
        "rattler_fraction": 1.0 - sum(non_rattlers(nbr, nwall)) / float(n),
        "floater_fraction": sum(floater) / float(n),
        "n_ball_contacts": nc,
        "n_bond_candidates": census.bonds,
        "contact_stress_pa": census.trace_fd / (3.0 * vessel.volume),
        "radius_min_m": min(radii),
        "radius_max_m": max(radii),
        "radius_mean_m": sum(radii) / n,
    }


def interior_measures(atoms, vessel, census, offset):
    """Porosity and coordination of the particles more than offset [m] inside the vessel."""
    region = vessel.shrunk_region(offset)
    inner = [k for k, (_, r, x, y, z) in enumerate(atoms) if region.inside(x, y, z)]
    return {
        "porosity_interior": 1.0 - region_solid_volume(atoms, region) / region.volume,
        "coordination_interior": sum(len(census.nbr[k]) for k in inner) / float(max(1, len(inner))),
        "n_interior": len(inner),
        "interior_offset_m": offset,
    }


def measure(atoms: List[Atom], vessel: "Vessel", bond_gap: float, modulus_pa: float,
            walls: bool = True, interior_offset: Optional[float] = None) -> Dict[str, Any]:
    """Porosity (overlaps subtracted), contact counts, Z variants, floaters, bond
    candidates and the isotropic contact (Love) stress.  walls=False: the
    specimen is free (after the relaxation), nothing touches a wall."""
    census = ContactCensus(len(atoms))
    add_wall_contacts(census, atoms, vessel, modulus_pa, walls)
    add_ball_contacts(census, atoms, bond_gap, modulus_pa)
    res = packing_measures(atoms, vessel, census)
    if interior_offset is not None:
        res.update(interior_measures(atoms, vessel, census, interior_offset))
    return res


def carve(atoms: List[Atom], vessel: "Vessel") -> List[Atom]:
    """Atoms whose centre lies inside vessel, renumbered 1.. in their order."""
    kept = [a for a in atoms if vessel.inside(a[2], a[3], a[4])]
    return [(i + 1,) + tuple(a[1:]) for i, a in enumerate(kept)]


# ----------------------------------------------------------------------------
# LIGGGHTS runs
# ----------------------------------------------------------------------------

def run_liggghts(a, workdir, script, log_name, log, on_line=None):
    """Runs LIGGGHTS with its screen on a pipe, line-buffered (stdbuf), and hands
    every line starting with GENESIS to on_line as soon as it is printed."""
    cmd = []
    if a.np > 1:
        cmd += ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(a.np)]
    cmd += ["stdbuf", "-oL", a.exe, "-in", script, "-log", log_name]
    log("running: " + " ".join(cmd))
    t0 = time.time()
    proc = interrupts.start(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True, bufsize=1, errors="replace")
    tail = collections.deque(maxlen=40)
    thermo = None   # the latest thermo row: step atoms ke sigm ffl zball por ...
    for line in proc.stdout:
        tail.append(line)
        w = line.split()
        if len(w) >= N_THERMO_FIXED and all(re.match(r"^-?[0-9.eE+-]+$", v) for v in w):
            thermo = [float(v) for v in w]
        if on_line is not None and line.startswith("GENESIS"):
            on_line(line.rstrip("\n"), thermo)
    proc.wait()
    interrupts.done(proc)
    screen = "".join(tail)
    text = ""
    if os.path.exists(os.path.join(workdir, log_name)):
        with open(os.path.join(workdir, log_name), errors="replace") as f:
            text = f.read()
    if proc.returncode != 0 or "ERROR" in text:
        err = [l for l in (text + screen).split("\n") if "ERROR" in l]
        fail("LIGGGHTS (%s) failed with exit code %d: %s (see %s)"
             % (script, proc.returncode, "; ".join(err[:3]) or screen[-500:],
                os.path.join(workdir, log_name)))
    log("  finished in %.1f s" % (time.time() - t0))
    return text


class Progress:
    """Formats the GENESIS lines of genesis.in as progress lines with an ETA."""

    def __init__(self, a, log):
        self.a, self.log = a, log
        self.t0 = time.time()
        self.t_servo = None
        self.errors = []

    def eta_servo(self, k, err, tol, floaters):
        """Remaining iterations, at most the rest of --max-iter.  While there are too
        many floaters (their growth keeps the stress up), from the geometric decay
        of the floater fraction (least-squares slope of its log over the last 10
        iterations), plus 2 for the servo; then from the decay of the servo error."""
        limit = self.a.floater_limit
        self.errors.append((max(abs(err) / tol, 1e-9), max(floaters / limit, 1e-9)))
        phase = 1 if floaters >= limit else 0
        y = [math.log(x[phase]) for x in self.errors[-10:]]
        left = self.a.max_iter - k
        if y[-1] < 0.0:
            return min(left, 1)
        m = len(y)
        if m >= 3:
            xm, ym = (m - 1) / 2.0, sum(y) / m
            slope = (sum((i - xm) * (v - ym) for i, v in enumerate(y))
                     / sum((i - xm) ** 2 for i in range(m)))
            if slope < 0.0:
                left = min(left, int(math.ceil(y[-1] / -slope)) + 2 * phase)
        return max(left, 1)

    def __call__(self, line, thermo):
        tag = line.split(":", 1)[0]
        now = time.time()
        if tag.startswith("GENESIS expand "):
            i, nexp = [int(v) for v in tag.split()[-1].split("/")]
            eta = (now - self.t0) / i * (nexp - i)
            _, _, _, sigm, ffl, _, por = thermo[:N_THERMO_FIXED]
            self.log("expansion %d/%d: porosity %.4f, sigma_mean %.4g Pa, floaters %.1f %%, "
                     "ETA of the expansion %.0f s" % (i, nexp, por, sigm, 100.0 * ffl, eta))
        elif tag.startswith("GENESIS iteration "):
            k = int(tag.split()[-1])
            g = keyvals(line)
            if self.t_servo is None:
                self.t_servo = now
            a = self.a
            if a.servo == "porosity":
                err, tol = g["porosity"] - a.porosity, a.porosity_tol
                what = "porosity error %+.4f" % err
            else:
                err, tol = (g["sigma_mean"] - a.sigma0) / a.sigma0, a.stress_tol
                what = "stress error %+.1f %%" % (100.0 * err)
            eta = "ETA -"   # iteration 0 is the expanded state, before any servo step
            if k > 0:
                per_it = (now - self.t_servo) / k
                left = self.eta_servo(k, err, tol, g["floater_fraction"])
                eta = ("ETA %.0f s (%d more iterations; at most %.0f s at --max-iter %d)"
                       % (per_it * left, left, per_it * (a.max_iter - k), a.max_iter))
            self.log("servo iteration %d: porosity %.4f, sigma_mean %.4g Pa, %s, floaters %.2f "
                     "%%, coordination %.3f, %s" % (k, g["porosity"], g["sigma_mean"], what,
                                                    100.0 * g["floater_fraction"],
                                                    g["coordination"], eta))
        else:
            self.log("  " + line)


def genesis_params(a, vessel, s0):
    """Variables for genesis.in (written to params.in)."""
    E = a.contact_modulus
    # Point-contact critical time step sqrt(m/kn) of the smallest sphere
    # against the largest (pfc/linear, point_contact.py).
    m = a.density * FOUR_THIRDS_PI * a.rmin ** 3
    kn = point_contact.kn_ball_ball(a.rmin, a.rmax, E)
    tcrit = math.sqrt(m / kn)
    # about 6 contacts per sphere lower the stable step to ~ tcrit/sqrt(6) = 0.41 tcrit;
    # 0.2 tcrit leaves a factor of 2 (and stays below the bonded critical step
    # the cohesion model reports, about 0.23 tcrit)
    dt = 0.2 * tcrit
    # steps for a compression wave to cross the vessel: c = d sqrt(kn/m) per unit time
    L = 2.0 * max(vessel.half)
    crossing = L / (2.0 * a.rmin) * tcrit / dt
    p = {
        "shape": a.shape,
        "Ec": E, "kappa": a.stiffness_ratio, "alpha": a.alpha,
        "dt": dt, "dt0": dt * s0,   # masses and stiffnesses scale with s: dt ~ s
        "skin": 0.2 * a.rmin,
        # expansion s0 -> 1 in nexp increments of nstep_exp steps
        "nexp": 30, "fexp": (1.0 / s0) ** (1.0 / 30.0),
        "nstep_exp": max(200, int(2 * crossing)),
        "nequil": max(1000, int(8 * crossing)),
        "niter_steps": max(600, int(5 * crossing)),
        "sigma0": a.sigma0, "stress_tol": a.stress_tol,
        # servo modulus M = d sigma / d ln(s): measured 0.5-0.7 E_c on jammed
        # frictionless packings; the Newton step converges for true M in (0, 1.2 E_c)
        "servo_modulus": 0.6 * E,
        "dlnmax": 0.002,
        "floater_limit": a.floater_limit, "fgrow": a.floater_growth,
        "max_iter": a.max_iter, "density": a.density,
        "Vvessel": vessel.volume,
        # --expand-friction: ball-ball friction of the expansion (tangential
        # history; the default mu = 0 keeps the exact frictionless tangential off)
        "mu_exp": a.expand_friction,
        "tangential": "history" if a.expand_friction > 0.0 else "off",
        # --servo porosity
        "servo_porosity": 1 if a.servo == "porosity" else 0,
        "porosity_target": a.porosity, "porosity_tol": a.porosity_tol,
    }
    if a.shape == "cylinder":
        p.update(Rv=vessel.R, zlo=-0.5 * vessel.H, zhi=0.5 * vessel.H,
                 Alat=math.pi * vessel.D * vessel.H, Aend=math.pi * vessel.R ** 2)
    elif a.shape == "disc":
        p.update(Rv=vessel.R, ylo=-0.5 * vessel.T, yhi=0.5 * vessel.T,
                 Alat=math.pi * vessel.D * vessel.T, Aend=math.pi * vessel.R ** 2)
    else:
        hx, hy, hz = vessel.half
        p.update(xlo=-hx, xhi=hx, ylo=-hy, yhi=hy, zlo=-hz, zhi=hz,
                 Ax=4.0 * hy * hz, Ay=4.0 * hx * hz, Az=4.0 * hx * hy)
    return p, tcrit, crossing


def write_params(path, p):
    with open(path, "w") as f:
        f.write("# written by softbond sample: parameters of genesis.in (SI units)\n")
        for k, v in p.items():
            if isinstance(v, float):
                f.write("variable %-14s equal %.17g\n" % (k, v))
            elif isinstance(v, int):
                f.write("variable %-14s equal %d\n" % (k, v))
            else:
                f.write("variable %-14s string %s\n" % (k, v))


def last_line(text, prefix):
    lines = [l for l in text.split("\n") if l.startswith(prefix)]
    return lines[-1] if lines else None


WALLS = {  # wall names, in the order of thermo_walls in walls_<shape>.in
    "cylinder": ("lateral", "bottom", "top"),
    "disc": ("lateral", "front", "back"),
    "prism": ("xlo", "xhi", "ylo", "yhi", "zlo", "zhi"),
}
N_THERMO_FIXED = 7  # step atoms ke v_sigm v_ffl v_zball v_por (genesis.in)


def wall_stresses(text, shape):
    """Per-wall stresses [Pa] from the last thermo row of genesis.in."""
    lines = text.split("\n")
    for i in range(len(lines) - 1, -1, -1):
        if lines[i].split()[:1] == ["Step"]:
            vals = [float(v) for v in lines[i + 1].split()]
            return dict(zip(WALLS[shape], vals[N_THERMO_FIXED:]))
    return {}


def keyvals(line):
    """'GENESIS x: a 1 b 2' -> {'a': 1.0, 'b': 2.0}"""
    w = line.split(":", 1)[1].split()
    return {w[i]: float(w[i + 1]) for i in range(0, len(w) - 1, 2)}


# ----------------------------------------------------------------------------
# The genesis, step by step
# ----------------------------------------------------------------------------

class GenesisLog:
    """Progress lines, `[elapsed s] message`, to the screen and DIR/genesis.log."""

    def __init__(self, path: str, t_start: float):
        self.file = open(path, "w")
        self.t_start = t_start

    def __call__(self, msg: str) -> None:
        line = "[%7.1f s] %s" % (time.time() - self.t_start, msg)
        self.file.write(line + "\n")
        self.file.flush()
        print(line, flush=True)

    def close(self) -> None:
        self.file.close()


def fresh_work_dir(out: str) -> Tuple[str, str]:
    """Creates DIR (kept if present) and an empty DIR/work; returns both, absolute."""
    out = os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    work = os.path.join(out, "work")
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    return out, work


def initial_packing(a: Args, gvessel: "Vessel", log: Log) -> Packing:
    """Steps 1-2: seeded radii, scaled to the target porosity, placed at reduced radii.
    Returns (number of radii, s0, positions, reduced radii)."""
    rng = random.Random(a.seed)
    radii, vsph = draw_radii(rng, a, gvessel)
    n = len(radii)
    log("vessel %s volume %.6g m3: %d radii U[%g, %g] m, sphere volume %.6g m3"
        % (a.shape, gvessel.volume, n, a.rmin, a.rmax, vsph))
    # exact expansion factor from s0 to the target porosity
    s_target = ((1.0 - a.porosity) * gvessel.volume / vsph) ** (1.0 / 3.0)
    radii = [r * s_target for r in radii]   # now sum of volumes = (1-n) V exactly
    # initial packing at solid fraction about 0.25 (placement is then fast)
    s0 = min(1.0, (0.25 / (1.0 - a.porosity)) ** (1.0 / 3.0))
    pos = None
    while pos is None:
        pos, rad, _ = place(rng, radii, gvessel, s0, log)
        if pos is None:
            s0 *= 0.95
            log("placement stalled; retrying with s0 = %.4f" % s0)
    return n, s0, pos, rad


def run_genesis(a: Args, work: str, gvessel: "Vessel", packing: Packing,
                log: Log) -> Tuple[Dict[str, Any], str, Dict[str, float]]:
    """Step 3: genesis.in on the initial packing.  Returns (its parameters, its log text,
    the values of its 'GENESIS result:' line)."""
    _, s0, pos, rad = packing
    for name in ("genesis.in", "walls_%s.in" % a.shape, "bond_count.in"):
        shutil.copy(os.path.join(HERE, name), work)
    write_init_data(os.path.join(work, "init.data"), pos, rad, a.density, gvessel, 2.0 * a.rmax)
    params, tcrit, crossing = genesis_params(a, gvessel, s0)
    write_params(os.path.join(work, "params.in"), params)
    log("time step %.4g s (0.2 x point-contact critical %.4g s); wave crossing %.0f steps"
        % (params["dt"], tcrit, crossing))
    text = run_liggghts(a, work, "genesis.in", "log.genesis", log, Progress(a, log))
    res = last_line(text, "GENESIS result:")
    if res is None:
        fail("genesis.in printed no 'GENESIS result:' line (see %s/log.genesis)" % work)
    return params, text, keyvals(res)


def write_sample_data(a: Args, work: str, out: str, vessel: "Vessel", log: Log) -> None:
    """Step 4: DIR/sample.data, the genesis packing or, with --carve, the carved specimen."""
    if a.carve > 0.0:
        whole = read_data(os.path.join(work, "sample.data"))
        atoms = carve(whole, vessel)
        write_init_data(os.path.join(out, "sample.data"), [t[2:] for t in atoms],
                        [t[1] for t in atoms], a.density, vessel, 2.0 * a.rmax,
                        "make-sample carved specimen (unbonded, at rest)")
        log("carved %d of %d particles (centre inside the %s, margin %g m)"
            % (len(atoms), len(whole), a.shape, a.carve))
    else:
        shutil.copy(os.path.join(work, "sample.data"), os.path.join(out, "sample.data"))


def write_bond_params(path: str, a: Args) -> None:
    """Variables of bond_count.in: the bond gap, and the lab scenes' relaxation: local
    damping alpha, a step of RELAX_DT_FRACTION of the bonded critical step the model
    computes (examples/lab/presets.in, standard)."""
    with open(path, "w") as f:
        f.write("variable gap equal %.17g\nvariable seed equal %d\nvariable skin equal %.17g\n"
                % (a.bond_gap, a.seed, 0.2 * a.rmin))
        f.write("variable Ec equal %.17g\nvariable kappa equal %.17g\nvariable alpha equal "
                "%.17g\nvariable dtfrac equal %.17g\nvariable nrelax equal %d\n"
                % (a.contact_modulus, a.stiffness_ratio, a.alpha, RELAX_DT_FRACTION,
                   a.relax_steps))


def run_bond_count(a: Args, work: str, out: str, log: Log) -> BondCount:
    """Step 4: the bond-count dry run on the written sample, then the wall-free relaxation.
    Returns (bonds installed, bonded critical time step [s] or None, bonds broken)."""
    shutil.copy(os.path.join(out, "sample.data"), os.path.join(work, "sample.data"))
    write_bond_params(os.path.join(work, "bond_params.in"), a)
    btext = run_liggghts(a, work, "bond_count.in", "log.bonds", log)
    m = re.findall(r"fix softbond/install: installed (\d+) bonds", btext)
    if not m:
        fail("bond_count.in printed no 'installed N bonds' line (see %s/log.bonds)" % work)
    crit = re.findall(r"cohesion softbond: critical time step (\S+) s", btext)
    relax = last_line(btext, "BONDS relaxed:")
    if relax is None:
        fail("bond_count.in printed no 'BONDS relaxed:' line (see %s/log.bonds)" % work)
    return int(m[-1]), float(crit[-1]) if crit else None, int(keyvals(relax)["cracks"])


def vessel_keys(a: Args, vessel: "Vessel") -> Dict[str, Any]:
    """sample.json: the specimen's geometry and the genesis inputs."""
    return {
        "shape": a.shape,
        "axis": vessel.axis,
        "center_m": [0.0, 0.0, 0.0],
        "diameter_m": getattr(vessel, "D", None),
        "height_m": getattr(vessel, "H", None),
        "thickness_m": getattr(vessel, "T", None),
        "width_m": getattr(vessel, "W", None),
        "depth_m": getattr(vessel, "Dp", None),
        "bounds_m": [[-h, h] for h in vessel.half],
        "vessel_volume_m3": vessel.volume,
        "rmin": a.rmin,
        "rmax": a.rmax,
        "seed": a.seed,
        "np": a.np,
        "density_kg_m3": a.density,
    }


def packing_keys(a: Args, meas: Dict[str, Any], g: Dict[str, float], text: str,
                 bonds: BondCount, params: Dict[str, Any]) -> Dict[str, Any]:
    """sample.json: porosity, contacts, bonds, stresses and the servo's outcome."""
    n_bonds, critical_step_s, _ = bonds
    return {
        "porosity_target": a.porosity,
        "porosity": meas["porosity"],
        "porosity_no_overlap_correction": meas["porosity_no_overlap_correction"],
        "porosity_centre_based": meas["porosity_centre_based"],
        "porosity_after_expansion": g["phi_expanded_porosity"],
        "n_particles": meas["n_particles"],
        "coordination": meas["coordination"],
        "coordination_with_walls": meas["coordination_with_walls"],
        "n_ball_contacts": meas["n_ball_contacts"],
        "n_bonds": n_bonds,
        "bond_gap_factor": a.bond_gap,
        "sigma0_pa": a.sigma0,
        "locked_in_stress_pa": g["sigma_mean"],
        "wall_stress_pa": wall_stresses(text, a.shape),
        "floater_fraction": meas["floater_fraction"],
        "floater_fraction_liggghts": g["floater_fraction"],
        "converged": bool(g["converged"]),
        "iterations": int(g["iterations"]),
        "radius_min_m": meas["radius_min_m"],
        "radius_max_m": meas["radius_max_m"],
        "radius_mean_m": meas["radius_mean_m"],
        "radius_scale_final": g["radius_scale"],
        "timestep_s": params["dt"],
        "critical_timestep_bonded_s": critical_step_s,
        "steps": int(g["steps"]),
    }


def network_keys(a: Args, meas: Dict[str, Any], relaxed: Dict[str, Any], n_genesis: int,
                 bonds: BondCount, interior: float) -> Dict[str, Any]:
    """sample.json: porosity control, network variants and the released specimen."""
    n_bonds, _, broken = bonds
    residual = relaxed["contact_stress_pa"]
    return {
        "servo": a.servo,
        "expand_friction": a.expand_friction,
        "carve_margin_m": a.carve,
        "n_particles_genesis": n_genesis,
        "coordination_ball_ball": meas["coordination"],
        "coordination_bonded": 2.0 * n_bonds / meas["n_particles"],
        "coordination_no_floaters": meas["coordination_no_floaters"],
        "coordination_no_rattlers": meas["coordination_no_rattlers"],
        "rattler_fraction": meas["rattler_fraction"],
        "coordination_interior": meas["coordination_interior"],
        "porosity_interior": meas["porosity_interior"],
        "n_interior": meas["n_interior"],
        "interior_offset_m": interior,
        "contact_stress_pa": meas["contact_stress_pa"],
        "residual_stress_pa": residual,
        "residual_fraction": residual / meas["contact_stress_pa"]
        if meas["contact_stress_pa"] > 0.0 else None,
        "residual_limit_pa": a.residual_limit,
        "relax_steps": a.relax_steps,
        "coordination_ball_ball_relaxed": relaxed["coordination"],
        "n_bonds_broken_in_relaxation": broken,
    }


def write_json(path: str, doc: Dict[str, Any]) -> None:
    with open(path, "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")


def log_result(a: Args, doc: Dict[str, Any], log: Log) -> None:
    """The three closing lines of the log: result, network, stress."""
    interior = doc["interior_offset_m"]
    log("result: %d particles, porosity %.4f (target %.4f, interior %.4f), coordination %.3f, "
        "%d bonds, locked-in stress %.4g Pa (sigma0 %.4g), floaters %.4f, runtime %.1f s%s"
        % (doc["n_particles"], doc["porosity"], a.porosity, doc["porosity_interior"],
           doc["coordination"], doc["n_bonds"], doc["locked_in_stress_pa"], a.sigma0,
           doc["floater_fraction"], doc["runtime_s"],
           "" if doc["converged"] else "  NOT CONVERGED"))
    log("network: Z ball-ball %.3f, Z bonded %.3f (gap %g), Z without floaters %.3f, Z without "
        "rattlers %.3f (rattlers %.1f %%), Z interior %.3f (%d particles more than %g m from "
        "the vessel)" % (doc["coordination"], doc["coordination_bonded"], a.bond_gap,
                         doc["coordination_no_floaters"], doc["coordination_no_rattlers"],
                         100.0 * doc["rattler_fraction"], doc["coordination_interior"],
                         doc["n_interior"], interior))
    log("stress: contact stress before bonding %.4g Pa (walls %.4g Pa); residual contact stress "
        "after bonding and %d relaxation steps without walls %.4g Pa (%.1f %% of it; limit %.4g "
        "Pa), %d bonds broke in the relaxation"
        % (doc["contact_stress_pa"], doc["locked_in_stress_pa"], a.relax_steps,
           doc["residual_stress_pa"], 100.0 * (doc["residual_fraction"] or 0.0),
           a.residual_limit, doc["n_bonds_broken_in_relaxation"]))


def exit_code(a: Args, doc: Dict[str, Any], out: str) -> int:
    """0; 3 (with a warning) if the servo did not converge; 4 if the residual stress after
    bonding exceeds --residual-limit or more than 1 % of the bonds broke on release."""
    residual, broken, n_bonds = (doc["residual_stress_pa"], doc["n_bonds_broken_in_relaxation"],
                                 doc["n_bonds"])
    if not doc["converged"]:
        sys.stderr.write("softbond sample: warning: the servo/floater loop stopped after --max-iter "
                         "%d iterations without meeting the %s tolerance and --floater-limit %g; "
                         "see %s/genesis.log\n" % (a.max_iter, a.servo, a.floater_limit, out))
        return 3
    if residual > a.residual_limit:
        sys.stderr.write("softbond sample: warning: the residual contact stress after bonding, "
                         "%.4g Pa, exceeds --residual-limit %.4g Pa; see %s/sample.json\n"
                         % (residual, a.residual_limit, out))
        return 4
    if broken > 0.01 * n_bonds:
        sys.stderr.write("softbond sample: warning: %d of %d bonds (more than 1 %%) broke while the "
                         "bonded specimen relaxed without walls: the locked-in stress (%.4g Pa) "
                         "pre-damages it; see %s/sample.json\n"
                         % (broken, n_bonds, doc["locked_in_stress_pa"], out))
        return 4
    return 0


def main(argv: List[str]) -> int:
    """`softbond sample`: the genesis of one specimen; returns the exit code (0, 3 or 4)."""
    a = parse_args(argv)
    t_start = time.time()
    out, work = fresh_work_dir(a.out)
    log = GenesisLog(os.path.join(out, "genesis.log"), t_start)
    log("make-sample " + " ".join(argv))
    vessel = Vessel(a)               # the specimen
    gvessel = Vessel(a, a.carve)     # the genesis vessel (wider with --carve)
    packing = initial_packing(a, gvessel, log)
    params, text, g = run_genesis(a, work, gvessel, packing, log)
    t_genesis = time.time() - t_start
    write_sample_data(a, work, out, vessel, log)
    bonds = run_bond_count(a, work, out, log)
    interior = 3.0 * a.rmax   # beyond the wall layer (about 2 mean diameters)
    meas = measure(read_data(os.path.join(out, "sample.data")), vessel, a.bond_gap,
                   a.contact_modulus, interior_offset=interior)
    relaxed = measure(read_data(os.path.join(work, "relaxed.data")), vessel, a.bond_gap,
                      a.contact_modulus, walls=False)
    doc = vessel_keys(a, vessel)
    doc.update(packing_keys(a, meas, g, text, bonds, params))
    doc["runtime_s"] = time.time() - t_start
    doc.update(network_keys(a, meas, relaxed, packing[0], bonds, interior))
    doc["genesis_runtime_s"] = t_genesis
    write_json(os.path.join(out, "sample.json"), doc)
    log_result(a, doc, log)
    log.close()
    shutil.copy(os.path.join(work, "log.genesis"), os.path.join(out, "liggghts_genesis.log"))
    return exit_code(a, doc, out)
