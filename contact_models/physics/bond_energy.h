// Elastic (recoverable) energy held by the bond springs (doc/model.md §9 diagnostics).
#pragma once

#include "bond_history.h"
#include "bond_section.h"
#include "math_util.h"

namespace softbond {

// 0.5 x^2 / k, or 0 for a zero stiffness (such a spring carries no load).
inline double spring_energy_J(double load, double stiffness) {
  return stiffness > 0.0 ? 0.5 * load * load / stiffness : 0.0;
}

// Normal spring [J]: 0.5 Fb_n (delta_n - delta_zero), delta_zero the stretch where the current
// unloading line reaches zero force: 0 for Secant and in compression, delta_p for the Elastic
// rule (plastic_m is 0 under the Secant rule).
inline double normal_spring_energy_J(const BondHistory &h, double delta_n_m,
                                     double normal_force_N) {
  const double zero_m = delta_n_m >= 0.0 ? h.plastic_m : 0.0;
  return 0.5 * normal_force_N * (delta_n_m - zero_m);
}

// Normal + shear + bending + twist spring energy [J]:
// 0.5 F (delta - delta_zero) + 0.5 |Fs|^2/(ksbar A) + 0.5 |Mb|^2/(knbar I) + 0.5 Mt^2/(ksbar J).
inline double bond_elastic_energy_J(const BondConstants &c, const BondHistory &h, double delta_n_m,
                                    double normal_force_N) {
  return normal_spring_energy_J(h, delta_n_m, normal_force_N) +
         spring_energy_J(norm3(h.shear_force_N), c.ks_N_per_m) +
         spring_energy_J(norm3(h.bend_moment_Nm), c.bend_Nm_per_rad) +
         spring_energy_J(h.twist_moment_Nm, c.twist_Nm_per_rad);
}

}  // namespace softbond
