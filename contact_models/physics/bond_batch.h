// The elastic step of kBatchLanes bonds at once, so that the compiler computes the lanes in
// SIMD registers (doc/cohesion_softbond.md, "Batched elastic step"). It is bond_step() of
// bond_law.h restricted to the case that dominates every run: an intact, unsoftened bond that
// stays on the elastic branch (Ma & Huang Fig. 1, delta_n <= delta1), meets neither Eq. 1 nor
// Eq. 2, and, with the exact rotation, turns by less than the small-angle series' range and not
// by 180 degrees. A lane outside that case is flagged (elastic = 0) and its history is left as it
// was, for the caller to run the scalar bond_step() on it; so softening, breaks and their records
// have one implementation only. The pair frame and the loads are the functions of
// pair_kinematics.h, the section that of bond_section.h, the failure tests the division-free
// forms of Eqs. 1 and 2 in bond_failure.h, and the elastic branch delta_n <= F_max/k_l is tested
// as k_l delta_n <= F_max, so that a lane divides only to normalise n, to turn the frame and for
// k_l = Ebar A / L. The rotation, projection and springs are the formulas of
// frame_rotation.h, frame_projection.h, bond_shear.h and bond_moments.h on Vec3 in their order of
// operations, since GCC 12 does not vectorize the lane loop when it passes local double[3] arrays
// to those ("no vectype"); a lane therefore agrees with bond_step() up to floating-point
// contraction (test_bond_batch.cpp). The decision uses this step's roundings too: a bond within
// a few ulps of delta1, delta_c or its shear strength can soften or break one step later or
// earlier than in the scalar step, as with any change of summation order.
//
// The history is read from and written to the bond store's columns (bond_store.h) directly.
#pragma once

#include <cmath>

#include "bond_law.h"
#include "bond_store.h"
#include "math_util.h"
#include "pair_kinematics.h"

namespace softbond {

// What a batch gathers per lane from the particles, and what it returns per lane.
struct alignas(64) BondLanes {
  template <typename T>
  using Lanes = T[kBatchLanes];
  // Pair kinematics and radii.
  Lanes<double> d_m[3];        // x2 - x1 [m]
  Lanes<double> rsq_m2;        // |x2 - x1|^2 [m^2]
  Lanes<double> r1_m, r2_m;    // radii of particles 1 and 2 [m]
  Lanes<double> v1[3], v2[3];  // velocities [m/s]
  Lanes<double> w1[3], w2[3];  // angular velocities [rad/s]
  // Type-pair constants (BondPairParams).
  Lanes<double> modulus_Pa;  // Ebar_c [Pa]
  Lanes<double> inv_kappa;   // 1/kappabar [-]
  Lanes<double> lambda;      // bond radius multiplier [-]
  Lanes<double> beta;        // moment contribution factor [-]
  Lanes<double> chi;         // softening coefficient [-]
  Lanes<double> tan_phi;     // tan of the bond friction angle [-]
  // Outputs.
  Lanes<double> force_on_2_N[3];  // -Fb_n n + Fb_s on particle 2 [N]
  Lanes<double> torque_1_Nm[3];   // (x_c - x1) x F1 - M on particle 1 [N m]
  Lanes<double> torque_2_Nm[3];   // (x_c - x2) x F2 + M on particle 2 [N m]
  Lanes<long long> elastic;       // 1: updated here; 0: history untouched, run bond_step()
  // The history the step found, restored in the lanes that are not elastic.
  Lanes<double> old_delta_max_m, old_twist_moment_Nm;
  Lanes<double> old_shear_force_N[3], old_bend_moment_Nm[3], old_normal_old[3];

