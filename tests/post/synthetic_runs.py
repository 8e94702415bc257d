"""Synthetic run directories with answers known in closed form.

The curve is piecewise linear in strain, sampled every 2e-4 with every
breakpoint on a sample, so linear interpolation between rows is exact:

  strain   0 -> 0.001   stress 0  -> 10 MPa   (seating, 10 GPa)
  strain   0.001->0.0034 stress 10 -> 58 MPa  (elastic, 20 GPa)
  strain   0.0034->0.006 stress 58 -> 100 MPa (hardening)
  strain   0.006->0.0076 stress 100 -> 36 MPa (softening, -40 GPa)

Known answers (stress scale 1):
  peak 100 MPa at strain 0.006, row 30, step 30000 (step = 1000 * row)
  50 % of peak = 50 MPa at strain 0.003  -> secant E = 50e6/0.003 Pa
  20-50 % rows all lie on the 20 GPa segment -> fitted E = 20 GPa
  80 % post-peak = 80 MPa at strain 0.0065, between rows 32 and 33;
  cracks are counted up to row 33, step 33000
  lateral strain: slope 0.1 on the seating segment, 0.25 on the elastic one
  -> secant nu at 50 % = (1e-4 + 0.25*0.002)/0.003 = 0.2, fitted nu = 0.25

Other tests reuse the same curve (write_run's test argument):
  triaxial:  the curve is the deviator q; stress_axial_pa = q + SIGMA3_PA.
             The 20-50 % fit (20 GPa line through 10 MPa at 0.001) reaches
             q = 0 at the seating strain 0.0005, so the corrected secant is
             50 MPa / (0.003 - 0.0005) = 20 GPa and the corrected nu is
             (6e-4 - 0.5e-4) / 0.0025 = 0.22.
  extension: stress_axial_pa = curve - SIGMA1_PA (it rises from -sigma1), so
             sigma3 at failure = -(100 - 20) MPa; the 80 % point of the
             80 MPa peak (64 MPa) lies on the softening segment at strain
             0.006 + 16/40000 = 0.0064.
  brazilian: sigma_t = 0.1 * curve, load_n = sigma_t * pi * D * t / 2.
"""

import json
import os
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
POST = os.path.join(REPO, "post")
TOOLKIT = os.path.join(REPO, "bin", "softbond")

STRAIN_BREAKS = [0.0, 0.001, 0.0034, 0.006, 0.0076]
STRESS_BREAKS_MPA = [0.0, 10.0, 58.0, 100.0, 36.0]
LATERAL_BREAKS = [0.0, 1e-4, 1e-4 + 0.25 * 0.0024,
                  1e-4 + 0.25 * 0.0024 + 0.4 * 0.0026,
                  1e-4 + 0.25 * 0.0024 + 0.4 * 0.0026 + 1.0 * 0.0016]
STRAIN_SPACING = 2e-4
STEPS_PER_ROW = 1000

PEAK_MPA = 100.0
PEAK_STRAIN = 0.006
PEAK_STEP = 30000
STRAIN_80 = 0.0065
STEP_80 = 33000
YOUNG_SECANT_GPA = 50e6 / 0.003 / 1e9
YOUNG_FIT_GPA = 20.0
POISSON_SECANT = 0.2
POISSON_FIT = 0.25

# (step, mode): peak counts 3 tensile + 1 shear, 80 % counts 4 + 3.
CRACK_EVENTS = [(10000, 1), (20000, 1), (25000, 2), (30000, 1),
                (31000, 1), (32000, 2), (33000, 2),
                (33001, 2), (40000, 1)]
N_TENSILE_PEAK, N_SHEAR_PEAK = 3, 1
N_TENSILE_80, N_SHEAR_80 = 4, 3
ETA_PEAK = 25.0
ETA_80 = 300.0 / 7.0

SIGMA3_PA = 5e6
SIGMA1_PA = 20e6
TRIAXIAL_YOUNG_GPA = 20.0
TRIAXIAL_SEATING_STRAIN = 0.0005
TRIAXIAL_POISSON = 0.22
EXTENSION_SIGMA3_MPA = -80.0
EXTENSION_STRAIN_80 = 0.0064
DISC_DIAMETER_M = 0.05
DISC_THICKNESS_M = 0.025
BTS_MPA = 10.0

CRACK_HEADER = ("step,time_s,id1,id2,mode,x_m,y_m,z_m,nx,ny,nz,radius_m,"
                "fn_N,fs_N,mb_Nm,mt_Nm,delta_n_m,theta_rad,softened,"
                "released_J,dissipated_J")


