// The crack record's columns: the one declaration of their names, units and meanings, in the
// order of fix softbond/cracks' table (cracks.csv). The CSV header and rows, the VTK point
// arrays of the crack frames, post/softbond/analysis.py (which reads this table from this file:
// one entry per column, the four strings and the kind on the entry's first lines, no quotes
// inside a string) and the column table of doc/fix_softbond_cracks.md all come from it.
// No LIGGGHTS here.
#pragma once

#include <array>

#include "physics/bending_share.h"
#include "softbond_records.h"

namespace softbond {

enum CrackColumnKind { kInteger, kReal };

struct CrackColumn {
  const char *name;      // CSV column
  const char *unit;      // SI unit, "-" for a number without one
  const char *meaning;   // what it holds
  CrackColumnKind kind;  // printed as an integer or with %.12g
  const char *vtk;       // point array of the VTK crack frames ("" if none); consecutive
                         // columns of one name form its components
  double (*value)(const BreakEvent &e);
};

// clang-format off
inline constexpr std::array<CrackColumn, 26> kCrackColumns = {{
    {"step", "-", "time step of the break", kInteger, "step",
     [](const BreakEvent &e) { return double(e.step); }},
    {"time_s", "s", "simulation time of the break, continued across restarts", kReal, "",
     [](const BreakEvent &e) { return e.time_s; }},
    {"id1", "-", "lower atom ID of the bond", kInteger, "",
     [](const BreakEvent &e) { return double(e.id1); }},
    {"id2", "-", "higher atom ID of the bond", kInteger, "",
     [](const BreakEvent &e) { return double(e.id2); }},
    {"mode", "-", "1 tensile (Eq. 1, ties included), 2 shear (Eq. 2)", kInteger, "mode",
     [](const BreakEvent &e) { return double(e.mode); }},
    {"x_m", "m", "contact point x_c = x1 + (R1 + g/2) n, x", kReal, "",
     [](const BreakEvent &e) { return e.position_m[0]; }},
    {"y_m", "m", "contact point, y", kReal, "",
     [](const BreakEvent &e) { return e.position_m[1]; }},
    {"z_m", "m", "contact point, z", kReal, "",
     [](const BreakEvent &e) { return e.position_m[2]; }},
    {"nx", "-", "unit normal n from id1 to id2, x", kReal, "normal",
     [](const BreakEvent &e) { return e.normal[0]; }},
    {"ny", "-", "unit normal, y", kReal, "normal",
     [](const BreakEvent &e) { return e.normal[1]; }},
    {"nz", "-", "unit normal, z", kReal, "normal",
     [](const BreakEvent &e) { return e.normal[2]; }},
    {"radius_m", "m", "bond radius Rbar = lambda min(R1, R2)", kReal, "radius",
     [](const BreakEvent &e) { return e.radius_m; }},
    {"fn_N", "N", "bond normal force Fb_n in the breaking step, tension positive", kReal, "",
     [](const BreakEvent &e) { return e.info.normal_force_N; }},
    {"fs_N", "N", "bond shear force |Fb_s|", kReal, "",
     [](const BreakEvent &e) { return e.info.shear_force_N; }},
    {"mb_Nm", "N m", "bending moment |Mb|", kReal, "",
     [](const BreakEvent &e) { return e.info.bend_moment_Nm; }},
    {"mt_Nm", "N m", "twisting moment Mt about n, signed", kReal, "",
     [](const BreakEvent &e) { return e.info.twist_moment_Nm; }},
    {"delta_n_m", "m", "neutral-plane stretch delta_n = d - d0", kReal, "",
     [](const BreakEvent &e) { return e.info.delta_n_m; }},
    {"theta_rad", "rad", "bending rotation |theta| = |Mb|/(knbar I)", kReal, "",
     [](const BreakEvent &e) { return e.info.theta_rad; }},
    {"softened", "-", "1 if the bond had entered softening (delta_max > delta1), else 0", kInteger, "",
     [](const BreakEvent &e) { return double(e.info.softened); }},
    {"released_J", "J", "elastic energy of the bond springs at the break", kReal, "released_J",
     [](const BreakEvent &e) { return e.info.released_J; }},
    {"dissipated_J", "J", "softening work dissipated before the break", kReal, "",
     [](const BreakEvent &e) { return e.info.dissipated_J; }},
    {"sigma_c_Pa", "Pa", "this bond's normal strength", kReal, "",
     [](const BreakEvent &e) { return e.sigma_c_Pa; }},
    {"tau_c_Pa", "Pa", "this bond's shear strength", kReal, "",
     [](const BreakEvent &e) { return e.tau_c_Pa; }},
    {"both_criteria", "-", "1 if Eq. 2 was met in the breaking step too (a tie, recorded as tensile)", kInteger, "",
     [](const BreakEvent &e) { return double(e.info.both_criteria); }},
    {"bending_share", "-", "Rbar |theta| / (|delta_n| + Rbar |theta|) in [0, 1]: the bending term of Eq. 1 (without beta) over the sum of the magnitudes of its two terms; 0 when both are 0", kReal, "",
     [](const BreakEvent &e) { return bending_share(e.info.delta_n_m, e.radius_m, e.info.theta_rad); }},
    {"phase", "-", "0 before loading (bond installation, free relaxation, consolidation), 1 during the loading of fix softbond/labtest", kInteger, "",
     [](const BreakEvent &e) { return double(e.phase); }},
}};
// clang-format on

}  // namespace softbond