  // Lane l as a particle pair at rest: a unit bond (finite values for the padding lanes).
  void set_rest(int l) {
    for (int a = 0; a < 3; ++a) d_m[a][l] = v1[a][l] = v2[a][l] = w1[a][l] = w2[a][l] = 0.0;
    d_m[0][l] = rsq_m2[l] = 1.0;
    r1_m[l] = r2_m[l] = 0.25;
    modulus_Pa[l] = inv_kappa[l] = lambda[l] = 1.0;
    beta[l] = chi[l] = tan_phi[l] = 0.0;
  }
};

// The history columns of the bonds first .. first + kBatchLanes - 1 of a store.
struct BondColumns {
  const double *state, *softened, *ref_distance_m, *sigma_c_Pa, *tau_c_Pa;
  double *delta_max_m, *twist_moment_Nm;
  double *shear_force_N[3], *bend_moment_Nm[3], *normal_old[3];
};

inline BondColumns bond_columns(BondStore &s, int first) {
  auto col = [&](int k) { return s.column(k) + first; };
  return {col(field::kState),
          col(field::kSoftened),
          col(field::kRefDistance),
          col(field::kSigmaC),
          col(field::kTauC),
          col(field::kDeltaMax),
          col(field::kTwistMoment),
          {col(field::kShearForce), col(field::kShearForce + 1), col(field::kShearForce + 2)},
          {col(field::kBendMoment), col(field::kBendMoment + 1), col(field::kBendMoment + 2)},
          {col(field::kNormalOld), col(field::kNormalOld + 1), col(field::kNormalOld + 2)}};
}

namespace batch_detail {

template <typename Lanes3>
inline Vec3 lane(const Lanes3 &a, int l) {
  return {a[0][l], a[1][l], a[2][l]};
}
template <typename Lanes3>
inline void set_lane(Lanes3 &a, int l, const Vec3 &v) {
  a[0][l] = v.x;
  a[1][l] = v.y;
  a[2][l] = v.z;
}
// v - k (d - (d.n) n): add_in_plane_spring_increment of math_util.h.
inline Vec3 in_plane_spring(const Vec3 &v, double k, const Vec3 &d, const Vec3 &n) {
  const Vec3 d_in_plane = axpy(-dot(d, n), n, d);
  return axpy(-k, d_in_plane, v);
}
// apply_plane_rotation of frame_rotation.h.
inline Vec3 rotate(const Vec3 &v, const Vec3 &u, double w, double k, const Vec3 &n) {
  const double t0 = u.y * v.z - u.z * v.y, t1 = u.z * v.x - u.x * v.z, t2 = u.x * v.y - u.y * v.x;
  const double rx = v.x + k * (w * t0 + (u.y * t2 - u.z * t1));
  const double ry = v.y + k * (w * t1 + (u.z * t0 - u.x * t2));
  const double rz = v.z + k * (w * t2 + (u.x * t1 - u.y * t0));
  const double vn = n.x * rx + n.y * ry + n.z * rz;
  return {rx - vn * n.x, ry - vn * n.y, rz - vn * n.z};
}
// apply_plane_projection of frame_projection.h ('rotation project'); m = phi (n_old + n)/2.
inline Vec3 project(const Vec3 &v, const Vec3 &m, const Vec3 &n) {
  const double old2 = dot(v, v);
  const Vec3 s = {v.x + (m.y * v.z - m.z * v.y), v.y + (m.z * v.x - m.x * v.z),
                  v.z + (m.x * v.y - m.y * v.x)};
  const Vec3 p = axpy(-dot(s, n), n, s);
  const double new2 = dot(p, p);
  const double rescale = std::sqrt(old2 / new2);  // no branch: the lanes run together
  return scale(new2 > 0.0 ? rescale : 0.0, p);
}

}  // namespace batch_detail

// The history the batch found, back in every lane that is not elastic.
inline void restore_inelastic_lanes(const BondLanes &b, const BondColumns &h) {
  for (int l = 0; l < kBatchLanes; ++l) {
    if (b.elastic[l]) continue;
    h.delta_max_m[l] = b.old_delta_max_m[l];
    h.twist_moment_Nm[l] = b.old_twist_moment_Nm[l];
    for (int a = 0; a < 3; ++a) {
      h.shear_force_N[a][l] = b.old_shear_force_N[a][l];
      h.bend_moment_Nm[a][l] = b.old_bend_moment_Nm[a][l];
      h.normal_old[a][l] = b.old_normal_old[a][l];
    }
  }
}

// The elastic bond_step<Moments, ShearFailure, Softening, Coulomb, Update>() of every lane of
// lanes, on the history columns h. dt_s: time step [s] (0 in a run's set-up evaluation).
template <bool Moments, bool ShearFailure, bool Softening, bool Coulomb,
          FrameUpdate Update = FrameUpdate::Exact>
inline void bond_batch_elastic_step(BondLanes &b, const BondColumns &h, double dt_s) {
  using namespace batch_detail;
#pragma omp simd
  for (int l = 0; l < kBatchLanes; ++l) {
    // The pair frame of pair_motion(), piece by piece.
    const double r1 = b.r1_m[l], r2 = b.r2_m[l];
    const double dist = std::sqrt(b.rsq_m2[l]);
    const Vec3 n = scale(1.0 / dist, lane(b.d_m, l));
    const double arm1 = contact_arm_m(dist, r1, r2), arm2 = contact_arm_m(dist, r2, r1);
    const Vec3 w1 = lane(b.w1, l), w2 = lane(b.w2, l);
    const Vec3 dshear =
        contact_shear_increment_m(n, arm1, arm2, lane(b.v1, l), lane(b.v2, l), w1, w2, dt_s);
    const Vec3 dtheta = relative_rotation_rad(w1, w2, dt_s);
    const double spin = contact_spin_rad(n, w1, w2, dt_s);
    // Section and stiffnesses (bond_section.h). The store fix gathers beta, chi and tan(phi)
    // only for the variants that use them; otherwise beta multiplies zeros (theta, Mt), and
    // chi and tan(phi) are not read.
    const BondConstants k = bond_constants_prepared(b.lambda[l] * (r2 < r1 ? r2 : r1), r1 + r2,
                                                    b.modulus_Pa[l], b.inv_kappa[l], b.beta[l],
                                                    Softening ? b.chi[l] : 0.0, b.tan_phi[l]);
    const double area = k.area_m2, kn = k.kn_N_per_m, ks = k.ks_N_per_m;
    const double kb = k.bend_Nm_per_rad, kt = k.twist_Nm_per_rad;
    // Objective rotation: q = q_spin q_tilt, q_tilt = (1 + c, n_old x n) unnormalised
    // (frame_rotation.h), written out here: GCC does not vectorize the lanes around a function
    // that returns the quaternion as a struct.
    const Vec3 n_old = lane(h.normal_old, l);
    const double c = dot(n_old, n);
    const Vec3 tu = cross(n_old, n);
    const double tw = 1.0 + c, k_rot = 1.0 / tw;
    const double phi = 0.5 * spin, p2 = phi * phi;
    constexpr double k24 = 1.0 / 24.0, k6 = 1.0 / 6.0, k120 = 1.0 / 120.0;
    const double ch = 1.0 - 0.5 * p2 + p2 * p2 * k24;
    const double sh = phi * (1.0 - p2 * k6 + p2 * p2 * k120);
    const Vec3 su = scale(sh, n), sxt = cross(su, tu);
    const double qw = ch * tw - dot(su, tu);
    const Vec3 qu = {ch * tu.x + tw * su.x + sxt.x, ch * tu.y + tw * su.y + sxt.y,
                     ch * tu.z + tw * su.z + sxt.z};
    const bool rotation_ok =
        Update == FrameUpdate::Project || ((c > -1.0 + 1e-12) & (std::fabs(phi) < 1e-3));
    const Vec3 phi_mean = scale(phi, {n_old.x + n.x, n_old.y + n.y, n_old.z + n.z});
    const auto turn = [&](const Vec3 &v) {
      return Update == FrameUpdate::Exact ? rotate(v, qu, qw, k_rot, n) : project(v, phi_mean, n);
    };
    // Normal component on the elastic branch (Ma & Huang Fig. 1): F = k_l delta_n.
    const double delta_n = dist - h.ref_distance_m[l];
    const double f_max = h.sigma_c_Pa[l] * area;
    const bool intact = (h.state[l] == kStateBonded) & (h.softened[l] == 0.0);
    const double force_n = kn * delta_n;
    // delta_n <= delta1 = F_max / k_l, times k_l > 0 (no division in the lanes).
    const bool on_elastic_branch = (kn > 0.0) & (force_n <= f_max);
    const double dmax = h.delta_max_m[l];
    const double delta_max = (delta_n >= 0.0) & (delta_n >= dmax) ? delta_n : dmax;
    // Shear, twisting and bending springs on the rotated history.
    const Vec3 fs = in_plane_spring(turn(lane(h.shear_force_N, l)), ks, dshear, n);
    Vec3 mb = {0.0, 0.0, 0.0};
    double mt = 0.0;
    if (Moments) {
      mt = h.twist_moment_Nm[l] - kt * dot(dtheta, n);
      mb = in_plane_spring(turn(lane(h.bend_moment_Nm, l)), kb, dtheta, n);
    }
    // Eq. 1 and Eq. 2 must both stay unmet (their division-free forms, bond_failure.h).
    const bool tensile = tensile_failure_multiplied(force_n, std::sqrt(dot(mb, mb)), kn, kb,
                                                    k.radius_m, k.beta, f_max, k.chi);
    bool shear = false;
    if (ShearFailure) {
      const double strength_a =
          Coulomb ? shear_strength_times_area_N(h.tau_c_Pa[l], force_n, area, k.tan_phi, f_max)
                  : h.tau_c_Pa[l] * area;
      shear = shear_failure_multiplied(std::sqrt(dot(fs, fs)), mt, area, k.radius_m, k.polar_m4,
                                       k.beta, strength_a);
    }
    b.elastic[l] = intact & rotation_ok & on_elastic_branch & !tensile & !shear;
    // The updated history into every lane, the old one kept aside: plain stores, which the
    // lanes write together (a select of old and new would become masked stores, slow on some
    // CPUs); restore_inelastic_lanes() puts the old history back where the lane is not elastic.
    b.old_delta_max_m[l] = dmax;
    b.old_twist_moment_Nm[l] = h.twist_moment_Nm[l];
    set_lane(b.old_shear_force_N, l, lane(h.shear_force_N, l));
    set_lane(b.old_bend_moment_Nm, l, lane(h.bend_moment_Nm, l));
    set_lane(b.old_normal_old, l, n_old);
    h.delta_max_m[l] = delta_max;
    h.twist_moment_Nm[l] = mt;
    set_lane(h.shear_force_N, l, fs);
    set_lane(h.bend_moment_Nm, l, mb);
    set_lane(h.normal_old, l, n);
    // Forces and moments on 2, torques about the particle centres.
    const Vec3 f2 = axpy(-force_n, n, fs), moment = axpy(mt, n, mb);
    set_lane(b.force_on_2_N, l, f2);
    set_lane(b.torque_1_Nm, l, torque_on_1_Nm(n, arm1, f2, moment));
    set_lane(b.torque_2_Nm, l, torque_on_2_Nm(n, arm2, f2, moment));
  }
  restore_inelastic_lanes(b, h);
}

}  // namespace softbond
