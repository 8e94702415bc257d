"""Tests for post/render-cracks (ParaView crack rendering).

Run from the repository root:
    /usr/bin/python3 -m unittest discover -s tests/post -p 'test_*.py'

The synthetic run directories are written here as plain VTK XML / legacy VTK
ASCII text (no vtk module needed) and the PNGs are decoded with a small
zlib+struct PNG reader (no numpy needed).  The rendering tests need pvbatch
and are skipped without it.
"""

import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LAUNCHER = os.path.join(REPO, "post", "render-cracks")
from softbond.paraview import crack_common  # pure-python part only

HAVE_PVBATCH = shutil.which("pvbatch") is not None

# --------------------------------------------------------------------------
# synthetic run directory
# --------------------------------------------------------------------------

R_PART = 0.5e-3        # particle radius [m]
R_BOND = 0.4e-3        # crack disc radius [m]


def _fmt(values):
    return " ".join(repr(float(v)) if isinstance(v, float) else str(v) for v in values)


def write_crack_vtp(path, cracks, with_verts=True, step_type="Int64"):
    """cracks: list of dicts with pos (3), normal (3), mode, radius, step."""
    n = len(cracks)
    pos = [c for k in cracks for c in k["pos"]]
    nrm = [c for k in cracks for c in k["normal"]]
    lines = [
        '<?xml version="1.0"?>',
        '<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">',
        '<PolyData>',
        '<Piece NumberOfPoints="%d" NumberOfVerts="%d" NumberOfLines="0" '
        'NumberOfStrips="0" NumberOfPolys="0">' % (n, n if with_verts else 0),
        '<PointData Scalars="mode">',
        '<DataArray type="Int32" Name="mode" format="ascii">%s</DataArray>'
        % _fmt(k["mode"] for k in cracks),
        '<DataArray type="Float64" Name="normal" NumberOfComponents="3" '
        'format="ascii">%s</DataArray>' % _fmt(nrm),
        '<DataArray type="Float64" Name="radius" format="ascii">%s</DataArray>'
        % _fmt(float(k["radius"]) for k in cracks),
        '<DataArray type="%s" Name="step" format="ascii">%s</DataArray>'
        % (step_type, _fmt(k["step"] for k in cracks)),
        '</PointData>',
        '<Points>',
        '<DataArray type="Float64" NumberOfComponents="3" format="ascii">%s'
        '</DataArray>' % _fmt(pos),
        '</Points>',
    ]
    if with_verts:
        lines += [
            '<Verts>',
            '<DataArray type="Int64" Name="connectivity" format="ascii">%s'
            '</DataArray>' % _fmt(range(n)),
            '<DataArray type="Int64" Name="offsets" format="ascii">%s'
            '</DataArray>' % _fmt(range(1, n + 1)),
            '</Verts>',
        ]
    lines += ['</Piece>', '</PolyData>', '</VTKFile>', '']
    with open(path, "w") as f:
        f.write("\n".join(lines))


