// Parallel-bond cross-section and stiffnesses (PFC "pb_deformability"), doc/model.md §3.
#pragma once

#include <algorithm>
#include <cmath>

#include "math_util.h"

namespace softbond {

struct BondConstants {
  double radius_m;          // Rbar = lambda min(R1, R2) [m]
  double area_m2;           // A = pi Rbar^2 [m^2]
  double inertia_m4;        // I = pi Rbar^4 / 4 [m^4]
  double polar_m4;          // J = 2 I [m^4]
  double kn_N_per_m;        // k_l = knbar A [N/m]
  double ks_N_per_m;        // ksbar A [N/m]
  double bend_Nm_per_rad;   // knbar I [N m/rad]
  double twist_Nm_per_rad;  // ksbar J [N m/rad]
  double beta;              // moment-contribution factor beta [-]
  double chi;               // softening coefficient chi = k_l / k_u [-] (Ma & Huang Sec. 2)
  double tan_phi;           // tan of the bond friction angle [-]
};

// Per-step form with the type-pair constants prepared once: 1/kappabar and tan(phi) given.
inline BondConstants bond_constants_prepared(double bond_radius_m, double length_m,
                                             double bond_modulus_Pa, double inv_stiffness_ratio,
                                             double beta, double chi, double tan_phi) {
  BondConstants c;
  c.radius_m = bond_radius_m;
  c.area_m2 = kPi * bond_radius_m * bond_radius_m;                     // A = pi Rbar^2 [m^2]
  c.inertia_m4 = 0.25 * c.area_m2 * bond_radius_m * bond_radius_m;     // I = pi Rbar^4/4 [m^4]
  c.polar_m4 = 2.0 * c.inertia_m4;                                     // J = 2 I [m^4]
  const double knbar_Pa_per_m = bond_modulus_Pa / length_m;            // knbar = Ebar / L [Pa/m]
  const double ksbar_Pa_per_m = knbar_Pa_per_m * inv_stiffness_ratio;  // ksbar = knbar/kappabar
  c.kn_N_per_m = knbar_Pa_per_m * c.area_m2;
  c.ks_N_per_m = ksbar_Pa_per_m * c.area_m2;
  c.bend_Nm_per_rad = knbar_Pa_per_m * c.inertia_m4;
  c.twist_Nm_per_rad = ksbar_Pa_per_m * c.polar_m4;
  c.beta = beta;
  c.chi = chi;
  c.tan_phi = tan_phi;
  return c;
}

// Section and stiffnesses of a bond of radius Rbar spanning length L (L = R1 + R2 ball-ball).
inline BondConstants bond_constants_from_section(double bond_radius_m, double length_m,
                                                 double bond_modulus_Pa,
                                                 double bond_stiffness_ratio, double beta,
                                                 double chi, double friction_angle_rad) {
  return bond_constants_prepared(bond_radius_m, length_m, bond_modulus_Pa,
                                 1.0 / bond_stiffness_ratio, beta, chi,
                                 std::tan(friction_angle_rad));
}

// Ball-ball bond: Rbar = lambda min(R1, R2), L = R1 + R2 (doc/model.md §3).
inline BondConstants bond_constants(double r1_m, double r2_m, double radius_multiplier,
                                    double bond_modulus_Pa, double bond_stiffness_ratio,
                                    double beta, double chi, double friction_angle_rad) {
  return bond_constants_from_section(radius_multiplier * std::min(r1_m, r2_m), r1_m + r2_m,
                                     bond_modulus_Pa, bond_stiffness_ratio, beta, chi,
                                     friction_angle_rad);
}

// Ball-facet bond: Rbar = lambda R, L = R (doc/model.md §3).
inline BondConstants bond_constants_ball_wall(double r_m, double radius_multiplier,
                                              double bond_modulus_Pa, double bond_stiffness_ratio,
                                              double beta, double chi, double friction_angle_rad) {
  return bond_constants_from_section(radius_multiplier * r_m, r_m, bond_modulus_Pa,
                                     bond_stiffness_ratio, beta, chi, friction_angle_rad);
}

}  // namespace softbond
