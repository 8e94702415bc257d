// The elastic step of kBatchLanes intact, unsoftened bonds at once, in structure-of-arrays form
// so that the compiler computes the lanes in SIMD registers (issue 12). It is bond_step() of
// bond_law.h restricted to the case that dominates every run: the bond stays on the elastic
// branch (Ma & Huang Fig. 1, delta_n <= delta1), meets neither Eq. 1 nor Eq. 2, and, with the
// exact rotation, turns by less than the small-angle series' range and not by 180 degrees. A lane
// outside that case is flagged (elastic = 0) and its history is left as it was, for the caller to
// run the scalar bond_step() on it; so softening, breaks and their records have one implementation
// only. Every formula is the one of the scalar law, in its order of operations (bond_section.h,
// frame_rotation.h, frame_projection.h, normal_softening.h, bond_shear.h, bond_moments.h,
// bond_failure.h); a lane therefore agrees with bond_step() up to floating-point contraction
// (test_bond_batch.cpp). The section (bond_section.h) and the failure tests (bond_failure.h,
// normal_softening.h) are the scalar functions themselves. The vector operations (rotation,
// projection, springs) are restated below on three scalars: GCC 12 does not vectorize the lane
// loop when it passes local double[3] arrays to the scalar functions ("no vectype"). That holds for
// the decision too: the tests above use this step's roundings, so a bond within a few ulps of
// delta1, delta_c or its shear strength can soften or break one step later or earlier than in the
// scalar step, as with any change of summation order.
//
// Frame: particle 1 = lower atom ID, n = (x2 - x1)/|x2 - x1|, forces and moments on 2 (bond_law.h).
#pragma once

#include <cmath>

#include "bond_law.h"
#include "math_util.h"

