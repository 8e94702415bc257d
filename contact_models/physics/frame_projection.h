// Approximate objective rotation of stored contact-plane vectors ('rotation project'): the
// PFC / LIGGGHTS-style update that builds no rotation. Per step, for a stored in-plane vector v
// (shear force, bending moment):
//   1. spin about the mean normal m = (n_old + n_new)/2 to first order: v1 = v + phi (m x v),
//      phi = ((w1 + w2)/2 . n) dt [rad];
//   2. projection onto the new contact plane: v2 = v1 - (v1 . n_new) n_new;
//   3. rescaling to the old magnitude: v' = v2 |v| / |v2| (v' = 0 if v2 = 0).
// Step 2 leaves a tilt of angle theta exact in direction for the component along the tilt
// direction and for the one along the tilt axis separately; for a mixture the direction error
// is O(theta^2) per step. Step 1 turns by atan(phi) instead of phi (O(phi^3) per step).
// Compare frame_rotation.h (exact: one quaternion per step).
#pragma once

#include <cmath>

#include "math_util.h"

namespace softbond {

// The part of the update shared by every stored vector of a contact.
struct PlaneProjection {
  double n[3];         // n_new [-]
  double phi_mean[3];  // phi (n_old + n_new)/2 [rad]
};

inline PlaneProjection make_plane_projection(const double n_old[3], const double n_new[3],
                                             double spin_rad) {
  PlaneProjection p;
  const double half_phi = 0.5 * spin_rad;
  for (int i = 0; i < 3; ++i) {
    p.n[i] = n_new[i];
    p.phi_mean[i] = half_phi * (n_old[i] + n_new[i]);
  }
  return p;
}

// Steps 1-3 above on v, in place.
inline void apply_plane_projection(const PlaneProjection &p, double v[3]) {
  const double x = v[0], y = v[1], z = v[2];
  const double old2 = x * x + y * y + z * z;
  const double m0 = p.phi_mean[0], m1 = p.phi_mean[1], m2 = p.phi_mean[2];
  const double sx = x + (m1 * z - m2 * y);  // v + phi m x v
  const double sy = y + (m2 * x - m0 * z);
  const double sz = z + (m0 * y - m1 * x);
  const double sn = sx * p.n[0] + sy * p.n[1] + sz * p.n[2];
  const double px = sx - sn * p.n[0], py = sy - sn * p.n[1], pz = sz - sn * p.n[2];
  const double new2 = px * px + py * py + pz * pz;
  const double scale = new2 > 0.0 ? std::sqrt(old2 / new2) : 0.0;
  v[0] = scale * px;
  v[1] = scale * py;
  v[2] = scale * pz;
}

// One vector, for tests and callers with a single stored vector.
inline void project_into_plane(double v[3], const double n_old[3], const double n_new[3],
                               double spin_rad) {
  apply_plane_projection(make_plane_projection(n_old, n_new, spin_rad), v);
}

}  // namespace softbond