def write_pvd(path, entries):
    """entries: list of (timestep, file name relative to the pvd)."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             '<Collection>']
    lines += ['<DataSet timestep="%s" group="" part="0" file="%s"/>' % (t, f)
              for t, f in entries]
    lines += ['</Collection>', '</VTKFile>', '']
    with open(path, "w") as f:
        f.write("\n".join(lines))


def specimen_particles():
    """A small block of particles, x,z in [-4,4] mm, y in [-1,1] mm."""
    pts = []
    for i in range(9):
        for j in range(3):
            for k in range(9):
                pts.append(((i - 4) * 1e-3, (j - 1) * 1e-3, (k - 4) * 1e-3))
    return pts


def write_legacy_particles(path, pts, radius=R_PART):
    """Legacy ASCII VTK POLYDATA like LIGGGHTS 'dump custom/vtk'."""
    n = len(pts)
    out = ["# vtk DataFile Version 2.0", "LIGGGHTS mesh/VTK export", "ASCII",
           "DATASET POLYDATA", "POINTS %d float" % n]
    out += ["%g %g %g" % p for p in pts]
    out += ["VERTICES %d %d" % (n, 2 * n)]
    out += ["1 %d" % i for i in range(n)]
    out += ["POINT_DATA %d" % n, "VECTORS v float"]
    out += ["0 0 0" for _ in range(n)]
    out += ["SCALARS radius float 1", "LOOKUP_TABLE default"]
    out += ["%g" % radius for _ in range(n)]
    out += ["SCALARS id int 1", "LOOKUP_TABLE default"]
    out += ["%d" % (i + 1) for i in range(n)]
    out += ["SCALARS type int 1", "LOOKUP_TABLE default"]
    out += ["1" for _ in range(n)]
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def tensile_cracks(step=1000):
    # Left half of the specimen (x < 0), normals facing the front camera
    # (mostly along y) so the discs are seen nearly face-on in --view front.
    return [dict(pos=(x * 1e-3, 0.0, z * 1e-3), normal=n, mode=1,
                 radius=R_BOND, step=step)
            for (x, z, n) in [(-3.0, -2.5, (0.0, 1.0, 0.0)),
                              (-2.0, 0.0, (0.0, 0.8, 0.6)),
                              (-3.0, 2.5, (0.6, 0.8, 0.0)),
                              (-1.5, 2.0, (0.0, 1.0, 0.0))]]


def shear_cracks(step=2000):
    # Right half of the specimen (x > 0).
    return [dict(pos=(x * 1e-3, 0.0, z * 1e-3), normal=n, mode=2,
                 radius=R_BOND, step=step)
            for (x, z, n) in [(3.0, -2.5, (0.0, 1.0, 0.0)),
                              (2.0, 0.0, (0.0, 0.8, -0.6)),
                              (3.0, 2.5, (-0.6, 0.8, 0.0))]]


def make_run_dir(root, with_shear=True, with_particles=True):
    """Crack series: step 0 (no cracks, no Verts element), 1000 (tensile),
    2000 (tensile + shear, unless with_shear is False)."""
    os.makedirs(root)
    t = tensile_cracks(1000)
    s = shear_cracks(2000) if with_shear else []
    write_crack_vtp(os.path.join(root, "cracks_000000.vtp"), [], with_verts=False)
    write_crack_vtp(os.path.join(root, "cracks_001000.vtp"), t, step_type="Int32")
    write_crack_vtp(os.path.join(root, "cracks_002000.vtp"), t + s)
    # timestep = simulated time in s, as fix softbond/cracks writes it
    # (dt = 1e-7 s); the step comes from the file name.
    write_pvd(os.path.join(root, "cracks.pvd"),
              [(0.0, "cracks_000000.vtp"), (1e-4, "cracks_001000.vtp"),
               (2e-4, "cracks_002000.vtp")])
    if with_particles:
        pdir = os.path.join(root, "particles")
        os.makedirs(pdir)
        for st in (0, 1000, 2000):
            write_legacy_particles(os.path.join(pdir, "particles_%d.vtk" % st),
                                   specimen_particles())
    return root


# --------------------------------------------------------------------------
# PNG decoding (8-bit RGB/RGBA/grey, non-interlaced) with zlib + struct
# --------------------------------------------------------------------------

def read_png(path):
    """Return (width, height, rows) with rows[y][x] = (r, g, b)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, hdr = 8, [], None
    while pos < len(data):
        length, ctype = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if ctype == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", chunk)
        elif ctype == b"IDAT":
            idat.append(chunk)
        elif ctype == b"IEND":
            break
    w, h, depth, color, _, _, interlace = hdr
    if depth != 8 or interlace != 0 or color not in (0, 2, 4, 6):
        raise ValueError("unsupported PNG format %r" % (hdr,))
    bpp = {0: 1, 2: 3, 4: 2, 6: 4}[color]
    raw = zlib.decompress(b"".join(idat))
    stride = w * bpp
    prev = bytearray(stride)
    rows = []
    i = 0
    for _ in range(h):
        ftype = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        if ftype == 1:
            for x in range(bpp, stride):
                line[x] = (line[x] + line[x - bpp]) & 255
        elif ftype == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 255
        elif ftype == 3:
            for x in range(stride):
                left = line[x - bpp] if x >= bpp else 0
                line[x] = (line[x] + ((left + prev[x]) >> 1)) & 255
        elif ftype == 4:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                line[x] = (line[x] + pr) & 255
        elif ftype != 0:
            raise ValueError("bad PNG filter %d" % ftype)
        prev = line
        if color in (0, 4):
            rows.append([(line[x], line[x], line[x]) for x in range(0, stride, bpp)])
        else:
            rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
    return w, h, rows