def curve_columns(stress_scale=1.0, lateral_sign=1.0):
    """Dictionary of curve columns; stress in Pa."""
    rows = int(round(STRAIN_BREAKS[-1] / STRAIN_SPACING)) + 1
    strain = np.arange(rows) * STRAIN_SPACING
    stress = np.interp(strain, STRAIN_BREAKS, STRESS_BREAKS_MPA) * 1e6
    lateral = np.interp(strain, STRAIN_BREAKS, LATERAL_BREAKS) * lateral_sign
    step = np.arange(rows) * STEPS_PER_ROW
    return {"step": step, "time_s": step * 1e-8, "strain_axial": strain,
            "stress_axial_pa": stress * stress_scale,
            "strain_lateral": lateral}


def normal_at_angle(alpha_deg, azimuth_deg=30.0):
    """Unit normal whose angle to the horizontal plane is alpha_deg."""
    alpha, azimuth = np.radians(alpha_deg), np.radians(azimuth_deg)
    return (np.cos(alpha) * np.cos(azimuth), np.cos(alpha) * np.sin(azimuth),
            np.sin(alpha))


def crack_line(step, mode, normal, index, extra=(), position=(0.0, 0.0, 0.0)):
    nx, ny, nz = normal
    x, y, z = (float(c) for c in position)
    values = [step, step * 1e-8, index, index + 1000, mode, x, y, z,
              nx, ny, nz, 5e-4, 1.0, 0.5, 0.0, 0.0, 1e-7, 0.0, 0, 1e-6,
              0.0] + list(extra)
    return ",".join(repr(float(v)) if isinstance(v, float) else str(v)
                    for v in values)


def test_columns(columns, test):
    """Add or change the columns a test's scene writes (module docstring)."""
    stress = columns["stress_axial_pa"]
    if test == "triaxial":
        columns["stress_deviatoric_pa"] = stress.copy()
        columns["stress_axial_pa"] = stress + SIGMA3_PA
        columns["stress_lateral_pa"] = np.full_like(stress, SIGMA3_PA)
    elif test == "extension":
        columns["stress_axial_pa"] = stress - SIGMA1_PA
        columns["sigma_axial_pa"] = SIGMA1_PA - stress
    elif test == "brazilian":
        columns["stress_axial_pa"] = 0.1 * stress
        columns["load_n"] = 0.1 * stress * np.pi * DISC_DIAMETER_M * \
            DISC_THICKNESS_M / 2
    return columns


def write_curve(run_dir, columns, with_lateral=True, comment_line=False):
    """comment_line: a '#' line after the header, as older scenes wrote."""
    names = [n for n in columns if n != "strain_lateral" or with_lateral]
    names = names[::-1]
    with open(os.path.join(run_dir, "stress_strain.csv"), "w") as handle:
        handle.write(",".join(names) + "\n")
        if comment_line:
            handle.write("# Fix print output for fix out\n")
        for k in range(len(columns["step"])):
            handle.write(",".join(repr(float(columns[n][k])) for n in names)
                         + "\n")


def write_cracks(run_dir, events, angles_deg=None, bending=None,
                 positions=None):
    """events: (step, mode); angles_deg: normal angle of each (default 0);
    bending: bending_share of each (no such column when None); positions:
    (x, y, z) of each in m (default the origin)."""
    angles_deg = angles_deg or [0.0] * len(events)
    positions = positions or [(0.0, 0.0, 0.0)] * len(events)
    header = CRACK_HEADER + ("" if bending is None else ",bending_share")
    with open(os.path.join(run_dir, "cracks.csv"), "w") as handle:
        handle.write(header + "\n")
        for k, ((step, mode), angle) in enumerate(zip(events, angles_deg)):
            extra = () if bending is None else (float(bending[k]),)
            handle.write(crack_line(step, mode, normal_at_angle(angle), k,
                                    extra, positions[k]) + "\n")


def write_run(run_dir, test="ucs", chi=6.67, tau_over_sigma=10.0,
              stress_scale=1.0, events=CRACK_EVENTS, angles_deg=None,
              with_lateral=True, bending=None, comment_line=False,
              positions=None):
    os.makedirs(run_dir, exist_ok=True)
    with open(os.path.join(run_dir, "test.json"), "w") as handle:
        json.dump(test_json(test, chi, tau_over_sigma), handle)
    lateral_sign = -1.0 if test in ("uts", "extension") else 1.0
    columns = test_columns(curve_columns(stress_scale, lateral_sign), test)
    write_curve(run_dir, columns, with_lateral, comment_line)
    write_cracks(run_dir, events, angles_deg, bending, positions)
    return run_dir


def test_json(test, chi, tau_over_sigma):
    content = {"test": test, "diameter_m": 0.05, "height_m": 0.1,
               "chi": chi, "tau_over_sigma": tau_over_sigma}
    if test == "triaxial":
        content["confining_pa"] = SIGMA3_PA
    elif test == "extension":
        content["confining_pa"] = SIGMA1_PA
    elif test == "brazilian":
        content.update(diameter_m=DISC_DIAMETER_M,
                       thickness_m=DISC_THICKNESS_M)
        del content["height_m"]
    return content
