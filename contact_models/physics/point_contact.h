// Linear point contact (PFC "deformability" method), doc/model.md §2.
#pragma once

#include <algorithm>
#include <cmath>

#include "math_util.h"

namespace softbond {

struct PointStiffness {
  double kn_N_per_m;  // normal stiffness kn = A Ec / L [N/m]
  double ks_N_per_m;  // shear stiffness ks = kn / kappa [N/m]
};

// Spec section 2: kn = A Ec / L, A = pi r^2, ks = kn / kappa.
inline PointStiffness point_stiffness(double contact_radius_m, double length_m, double modulus_Pa,
                                      double stiffness_ratio) {
  const double area_m2 = kPi * contact_radius_m * contact_radius_m;  // A = pi r^2 [m^2]
  const double kn_N_per_m = area_m2 * modulus_Pa / length_m;         // kn = A Ec / L [N/m]
  return {kn_N_per_m, kn_N_per_m / stiffness_ratio};                 // ks = kn / kappa [N/m]
}

// Ball-ball: r = min(R1, R2), L = R1 + R2 (sum of radii, not the centre distance).
inline PointStiffness point_stiffness_ball_ball(double r1_m, double r2_m, double modulus_Pa,
                                                double stiffness_ratio) {
  return point_stiffness(std::min(r1_m, r2_m), r1_m + r2_m, modulus_Pa, stiffness_ratio);
}

// Ball-wall (PFC facet rule, doc/model.md §2): r = L = R, so kn = pi R Ec.
inline PointStiffness point_stiffness_ball_wall(double r_m, double modulus_Pa,
                                                double stiffness_ratio) {
  return point_stiffness(r_m, r_m, modulus_Pa, stiffness_ratio);
}

// F_n^l = kn max(0, overlap) [N], compression positive, no tension (doc/model.md §2).
inline double point_normal_force_N(double kn_N_per_m, double overlap_m) {
  return kn_N_per_m * std::max(0.0, overlap_m);
}

}  // namespace softbond