# Colour classes.  Tensile discs are drawn (0,0,1) and shear (0,0.7,0); the
# headlight (ambient 0.3 + diffuse 0.7 * cos) darkens discs seen obliquely,
# and the particles in front (light grey, opacity <= 0.1, a few layers)
# lift r,g,b by up to ~0.1*200 per layer.  So a "clearly blue"
# pixel is required to have b >= 100 (well above dark/shaded grey) and r,g
# <= 90 (white/grey background pixels have r = g = b >= ~150), and b must
# dominate both other channels by 1.5x (rules out grey and anti-aliased
# mixtures of blue with white).  Same idea for green with the roles swapped
# (shear green is only 0.7 intensity, hence the lower g >= 80 bound).
def is_blue(p):
    r, g, b = p
    return b >= 100 and r <= 90 and g <= 90 and b >= 1.5 * max(r, g, 1)


def is_green(p):
    r, g, b = p
    return g >= 80 and r <= 90 and b <= 90 and g >= 1.5 * max(r, b, 1)


def is_background(p):
    # Pure white background; allow 3 levels of jitter for anti-aliasing.
    return min(p) >= 252


def pixels(rows):
    for y, row in enumerate(rows):
        for x, p in enumerate(row):
            yield x, y, p


@unittest.skipUnless(HAVE_PVBATCH, "pvbatch (ParaView) not installed")
class RenderCracksTest(unittest.TestCase):
    W, H = 640, 480

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="test_render_cracks_")
        cls.mixed = make_run_dir(os.path.join(cls.tmp, "mixed"))
        cls.tensile = make_run_dir(os.path.join(cls.tmp, "tensile"), with_shear=False)
        cls.bare = make_run_dir(os.path.join(cls.tmp, "bare"), with_particles=False)

    @classmethod
    def tearDownClass(cls):
        if os.environ.get("KEEP_RENDER_TEST_OUTPUT"):
            sys.stderr.write("\nkept %s\n" % cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def render(self, run_dir, name, *extra):
        out = os.path.join(self.tmp, name)
        cmd = [LAUNCHER, run_dir, out, "--size", "%dx%d" % (self.W, self.H)] + list(extra)
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, timeout=300)
        self.assertEqual(p.returncode, 0, "%s failed:\n%s" % (cmd, p.stdout))
        self.assertTrue(os.path.isfile(out), p.stdout)
        w, h, rows = read_png(out)
        self.assertEqual((w, h), (self.W, self.H))
        return rows, p.stdout

    def assert_not_blank(self, rows):
        colours = set()
        non_bg = 0
        for _, _, p in pixels(rows):
            colours.add(p)
            non_bg += not is_background(p)
        # Shaded discs + translucent spheres + anti-aliased text give
        # hundreds of distinct colours; a failed/blank render gives 1-2.
        self.assertGreater(len(colours), 50)
        # The specimen fills a good part of the frame; >2% of the pixels
        # must differ from the white background.
        self.assertGreater(non_bg, 0.02 * self.W * self.H)

    def test_mixed_front_positions(self):
        # No legend here, so every blue/green pixel comes from a crack disc.
        rows, _ = self.render(self.mixed, "mixed_front.png", "--view", "front",
                              "--no-legend")
        self.assert_not_blank(rows)
        blue = [(x, y) for x, y, p in pixels(rows) if is_blue(p)]
        green = [(x, y) for x, y, p in pixels(rows) if is_green(p)]
        # 4 tensile / 3 shear discs of radius 0.4 mm in a ~9 mm wide frame
        # are each ~20+ px across; 200 px is a safe lower bound per mode.
        self.assertGreater(len(blue), 200)
        self.assertGreater(len(green), 200)
        # Tensile cracks are at x < 0 (left half in the front view), shear
        # at x > 0 (right half).  Allow 2% stray pixels for anti-aliasing.
        left_blue = sum(1 for x, _ in blue if x < self.W / 2)
        right_green = sum(1 for x, _ in green if x > self.W / 2)
        self.assertGreater(left_blue, 0.98 * len(blue))
        self.assertGreater(right_green, 0.98 * len(green))

    def in_scene(self, x):
        # The legend sits in the upper right corner (its swatches are blue
        # and green too); the specimen is centred.  Counting only pixels in
        # the left 80% of the width keeps legend pixels out of the counts.
        return x < 0.8 * self.W

    def count(self, rows, pred, scene_only=True):
        return sum(1 for x, _, p in pixels(rows)
                   if pred(p) and (not scene_only or self.in_scene(x)))

    def test_mixed_iso_with_legend(self):
        rows, out = self.render(self.mixed, "mixed_iso.png", "--last")
        self.assert_not_blank(rows)
        # Discs seen obliquely are smaller than in the front view (one is
        # almost edge-on), so the bound is lower: 100 px per mode.
        self.assertGreater(self.count(rows, is_blue), 100)
        self.assertGreater(self.count(rows, is_green), 100)
        # ... and the legend has a blue and a green swatch.
        self.assertGreater(self.count(rows, is_blue, False), self.count(rows, is_blue))
        self.assertGreater(self.count(rows, is_green, False), self.count(rows, is_green))
        self.assertIn("tensile: 4, shear: 3", out)

    def test_tensile_only(self):
        rows, out = self.render(self.tensile, "tensile.png")
        self.assert_not_blank(rows)
        self.assertGreater(self.count(rows, is_blue), 100)
        # No shear cracks: not a single green pixel anywhere (the legend
        # lists only the modes present, and nothing else is drawn green).
        self.assertEqual(self.count(rows, is_green, False), 0)
        self.assertIn("tensile: 4, shear: 0", out)

    def test_step_selection(self):
        # Step 1000 of the mixed run holds only the tensile cracks.
        rows, out = self.render(self.mixed, "step1000.png", "--step", "1000",
                                "--view", "front")
        self.assertGreater(self.count(rows, is_blue), 100)
        self.assertEqual(self.count(rows, is_green, False), 0)
        self.assertIn("tensile: 4, shear: 0", out)
        # Step 1500 has no file: the step-2000 file is filtered by 'step'.
        _, out = self.render(self.mixed, "step1500.png", "--step", "1500")
        self.assertIn("step 1500 (tensile: 4, shear: 0)", out)

    def test_empty_crack_file(self):
        # Step 0: zero cracks (and no <Verts>) -> particles only, no colour.
        rows, out = self.render(self.mixed, "step0.png", "--step", "0")
        self.assert_not_blank(rows)
        self.assertEqual(self.count(rows, lambda p: is_blue(p) or is_green(p),
                                    False), 0)
        self.assertIn("tensile: 0, shear: 0", out)

    def test_without_particles(self):
        rows, out = self.render(self.bare, "bare.png", "--view", "front")
        # Without particles the camera fits the discs alone: they are large.
        self.assertGreater(self.count(rows, is_blue), 200)
        self.assertGreater(self.count(rows, is_green), 200)
        # no particles directory: no particle file is reported / drawn
        self.assertNotIn("render-cracks: particles", out)


