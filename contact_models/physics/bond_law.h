// Combined per-step law of the displacement-softening parallel bond (Ma & Huang Sec. 2,
// doc/model.md §4, §7). Canonical pair frame: particle 1 = lower atom ID, 2 = higher,
// n = (x2 - x1)/|x2 - x1|. Every force and moment returned acts on particle 2; particle 1 gets
// the negatives (lever arms are the caller's business).
//
// Energy bookkeeping (doc/model.md §9): BondHistory::dissipated_J is the envelope work up to
// delta_max minus the energy recoverable on the current unloading line (see
// softening_dissipated_J). It is a function of delta_max only. At failure BondBreakInfo gives
// it together with released_J, the elastic energy left in the normal, shear, bending and
// twisting springs, evaluated with the values of the breaking step. For a pure-stretch break
// dissipated_J + released_J = 0.5 F_max delta_c exactly (a step that overshoots delta_c finds
// zero force on the envelope and books everything as dissipated).
#pragma once

#include "bond_energy.h"
#include "bond_failure.h"
#include "bond_history.h"
#include "bond_moments.h"
#include "bond_section.h"
#include "bond_shear.h"
#include "frame_projection.h"
#include "frame_rotation.h"
#include "math_util.h"
#include "normal_softening.h"

namespace softbond {

struct BondKinematics {
  double normal[3];      // current unit normal n = (x2 - x1)/|x2 - x1| [-], |n| = 1 required
  double distance_m;     // current centre distance d [m]
  double dshear_m[3];    // shear displacement of 2 relative to 1 at the contact this step [m]
  double dtheta_rad[3];  // (w2 - w1) dt [rad]
  double spin_rad;       // ((w1 + w2)/2 . n) dt, spin of the contact plane this step [rad]
};

struct BondBreakInfo {
  double normal_force_N;   // Fb_n in the breaking step, tension positive [N]
  double shear_force_N;    // |Fb_s| [N]
  double bend_moment_Nm;   // |Mb| [N m]
  double twist_moment_Nm;  // Mt about n [N m]
  double delta_n_m;        // neutral-plane stretch [m]
  double theta_rad;        // |theta_bar| = |Mb| / (knbar I) [rad]
  bool softened;           // the softening branch had been entered
  double released_J;       // elastic energy in normal, shear, bending and twist springs [J]
  double dissipated_J;     // softening work dissipated before the break [J]
  bool both_criteria;      // Eq. 1 and Eq. 2 met in the same step (recorded as tensile)
};

struct BondForces {
  double normal_force_N;    // Fb_n, tension positive [N]
  double shear_force_N[3];  // Fb_s on particle 2 [N]
  double moment_Nm[3];      // Mt n + Mb on particle 2 [N m]
  double force_on_2_N[3];   // -Fb_n n + Fb_s [N]
  BondBreak broke;          // failure mode of this step (None if intact or not bonded)
  BondBreakInfo info;       // filled only when broke != None
};

// F_max = sigma_c A [N] (Ma & Huang Sec. 2).
inline double bond_max_force_N(const BondConstants &c, const BondHistory &h) {
  return h.sigma_c_Pa * c.area_m2;
}

// Normal force from the softening law; updates delta_max, plastic, softened, dissipated_J.
inline double bond_normal_update_N(const BondConstants &c, BondHistory &h, double delta_n_m,
                                   double chi, Unloading rule) {
  const double f_max_N = bond_max_force_N(c, h);
  NormalState s{h.delta_max_m, h.plastic_m, h.softened != 0.0};
  const double force_N = normal_bond_force_N(delta_n_m, f_max_N, c.kn_N_per_m, chi, rule, s);
  // Dissipation is a function of delta_max and zero on the elastic branch: update it only
  // when delta_max grows past the peak (softened, or a brittle bond's zero force at delta_c).
  if (s.delta_max_m > h.delta_max_m && (s.softened || force_N == 0.0))
    h.dissipated_J = softening_dissipated_J(s.delta_max_m, f_max_N, c.kn_N_per_m, chi, rule);
  h.delta_max_m = s.delta_max_m;
  h.plastic_m = s.plastic_m;
  h.softened = s.softened ? 1.0 : 0.0;
  return force_N;
}

// Normal force of bond h at the stretch delta_n without changing its history [N]: the force the
// step that left h there computed (output, energy sums).
inline double bond_normal_force_now_N(const BondConstants &c, const BondHistory &h,
                                      double delta_n_m, Unloading rule) {
  NormalState s{h.delta_max_m, h.plastic_m, h.softened != 0.0};
  return normal_bond_force_N(delta_n_m, bond_max_force_N(c, h), c.kn_N_per_m, c.chi, rule, s);
}

// Objective update of the stored in-plane vectors ('rotation exact|project').
enum class FrameUpdate { Exact, Project };

// Tilt + spin of the stored in-plane vectors to the current plane (doc/model.md §6), built
// once for both vectors: exact (one quaternion, frame_rotation.h) or the projection and
// rescaling of frame_projection.h. n and h.normal_old are unit vectors.
template <bool Moments, FrameUpdate Update = FrameUpdate::Exact>
inline void bond_rotate_history(BondHistory &h, const double n[3], double spin_rad) {
  if (Update == FrameUpdate::Project) {
    const PlaneProjection p = make_plane_projection(h.normal_old, n, spin_rad);
    apply_plane_projection(p, h.shear_force_N);
    if (Moments) apply_plane_projection(p, h.bend_moment_Nm);
    return;
  }
  const PlaneRotation r = make_plane_rotation(h.normal_old, n, spin_rad);
  apply_plane_rotation(r, h.shear_force_N);
  if (Moments) apply_plane_rotation(r, h.bend_moment_Nm);
}

// Twist and bending increments (doc/model.md §6); without Moments both stay zero.
template <bool Moments>
inline void bond_moment_update(const BondConstants &c, BondHistory &h, const BondKinematics &k,
                               const double n[3]) {
  if (!Moments) {
    h.twist_moment_Nm = 0.0;
    zero3(h.bend_moment_Nm);
    return;
  }
  h.twist_moment_Nm = bond_twist_update_Nm(h.twist_moment_Nm, c.twist_Nm_per_rad, k.dtheta_rad, n);
  bond_bend_increment(h.bend_moment_Nm, c.bend_Nm_per_rad, k.dtheta_rad, n);
}

// Ma & Huang Eq. 2, optionally with the PFC Coulomb strength tau_c - sigma tan(phi).
template <bool Coulomb>
inline bool shear_criterion_met(const BondConstants &c, const BondHistory &h,
                                double normal_force_N) {
  const double tau_Pa = shear_stress_Pa(norm3(h.shear_force_N), h.twist_moment_Nm, c.area_m2,
                                        c.radius_m, c.polar_m4, c.beta);
  const double strength_Pa =
      Coulomb ? shear_strength_Pa(h.tau_c_Pa, normal_force_N, c.area_m2, c.tan_phi, h.sigma_c_Pa)
              : h.tau_c_Pa;
  return tau_Pa >= strength_Pa;
}

// Ma & Huang Eq. 1 then Eq. 2; ties are Tensile (doc/model.md §7).
template <bool ShearFailure, bool Coulomb>
inline BondBreak bond_failure_mode(const BondConstants &c, const BondHistory &h, double delta_n_m,
                                   double theta_rad, double normal_force_N, double delta_c_m) {
  const bool tensile = tensile_failure(delta_n_m, theta_rad, c.radius_m, c.beta, delta_c_m);
  if (tensile || !ShearFailure) return classify_failure(tensile, false);
  return classify_failure(false, shear_criterion_met<Coulomb>(c, h, normal_force_N));
}

inline BondBreakInfo bond_break_info(const BondConstants &c, const BondHistory &h, double delta_n_m,
                                     double theta_rad, double normal_force_N) {
  BondBreakInfo info{};
  info.normal_force_N = normal_force_N;
  info.shear_force_N = norm3(h.shear_force_N);
  info.bend_moment_Nm = norm3(h.bend_moment_Nm);
  info.twist_moment_Nm = h.twist_moment_Nm;
  info.delta_n_m = delta_n_m;
  info.theta_rad = theta_rad;
  info.softened = h.softened != 0.0;
  info.released_J = bond_elastic_energy_J(c, h, delta_n_m, normal_force_N);
  info.dissipated_J = h.dissipated_J;
  return info;
}

// Marks the bond broken and zeroes its forces and moments (doc/model.md §7).
inline void bond_break(BondHistory &h, BondBreak mode) {
  h.state = mode == BondBreak::Tensile ? kStateBrokenTensile : kStateBrokenShear;
  zero3(h.shear_force_N);
  zero3(h.bend_moment_Nm);
  h.twist_moment_Nm = 0.0;
}

// Forces and moment on particle 2 from an intact bond.
inline void bond_fill_forces(const BondHistory &h, const double n[3], double normal_force_N,
                             BondForces &out) {
  out.normal_force_N = normal_force_N;
  copy3(h.shear_force_N, out.shear_force_N);
  copy3(h.bend_moment_Nm, out.moment_Nm);
  axpy3(h.twist_moment_Nm, n, out.moment_Nm);
  copy3(h.shear_force_N, out.force_on_2_N);
  axpy3(-normal_force_N, n, out.force_on_2_N);
}

inline void bond_zero_forces(BondForces &out) {
  out.normal_force_N = 0.0;
  zero3(out.shear_force_N);
  zero3(out.moment_Nm);
  zero3(out.force_on_2_N);
}

// One step of the bond law. Moments: bending/twist springs (else zero moments, theta = 0).
// ShearFailure: Eq. 2 is checked. Softening: chi from c (else chi = 0, the brittle PFC bond that
// breaks at F_max). Coulomb: shear strength tau_c - sigma tan(phi) instead of tau_c. Update:
// the objective rotation of the stored shear force and bending moment.
template <bool Moments, bool ShearFailure, bool Softening, bool Coulomb,
          FrameUpdate Update = FrameUpdate::Exact>
inline BondForces bond_step(const BondConstants &c, BondHistory &h, const BondKinematics &k,
                            Unloading rule) {
  BondForces out;
  out.broke = BondBreak::None;
  if (!bond_is_active(h)) {
    bond_zero_forces(out);
    return out;
  }
  const double *n = k.normal;  // unit by contract (BondKinematics)
  bond_rotate_history<Moments, Update>(h, n, k.spin_rad);
  copy3(n, h.normal_old);
  const double chi = Softening ? c.chi : 0.0;
  const double delta_n_m = k.distance_m - h.ref_distance_m;
  const double force_N = bond_normal_update_N(c, h, delta_n_m, chi, rule);
  bond_shear_increment(h.shear_force_N, c.ks_N_per_m, k.dshear_m, n);
  bond_moment_update<Moments>(c, h, k, n);
  const double theta_rad = bend_angle_rad(h.bend_moment_Nm, c.bend_Nm_per_rad);
  const double delta_c_m = critical_stretch_m(bond_max_force_N(c, h), c.kn_N_per_m, chi);
  out.broke =
      bond_failure_mode<ShearFailure, Coulomb>(c, h, delta_n_m, theta_rad, force_N, delta_c_m);
  if (out.broke == BondBreak::None) {
    bond_fill_forces(h, n, force_N, out);
    return out;
  }
  bond_zero_forces(out);  // a broken bond carries nothing from this step on (doc/model.md §7)
  out.info = bond_break_info(c, h, delta_n_m, theta_rad, force_N);
  out.info.both_criteria = ShearFailure && out.broke == BondBreak::Tensile &&
                           shear_criterion_met<Coulomb>(c, h, force_N);
  bond_break(h, out.broke);
  return out;
}

}  // namespace softbond
