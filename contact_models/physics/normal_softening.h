// Normal bond component with linear displacement softening: Ma & Huang Fig. 1 / Eq. 3,
// doc/model.md §4, §5. Stretch delta is the neutral-plane stretch, tension positive;
// the returned force is tension positive (compression negative).
//
// Unloading inside the softening branch is not fixed by any source (doc/model.md §5):
//  - Secant (default): damage unloading to the origin, F = f_env(delta_max) delta / delta_max.
//    Energy is dissipated only on the envelope.
//  - Elastic: unloading with the elastic slope k_l to a plastic opening
//    delta_p = delta_max - f_env(delta_max) / k_l, F = k_l (delta - delta_p) for delta > delta_p.
//    For 0 <= delta <= delta_p the crack is open and slack: F = 0. For delta < 0 both rules
//    give the undamaged compression F = k_l delta, measured from the installed reference
//    distance (crack faces closed), so the two rules differ only in tension.
#pragma once

#include <algorithm>

namespace softbond {

enum class Unloading { Secant, Elastic };

// delta1 = F_max / k_l [m]: stretch at peak force (doc/model.md §4).
inline double softening_peak_stretch_m(double f_max_N, double kn_N_per_m) {
  return f_max_N / kn_N_per_m;
}

// delta_c = delta2 = F_max (1 + chi) / k_l [m]  (Ma & Huang Eq. 3).
inline double critical_stretch_m(double f_max_N, double kn_N_per_m, double chi) {
  return f_max_N * (1.0 + chi) / kn_N_per_m;
}

// Envelope f_env(delta) [N] (Ma & Huang Fig. 1): k_l delta up to delta1, linear softening
// F_max (delta_c - delta)/(delta_c - delta1) to zero at delta_c, zero beyond. For delta < 0 it
// returns the undamaged k_l delta. The softening branch is reached only when
// delta1 < delta < delta_c, so chi == 0 (delta_c == delta1) never divides by zero.
inline double normal_envelope_N(double delta_m, double f_max_N, double kn_N_per_m, double chi) {
  const double delta1_m = softening_peak_stretch_m(f_max_N, kn_N_per_m);
  const double delta_c_m = critical_stretch_m(f_max_N, kn_N_per_m, chi);
  if (delta_m <= delta1_m) return kn_N_per_m * delta_m;
  if (delta_m >= delta_c_m) return 0.0;
  return f_max_N * (delta_c_m - delta_m) / (delta_c_m - delta1_m);
}

struct NormalState {
  double delta_max_m;  // largest stretch reached [m]
  double plastic_m;    // plastic opening delta_p [m] (Elastic rule only, else 0)
  bool softened;       // delta_max > delta1
};

// Plastic opening delta_p = delta_max - f_env(delta_max)/k_l [m] of the Elastic rule (spec 4.5).
inline double plastic_opening_m(double delta_max_m, double f_max_N, double kn_N_per_m, double chi) {
  const double f_N = normal_envelope_N(delta_max_m, f_max_N, kn_N_per_m, chi);
  return std::max(0.0, delta_max_m - f_N / kn_N_per_m);
}

// Tension force on the unloading / reloading path 0 <= delta < delta_max [N] (spec 4.5).
inline double normal_unloading_force_N(double delta_m, double f_max_N, double kn_N_per_m,
                                       double chi, Unloading rule, const NormalState &s) {
  if (!s.softened) return kn_N_per_m * delta_m;
  if (rule == Unloading::Elastic) return std::max(0.0, kn_N_per_m * (delta_m - s.plastic_m));
  const double f_max_env_N = normal_envelope_N(s.delta_max_m, f_max_N, kn_N_per_m, chi);
  return f_max_env_N * delta_m / s.delta_max_m;
}

// Bond normal force Fb_n [N], tension positive; updates the history s (doc/model.md §4).
inline double normal_bond_force_N(double delta_n_m, double f_max_N, double kn_N_per_m, double chi,
                                  Unloading rule, NormalState &s) {
  if (delta_n_m < 0.0) return kn_N_per_m * delta_n_m;
  if (delta_n_m < s.delta_max_m) {
    return normal_unloading_force_N(delta_n_m, f_max_N, kn_N_per_m, chi, rule, s);
  }
  s.delta_max_m = delta_n_m;
  // A brittle bond (chi = 0) breaks at the peak without entering softening.
  s.softened = chi > 0.0 && delta_n_m > softening_peak_stretch_m(f_max_N, kn_N_per_m);
  const bool plastic = s.softened && rule == Unloading::Elastic;
  s.plastic_m = plastic ? plastic_opening_m(delta_n_m, f_max_N, kn_N_per_m, chi) : 0.0;
  return normal_envelope_N(delta_n_m, f_max_N, kn_N_per_m, chi);
}

// Work W = integral of f_env from 0 to delta_max [J] (Ma & Huang Fig. 1, doc/model.md §9).
// Exact: the envelope is piecewise linear. Equals 0.5 F_max delta_c for delta_max >= delta_c.
inline double softening_work_J(double delta_max_m, double f_max_N, double kn_N_per_m, double chi) {
  if (delta_max_m <= 0.0) return 0.0;
  const double delta1_m = softening_peak_stretch_m(f_max_N, kn_N_per_m);
  const double delta_c_m = critical_stretch_m(f_max_N, kn_N_per_m, chi);
  const double elastic_end_m = std::min(delta_max_m, delta1_m);
  const double elastic_J = 0.5 * kn_N_per_m * elastic_end_m * elastic_end_m;
  if (delta_max_m <= delta1_m) return elastic_J;
  const double soft_end_m = std::min(delta_max_m, delta_c_m);
  const double f_end_N = normal_envelope_N(soft_end_m, f_max_N, kn_N_per_m, chi);
  return elastic_J + 0.5 * (f_max_N + f_end_N) * (soft_end_m - delta1_m);  // trapezoid, exact
}

// Energy recoverable on unloading from delta_max to zero force [J]: the triangle under the
// unloading line, 0.5 f delta_max (Secant) or 0.5 f^2 / k_l (Elastic), f = f_env(delta_max).
inline double recoverable_normal_energy_J(double delta_max_m, double f_max_N, double kn_N_per_m,
                                          double chi, Unloading rule) {
  if (delta_max_m <= 0.0) return 0.0;
  const double f_N = normal_envelope_N(delta_max_m, f_max_N, kn_N_per_m, chi);
  if (rule == Unloading::Elastic) return 0.5 * f_N * f_N / kn_N_per_m;
  return 0.5 * f_N * delta_max_m;
}

// Softening work dissipated so far [J] = envelope work up to delta_max minus the recoverable
// energy (doc/model.md §9). Depends on delta_max only, so it never decreases on unloading; for a
// fully separated bond (delta_max >= delta_c) it equals 0.5 F_max delta_c.
inline double softening_dissipated_J(double delta_max_m, double f_max_N, double kn_N_per_m,
                                     double chi, Unloading rule) {
  const double work_J = softening_work_J(delta_max_m, f_max_N, kn_N_per_m, chi);
  const double back_J = recoverable_normal_energy_J(delta_max_m, f_max_N, kn_N_per_m, chi, rule);
  return std::max(0.0, work_J - back_J);
}

}  // namespace softbond