class DiscoveryTest(unittest.TestCase):
    """Pure-python file discovery in post/softbond/paraview/crack_common.py."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="test_crack_common_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_series_from_pvd_and_glob(self):
        run = make_run_dir(os.path.join(self.tmp, "run"))
        s = crack_common.find_crack_series(run)
        self.assertEqual([x[0] for x in s], [0, 1000, 2000])
        os.remove(os.path.join(run, "cracks.pvd"))
        s = crack_common.find_crack_series(run)
        self.assertEqual([x[0] for x in s], [0, 1000, 2000])

    def test_closest_particles(self):
        run = make_run_dir(os.path.join(self.tmp, "run"))
        # a LIGGGHTS-style bounding box file must be ignored
        open(os.path.join(run, "particles", "particles_boundingBox_5.vtk"), "w").close()
        files = crack_common.find_particle_files(run)
        self.assertEqual([f[0] for f in files], [0, 1000, 2000])
        pick = crack_common.closest_particle_file
        self.assertTrue(pick(files, 1400).endswith("particles_1000.vtk"))
        self.assertTrue(pick(files, 1600).endswith("particles_2000.vtk"))
        self.assertTrue(pick(files, None).endswith("particles_2000.vtk"))
        self.assertIsNone(pick([], 5))

    def test_step_to_time(self):
        f = crack_common.step_to_time_mapper([(0, 0.0, "a"), (1000, 1e-3, "b")])
        self.assertAlmostEqual(f(500), 0.5e-3)
        self.assertAlmostEqual(f(2000), 2e-3)


if __name__ == "__main__":
    unittest.main()
