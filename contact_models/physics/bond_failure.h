// Bond failure (micro-crack) criteria: Ma & Huang Eqs. 1 and 2, doc/model.md §7.
#pragma once

#include <algorithm>
#include <cmath>

namespace softbond {

enum class BondBreak { None, Tensile, Shear };

// delta_n + beta Rbar |theta| >= delta_c  (Ma & Huang Eq. 1, beta exposed per spec 5.1).
inline bool tensile_failure(double delta_n_m, double theta_bend_rad, double radius_m, double beta,
                            double delta_c_m) {
  return delta_n_m + beta * radius_m * std::abs(theta_bend_rad) >= delta_c_m;
}

// tau = |Fs|/A + beta |Mt| Rbar / J [Pa]  (Ma & Huang Eq. 2; PFC pbSMax carries beta).
inline double shear_stress_Pa(double shear_force_N, double twist_moment_Nm, double area_m2,
                              double radius_m, double polar_m4, double beta) {
  return std::abs(shear_force_N) / area_m2 + beta * std::abs(twist_moment_Nm) * radius_m / polar_m4;
}

// Largest normal stress of the section sigma = Fb_n/A + beta |Mb| Rbar/I [Pa], tension positive
// (PFC's parallel-bond normal stress).
inline double bond_normal_stress_Pa(double normal_force_N, double bend_moment_Nm, double area_m2,
                                    double radius_m, double inertia_m4, double beta) {
  return normal_force_N / area_m2 + beta * std::abs(bend_moment_Nm) * radius_m / inertia_m4;
}

// Shear strength [Pa] = tau_c - sigma tan(phi), sigma = min(Fb_n / A, sigma_c) tension
// positive: the average normal stress without the moment term (PFC pbShearStrength, spec 5.2).
// Tension lowers, compression raises the strength. tan_phi == 0 returns tau_c exactly
// (Ma & Huang Eq. 2 uses a constant tau_c). Not clamped at zero: a non-positive strength
// breaks the bond at once, as in PFC.
inline double shear_strength_Pa(double tau_c_Pa, double normal_force_N, double area_m2,
                                double tan_phi, double sigma_c_Pa) {
  if (tan_phi == 0.0) return tau_c_Pa;
  const double sigma_Pa = std::min(normal_force_N / area_m2, sigma_c_Pa);
  return tau_c_Pa - sigma_Pa * tan_phi;
}

// The same tests without a division, for the SIMD lanes of bond_batch.h: each is multiplied by
// positive stiffnesses or section properties (k_l, k_b, A, J > 0 for a bond of positive
// radius), so it decides as the forms above do up to rounding.
//
// Eq. 1 with theta = |Mb|/k_b and Eq. 3's delta_c = F_max (1 + chi)/k_l, times k_l k_b:
//   k_b (k_l delta_n) + beta Rbar k_l |Mb| >= k_b F_max (1 + chi).
inline bool tensile_failure_multiplied(double normal_force_N, double bend_moment_Nm,
                                       double kn_N_per_m, double kb_Nm_per_rad, double radius_m,
                                       double beta, double f_max_N, double chi) {
  return kb_Nm_per_rad * normal_force_N + beta * radius_m * kn_N_per_m * bend_moment_Nm >=
         kb_Nm_per_rad * f_max_N * (1.0 + chi);
}

// The shear strength times A [N]: tau_c A - min(Fb_n, F_max) tan(phi) (shear_strength_Pa).
inline double shear_strength_times_area_N(double tau_c_Pa, double normal_force_N, double area_m2,
                                          double tan_phi, double f_max_N) {
  return tau_c_Pa * area_m2 - (normal_force_N < f_max_N ? normal_force_N : f_max_N) * tan_phi;
}

// Eq. 2 times A J: |Fs| J + beta |Mt| Rbar A >= (strength A) J.
inline bool shear_failure_multiplied(double shear_force_N, double twist_moment_Nm, double area_m2,
                                     double radius_m, double polar_m4, double beta,
                                     double strength_times_area_N) {
  return shear_force_N * polar_m4 + beta * std::fabs(twist_moment_Nm) * radius_m * area_m2 >=
         strength_times_area_N * polar_m4;
}

// Failure mode; both criteria in the same step count as Tensile (doc/model.md §7).
inline BondBreak classify_failure(bool tensile, bool shear) {
  if (tensile) return BondBreak::Tensile;
  return shear ? BondBreak::Shear : BondBreak::None;
}

}  // namespace softbond
