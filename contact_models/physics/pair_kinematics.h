// Kinematics of a bonded pair and the loads its bond puts on the two particles (doc/model.md,
// "Pair frame"). The one implementation: the batched step (bond_batch.h) calls it in every SIMD
// lane, the scalar fallback (bond_step of bond_law.h, through the bond store fix) on one bond.
//
// Canonical frame: particle 1 = lower atom ID, 2 = higher, n = (x2 - x1)/|x2 - x1|. The contact
// point x_c lies halfway across the surface gap: x_c - x1 = arm1 n, x_c - x2 = -arm2 n.
// Written on three scalars (Vec3), not double[3]: GCC vectorizes a lane loop over these
// functions, not over functions that take local arrays.
#pragma once

#include <cmath>

namespace softbond {

struct Vec3 {
  double x, y, z;
};

inline Vec3 vec3(const double a[3]) { return {a[0], a[1], a[2]}; }
inline void store3(const Vec3 &v, double out[3]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
inline double dot(const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3 &a, const Vec3 &b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3 axpy(double s, const Vec3 &a, const Vec3 &v) {  // v + s a
  return {v.x + s * a.x, v.y + s * a.y, v.z + s * a.z};
}
inline Vec3 scale(double s, const Vec3 &a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 minus(const Vec3 &a, const Vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 plus(const Vec3 &a, const Vec3 &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// The pieces of the pair frame, each a small function: the batched step calls them in every
// lane (GCC does not vectorize a lane loop that holds a PairMotion), pair_motion() assembles
// them for the scalar step.

// Surface gap split evenly: |x_c - x1| = R1 + g/2 [m] (arm of particle 1; swap the radii for 2).
inline double contact_arm_m(double distance_m, double r_own_m, double r_other_m) {
  return r_own_m + 0.5 * (distance_m - r_own_m - r_other_m);
}

// Tangential displacement of 2 relative to 1 at x_c in one step [m]: v_c = (v2 + w2 x (x_c - x2))
// - (v1 + w1 x (x_c - x1)) without its normal part, times dt.
inline Vec3 contact_shear_increment_m(const Vec3 &n, double arm1_m, double arm2_m, const Vec3 &v1,
                                      const Vec3 &v2, const Vec3 &w1, const Vec3 &w2, double dt) {
  const Vec3 w1n = cross(w1, n), w2n = cross(w2, n);
  const Vec3 dv = {(v2.x - arm2_m * w2n.x) - (v1.x + arm1_m * w1n.x),
                   (v2.y - arm2_m * w2n.y) - (v1.y + arm1_m * w1n.y),
                   (v2.z - arm2_m * w2n.z) - (v1.z + arm1_m * w1n.z)};
  return scale(dt, axpy(-dot(dv, n), n, dv));
}

// (w2 - w1) dt [rad].
inline Vec3 relative_rotation_rad(const Vec3 &w1, const Vec3 &w2, double dt) {
  return scale(dt, minus(w2, w1));
}

// ((w1 + w2)/2 . n) dt, the spin of the contact plane in one step [rad].
inline double contact_spin_rad(const Vec3 &n, const Vec3 &w1, const Vec3 &w2, double dt) {
  return 0.5 * dot(plus(w1, w2), n) * dt;
}

// Geometry of the pair now and its motion over one step of dt.
struct PairMotion {
  Vec3 normal;         // n [-], unit
  double distance_m;   // |x2 - x1| [m]
  double arm1_m;       // |x_c - x1| = R1 + g/2 [m]
  double arm2_m;       // |x_c - x2| = R2 + g/2 [m]
  Vec3 dshear_m;       // shear displacement of 2 relative to 1 at x_c in this step [m]
  Vec3 dtheta_rad;     // (w2 - w1) dt [rad]
  double spin_rad;     // ((w1 + w2)/2 . n) dt, spin of the contact plane in this step [rad]
};

// d = x2 - x1 [m], rsq = |d|^2 [m^2], radii [m], velocities [m/s], angular velocities [rad/s],
// dt [s] (0: no increments, as in a run's set-up evaluation).
inline PairMotion pair_motion(const Vec3 &d, double rsq, double r1, double r2, const Vec3 &v1,
                              const Vec3 &v2, const Vec3 &w1, const Vec3 &w2, double dt) {
  PairMotion m;
  m.distance_m = std::sqrt(rsq);
  m.normal = scale(1.0 / m.distance_m, d);
  m.arm1_m = contact_arm_m(m.distance_m, r1, r2);
  m.arm2_m = contact_arm_m(m.distance_m, r2, r1);
  m.dshear_m = contact_shear_increment_m(m.normal, m.arm1_m, m.arm2_m, v1, v2, w1, w2, dt);
  m.dtheta_rad = relative_rotation_rad(w1, w2, dt);
  m.spin_rad = contact_spin_rad(m.normal, w1, w2, dt);
  return m;
}

// Torques about the particle centres from a bond force F2 on particle 2 and a bond moment M on
// 2, both at x_c: T1 = (x_c - x1) x F1 - M = -arm1 n x F2 - M (F1 = -F2), T2 = (x_c - x2) x F2 + M
// = -arm2 n x F2 + M [N m].
inline Vec3 torque_on_1_Nm(const Vec3 &n, double arm1_m, const Vec3 &force_on_2_N,
                           const Vec3 &moment_on_2_Nm) {
  return minus(scale(-arm1_m, cross(n, force_on_2_N)), moment_on_2_Nm);
}
inline Vec3 torque_on_2_Nm(const Vec3 &n, double arm2_m, const Vec3 &force_on_2_N,
                           const Vec3 &moment_on_2_Nm) {
  return plus(scale(-arm2_m, cross(n, force_on_2_N)), moment_on_2_Nm);
}

// The loads on both particles.
struct PairLoads {
  Vec3 force_on_2_N;  // F2 [N]
  Vec3 torque_1_Nm;   // T1 [N m]
  Vec3 torque_2_Nm;   // T2 [N m]
};

inline PairLoads pair_loads(const PairMotion &m, const Vec3 &force_on_2_N,
                            const Vec3 &moment_on_2_Nm) {
  return {force_on_2_N, torque_on_1_Nm(m.normal, m.arm1_m, force_on_2_N, moment_on_2_Nm),
          torque_on_2_Nm(m.normal, m.arm2_m, force_on_2_N, moment_on_2_Nm)};
}

}  // namespace softbond
