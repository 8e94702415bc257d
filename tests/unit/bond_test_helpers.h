// Shared fixtures for the softbond unit tests: a Berea-like bond (Ma & Huang Table 1 order of
// magnitude) and kinematics builders in the canonical pair frame (n along +x unless stated).
#pragma once

#include "physics/bond_law.h"

namespace softbond_test {

constexpr double kRadius_m = 1.0e-3;        // R1 = R2 [m]
constexpr double kBondModulus_Pa = 10.0e9;  // Ebar [Pa]
constexpr double kKappaBar = 2.0;           // knbar / ksbar [-]
constexpr double kSigmaC_Pa = 20.0e6;       // sigma_c [Pa]
constexpr double kTauC_Pa = 40.0e6;         // tau_c [Pa]
constexpr double kD0_m = 2.0 * kRadius_m;   // installation distance [m]

inline softbond::BondConstants make_constants(double chi, double friction_angle_rad = 0.0,
                                              double r1_m = kRadius_m, double r2_m = kRadius_m) {
  return softbond::bond_constants(r1_m, r2_m, 1.0, kBondModulus_Pa, kKappaBar, 1.0, chi,
                                  friction_angle_rad);
}

inline softbond::BondHistory make_bond(double sigma_c_Pa = kSigmaC_Pa, double tau_c_Pa = kTauC_Pa,
                                       double d0_m = kD0_m) {
  softbond::BondHistory h{};
  const double ex[3] = {1.0, 0.0, 0.0};
  softbond::bond_install(h, d0_m, ex, sigma_c_Pa, tau_c_Pa);
  return h;
}

// Pure change of distance along +x, no shear or rotation increments.
inline softbond::BondKinematics at_stretch(double delta_m, double d0_m = kD0_m) {
  softbond::BondKinematics k{};
  k.normal[0] = 1.0;
  k.distance_m = d0_m + delta_m;
  return k;
}

// Full-featured law (moments, shear failure, softening), constant tau_c.
inline softbond::BondForces step(const softbond::BondConstants &c, softbond::BondHistory &h,
                                 const softbond::BondKinematics &k,
                                 softbond::Unloading rule = softbond::Unloading::Secant) {
  return softbond::bond_step<true, true, true, false>(c, h, k, rule);
}

inline double f_max_N(const softbond::BondConstants &c, double sigma_c_Pa = kSigmaC_Pa) {
  return sigma_c_Pa * c.area_m2;
}

inline double delta1_m(const softbond::BondConstants &c) { return f_max_N(c) / c.kn_N_per_m; }

inline double delta_c_m(const softbond::BondConstants &c) { return (1.0 + c.chi) * delta1_m(c); }

// Analytic envelope of Ma & Huang Fig. 1, written independently of normal_softening.h.
inline double analytic_envelope_N(const softbond::BondConstants &c, double delta_m) {
  const double d1 = delta1_m(c);
  if (delta_m <= d1) return c.kn_N_per_m * delta_m;
  if (c.chi == 0.0 || delta_m >= delta_c_m(c)) return 0.0;
  const double ku_N_per_m = c.kn_N_per_m / c.chi;  // k_u = k_l / chi (Ma & Huang Sec. 2)
  return f_max_N(c) - ku_N_per_m * (delta_m - d1);
}

}  // namespace softbond_test
