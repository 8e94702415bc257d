// Elastic bond twisting and bending springs (PFC parallel bond, doc/model.md §6):
// Mt <- Mt - ksbar J dtheta_t,  Mb <- R(Mb) - knbar I dtheta_b,
// dtheta_t = dtheta . n, dtheta_b = dtheta - dtheta_t n, dtheta = (w2 - w1) dt.
#pragma once

#include "math_util.h"

namespace softbond {

// Twist increment about n [N m]; returns the new Mt.
inline double bond_twist_update_Nm(double twist_moment_Nm, double twist_Nm_per_rad,
                                   const double dtheta_rad[3], const double n[3]) {
  return twist_moment_Nm - twist_Nm_per_rad * dot3(dtheta_rad, n);
}

// Bending increment on the (already rotated) in-plane bending moment on particle 2 [N m].
inline void bond_bend_increment(double bend_moment_Nm[3], double bend_Nm_per_rad,
                                const double dtheta_rad[3], const double n[3]) {
  add_in_plane_spring_increment(bend_moment_Nm, bend_Nm_per_rad, dtheta_rad,
                                n);  // -knbar I dtheta_b
}

// |theta_bar| = |Mb| / (knbar I) [rad] (doc/model.md §7): bending stays elastic, so this
// is the accumulated, rotated bending angle. Zero when the bending stiffness is zero.
inline double bend_angle_rad(const double bend_moment_Nm[3], double bend_Nm_per_rad) {
  if (!(bend_Nm_per_rad > 0.0)) return 0.0;
  return norm3(bend_moment_Nm) / bend_Nm_per_rad;
}

}  // namespace softbond
