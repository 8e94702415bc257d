// Elastic bond shear spring (PFC parallel bond, doc/model.md §6): Fb_s <- R(Fb_s) - ksbar A ds.
#pragma once

#include "math_util.h"

namespace softbond {

// Adds the increment -ks ds to the (already rotated) shear force on particle 2 [N]. The shear
// displacement of 2 relative to 1 [m] is projected onto the contact plane of unit normal n first,
// so Fb_s stays in the plane even if the caller passes a full relative displacement.
inline void bond_shear_increment(double shear_force_N[3], double ks_N_per_m,
                                 const double dshear_m[3], const double n[3]) {
  add_in_plane_spring_increment(shear_force_N, ks_N_per_m, dshear_m, n);
}

}  // namespace softbond