namespace softbond {

constexpr int kBatchLanes = 8;

// One bond per lane. Inputs are read, the history fields are updated in the lanes whose
// elastic flag is set on return, the outputs are written in every lane.
struct alignas(64) BondBatch {
  template <typename T>
  using Lanes = T[kBatchLanes];
  // Pair kinematics and radii.
  Lanes<double> d_m[3];        // x2 - x1 [m]
  Lanes<double> rsq_m2;        // |x2 - x1|^2 [m^2]
  Lanes<double> r1_m, r2_m;    // radii of particles 1 and 2 [m]
  Lanes<double> v1[3], v2[3];  // velocities [m/s]
  Lanes<double> w1[3], w2[3];  // angular velocities [rad/s]
  // Type-pair constants (PairParams).
  Lanes<double> modulus_Pa;  // Ebar_c [Pa]
  Lanes<double> inv_kappa;   // 1/kappabar [-]
  Lanes<double> lambda;      // bond radius multiplier [-]
  Lanes<double> beta;        // moment contribution factor [-]
  Lanes<double> chi;         // softening coefficient [-]
  Lanes<double> tan_phi;     // tan of the bond friction angle [-]
  // History (BondHistory fields the elastic step reads or writes).
  Lanes<double> ref_distance_m;
  Lanes<double> delta_max_m;
  Lanes<double> shear_force_N[3];
  Lanes<double> bend_moment_Nm[3];
  Lanes<double> twist_moment_Nm;
  Lanes<double> normal_old[3];
  Lanes<double> sigma_c_Pa;
  Lanes<double> tau_c_Pa;
  // Outputs.
  Lanes<double> force_on_2_N[3];  // -Fb_n n + Fb_s on particle 2 [N]
  Lanes<double> torque_1_Nm[3];   // (x_c - x1) x F1 - M on particle 1 [N m]
  Lanes<double> torque_2_Nm[3];   // (x_c - x2) x F2 + M on particle 2 [N m]
  Lanes<long long> elastic;       // 1: updated here; 0: history untouched, run bond_step()
};

namespace batch_detail {

// Lane l of a 3-vector stored as three lane arrays.
struct Vec {
  double x, y, z;
};
inline Vec load(const BondBatch::Lanes<double> (&a)[3], int l) {
  return {a[0][l], a[1][l], a[2][l]};
}
inline void store(BondBatch::Lanes<double> (&a)[3], int l, const Vec &v) {
  a[0][l] = v.x;
  a[1][l] = v.y;
  a[2][l] = v.z;
}
inline double dot(const Vec &a, const Vec &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec cross(const Vec &a, const Vec &b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec axpy(double s, const Vec &a, const Vec &v) {  // v + s a (axpy3)
  return {v.x + s * a.x, v.y + s * a.y, v.z + s * a.z};
}
inline Vec scale(double s, const Vec &a) { return {s * a.x, s * a.y, s * a.z}; }
// v - k (d - (d.n) n): add_in_plane_spring_increment of math_util.h.
inline Vec in_plane_spring(const Vec &v, double k, const Vec &d, const Vec &n) {
  const Vec d_in_plane = axpy(-dot(d, n), n, d);
  return axpy(-k, d_in_plane, v);
}
// apply_plane_rotation of frame_rotation.h.
inline Vec rotate(const Vec &v, const Vec &u, double w, double k, const Vec &n) {
  const double t0 = u.y * v.z - u.z * v.y, t1 = u.z * v.x - u.x * v.z, t2 = u.x * v.y - u.y * v.x;
  const double rx = v.x + k * (w * t0 + (u.y * t2 - u.z * t1));
  const double ry = v.y + k * (w * t1 + (u.z * t0 - u.x * t2));
  const double rz = v.z + k * (w * t2 + (u.x * t1 - u.y * t0));
  const double vn = n.x * rx + n.y * ry + n.z * rz;
  return {rx - vn * n.x, ry - vn * n.y, rz - vn * n.z};
}

// apply_plane_projection of frame_projection.h ('rotation project'); m = phi (n_old + n)/2.
inline Vec project(const Vec &v, const Vec &m, const Vec &n) {
  const double old2 = dot(v, v);
  const Vec s = {v.x + (m.y * v.z - m.z * v.y), v.y + (m.z * v.x - m.x * v.z),
                 v.z + (m.x * v.y - m.y * v.x)};
  const Vec p = axpy(-dot(s, n), n, s);
  const double new2 = dot(p, p);
  const double rescale = std::sqrt(old2 / new2);  // no branch: the lanes run together
  return scale(new2 > 0.0 ? rescale : 0.0, p);
}

}  // namespace batch_detail

// The elastic bond_step<Moments, ShearFailure, Softening, Coulomb, FrameUpdate::Exact>() of
// every lane, with the pair frame (BondGlue::frame_geometry, frame_motion) and the section
// (bond_constants_prepared) computed here too. dt_s: time step [s].
template <bool Moments, bool ShearFailure, bool Softening, bool Coulomb,
          FrameUpdate Update = FrameUpdate::Exact>
inline void bond_batch_elastic_step(BondBatch &b, double dt_s) {
  using namespace batch_detail;
#pragma omp simd
  for (int l = 0; l < kBatchLanes; ++l) {
    // Frame: n, lever arms (x_c - x1 = arm1 n, x_c - x2 = -arm2 n), increments of the step.
    const double dist = std::sqrt(b.rsq_m2[l]);
    const Vec n = scale(1.0 / dist, load(b.d_m, l));
    const double r1 = b.r1_m[l], r2 = b.r2_m[l];
    const double half_gap = 0.5 * (dist - r1 - r2);
    const double arm1 = r1 + half_gap, arm2 = r2 + half_gap;
    const Vec v1 = load(b.v1, l), v2 = load(b.v2, l), w1 = load(b.w1, l), w2 = load(b.w2, l);
    const Vec w1n = cross(w1, n), w2n = cross(w2, n);
    const Vec dv = {(v2.x - arm2 * w2n.x) - (v1.x + arm1 * w1n.x),
                    (v2.y - arm2 * w2n.y) - (v1.y + arm1 * w1n.y),
                    (v2.z - arm2 * w2n.z) - (v1.z + arm1 * w1n.z)};
    const double dvn = dot(dv, n);
    const Vec dshear = scale(dt_s, axpy(-dvn, n, dv));
    const Vec dtheta = {(w2.x - w1.x) * dt_s, (w2.y - w1.y) * dt_s, (w2.z - w1.z) * dt_s};
    const Vec wsum = {w1.x + w2.x, w1.y + w2.y, w1.z + w2.z};
    const double spin = 0.5 * dot(wsum, n) * dt_s;
    // Section and stiffnesses (bond_section.h). BondBatcher::add gathers beta, chi and tan(phi)
    // only for the variants that use them; otherwise beta multiplies zeros (theta, Mt), and
    // chi and tan(phi) are not read.
    const BondConstants k = bond_constants_prepared(b.lambda[l] * (r2 < r1 ? r2 : r1), r1 + r2,
                                                    b.modulus_Pa[l], b.inv_kappa[l], b.beta[l],
                                                    Softening ? b.chi[l] : 0.0, b.tan_phi[l]);
    const double area = k.area_m2, kn = k.kn_N_per_m, ks = k.ks_N_per_m;
    const double kb = k.bend_Nm_per_rad, kt = k.twist_Nm_per_rad;
    // Objective rotation: q = q_spin q_tilt, q_tilt = (1 + c, n_old x n) unnormalised.
    const Vec n_old = load(b.normal_old, l);
    const double c = dot(n_old, n);
    const Vec tu = cross(n_old, n);
    const double tw = 1.0 + c, k_rot = 1.0 / tw;
    const double phi = 0.5 * spin, p2 = phi * phi;
    constexpr double k24 = 1.0 / 24.0, k6 = 1.0 / 6.0, k120 = 1.0 / 120.0;
    const double ch = 1.0 - 0.5 * p2 + p2 * p2 * k24;
    const double sh = phi * (1.0 - p2 * k6 + p2 * p2 * k120);
    const Vec su = scale(sh, n), sxt = cross(su, tu);
    const double qw = ch * tw - dot(su, tu);
    const Vec qu = {ch * tu.x + tw * su.x + sxt.x, ch * tu.y + tw * su.y + sxt.y,
                    ch * tu.z + tw * su.z + sxt.z};
    const bool rotation_ok =
        Update == FrameUpdate::Project || ((c > -1.0 + 1e-12) & (std::fabs(phi) < 1e-3));
    const Vec phi_mean = scale(phi, {n_old.x + n.x, n_old.y + n.y, n_old.z + n.z});
    const auto turn = [&](const Vec &v) {
      return Update == FrameUpdate::Exact ? rotate(v, qu, qw, k_rot, n) : project(v, phi_mean, n);
    };
    // Normal component on the elastic branch (Ma & Huang Fig. 1): F = k_l delta_n.
    const double delta_n = dist - b.ref_distance_m[l];
    const double f_max = b.sigma_c_Pa[l] * area;
    const bool on_elastic_branch = (kn > 0.0) & (delta_n <= softening_peak_stretch_m(f_max, kn));
    const double force_n = kn * delta_n;
    const double dmax = b.delta_max_m[l];
    const double delta_max = (delta_n >= 0.0) & (delta_n >= dmax) ? delta_n : dmax;
    // Shear, twisting and bending springs on the rotated history.
    const Vec fs = in_plane_spring(turn(load(b.shear_force_N, l)), ks, dshear, n);
    Vec mb = {0.0, 0.0, 0.0};
    double mt = 0.0;
    if (Moments) {
      mt = b.twist_moment_Nm[l] - kt * dot(dtheta, n);
      mb = in_plane_spring(turn(load(b.bend_moment_Nm, l)), kb, dtheta, n);
    }
    // Eq. 1 and Eq. 2 must both stay unmet.
    const double theta_any = std::sqrt(dot(mb, mb)) / kb;  // no branch: the lanes run together
    const double theta = kb > 0.0 ? theta_any : 0.0;
    const double delta_c = critical_stretch_m(f_max, kn, k.chi);  // Eq. 3
    const bool tensile = tensile_failure(delta_n, theta, k.radius_m, k.beta, delta_c);
    bool shear = false;
    if (ShearFailure) {
      const double tau =
          shear_stress_Pa(std::sqrt(dot(fs, fs)), mt, area, k.radius_m, k.polar_m4, k.beta);
      const double strength =
          Coulomb ? shear_strength_Pa(b.tau_c_Pa[l], force_n, area, k.tan_phi, b.sigma_c_Pa[l])
                  : b.tau_c_Pa[l];
      shear = tau >= strength;
    }
    const bool elastic = rotation_ok & on_elastic_branch & !tensile & !shear;
    b.elastic[l] = elastic;
    // History of an elastic lane.
    const auto keep = [elastic](double updated, double old) { return elastic ? updated : old; };
    b.delta_max_m[l] = keep(delta_max, dmax);
    b.twist_moment_Nm[l] = keep(mt, b.twist_moment_Nm[l]);
    store(b.shear_force_N, l,
          {keep(fs.x, b.shear_force_N[0][l]), keep(fs.y, b.shear_force_N[1][l]),
           keep(fs.z, b.shear_force_N[2][l])});
    store(b.bend_moment_Nm, l,
          {keep(mb.x, b.bend_moment_Nm[0][l]), keep(mb.y, b.bend_moment_Nm[1][l]),
           keep(mb.z, b.bend_moment_Nm[2][l])});
    store(b.normal_old, l, {keep(n.x, n_old.x), keep(n.y, n_old.y), keep(n.z, n_old.z)});
    // Forces and moments on 2, torques about the particle centres (BondGlue::apply).
    const Vec f2 = axpy(-force_n, n, fs);
    const Vec m = axpy(mt, n, mb);
    const Vec nxf = cross(n, f2);
    store(b.force_on_2_N, l, f2);
    store(b.torque_2_Nm, l, {-arm2 * nxf.x + m.x, -arm2 * nxf.y + m.y, -arm2 * nxf.z + m.z});
    store(b.torque_1_Nm, l, {-arm1 * nxf.x - m.x, -arm1 * nxf.y - m.y, -arm1 * nxf.z - m.z});
  }
}

}  // namespace softbond
