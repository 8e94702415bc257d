// Critical time-step estimates (PFC style, doc/model.md §10): dt = sqrt(m / K) per body.
#pragma once

#include <cmath>

namespace softbond {

// dt_t = sqrt(m / K) [s], K = sum of translational contact + bond stiffnesses [N/m];
// +inf when nothing is attached (K <= 0).
inline double critical_timestep_translational_s(double mass_kg, double stiffness_sum_N_per_m) {
  if (!(stiffness_sum_N_per_m > 0.0)) return HUGE_VAL;
  return std::sqrt(mass_kg / stiffness_sum_N_per_m);
}

// dt_r = sqrt(I / K_r) [s], K_r = sum of rotational bond stiffnesses [N m/rad]; +inf if K_r <= 0.
inline double critical_timestep_rotational_s(double inertia_kgm2,
                                             double rot_stiffness_sum_Nm_per_rad) {
  if (!(rot_stiffness_sum_Nm_per_rad > 0.0)) return HUGE_VAL;
  return std::sqrt(inertia_kgm2 / rot_stiffness_sum_Nm_per_rad);
}

}  // namespace softbond
