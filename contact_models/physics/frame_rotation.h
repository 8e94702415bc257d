// Objective rotation of stored contact-plane vectors (shear force, bending moment) when the
// contact normal turns, spec section 4.4: tilt n_old -> n_new (Rodrigues), spin about n_new,
// re-project onto the new plane.
#pragma once

#include <cmath>

#include "math_util.h"

namespace softbond {

// Rodrigues rotation of v about the unit axis k by the angle whose cosine / sine are c / s.
inline void rotate_about_axis(double v[3], const double k[3], double c, double s) {
  double kxv[3];
  cross3(k, v, kxv);
  const double kv = dot3(k, v);
  for (int i = 0; i < 3; ++i) v[i] = v[i] * c + kxv[i] * s + k[i] * kv * (1.0 - c);
}

// Minimal rotation taking unit a to unit b applied to v, with axis a x b (|a x b| = sin):
// v' = c v + (a x b) x v + (a x b)((a x b).v)/(1 + c). Dividing by 1 + c instead of sin^2
// keeps it exact as a -> b; for antiparallel normals (c -> -1) the tilt is skipped.
inline void tilt(double v[3], const double a[3], const double b[3]) {
  const double c = dot3(a, b);
  if (c <= -1.0 + 1e-12) return;
  double axb[3], axbxv[3];
  cross3(a, b, axb);
  cross3(axb, v, axbxv);
  const double w = dot3(axb, v) / (1.0 + c);
  for (int i = 0; i < 3; ++i) v[i] = c * v[i] + axbxv[i] + w * axb[i];
}

// Normalises a copy of n into out; returns false for a zero vector.
inline bool unit_copy(const double n[3], double out[3]) {
  const double len = norm3(n);
  if (!(len > 0.0)) return false;
  for (int i = 0; i < 3; ++i) out[i] = n[i] / len;
  return true;
}

// cos and sin of a small spin angle: Taylor series below 1e-3 rad (the next terms are
// below 1e-21, under double rounding), libm above.
inline void small_angle_cos_sin(double phi, double &c, double &s) {
  if (std::fabs(phi) < 1e-3) {
    const double p2 = phi * phi;
    c = 1.0 - 0.5 * p2 + p2 * p2 / 24.0;
    s = phi * (1.0 - p2 / 6.0 + p2 * p2 / 120.0);
    return;
  }
  c = std::cos(phi);
  s = std::sin(phi);
}

// The rotation of one step, built once and applied to every stored vector of a contact:
// tilt from unit n_old to unit n_new, spin about n_new, re-projection (spec section 4.4).
struct PlaneRotation {
  double n[3];     // n_new [-]
  double c;        // n_old . n_new [-]
  double axb[3];   // n_old x n_new [-]
  double inv_1pc;  // 1/(1 + c) [-]
  bool tilt;       // false for (anti)parallel-degenerate tilt
  bool spin;       // spin angle non-zero
  double cs, sn;   // cos, sin of the spin angle [-]
};

inline PlaneRotation make_plane_rotation(const double n_old[3], const double n_new[3],
                                         double spin_rad) {
  PlaneRotation r;
  copy3(n_new, r.n);
  r.c = dot3(n_old, n_new);
  r.tilt = r.c > -1.0 + 1e-12;
  cross3(n_old, n_new, r.axb);
  r.inv_1pc = r.tilt ? 1.0 / (1.0 + r.c) : 0.0;
  r.spin = spin_rad != 0.0;
  small_angle_cos_sin(spin_rad, r.cs, r.sn);
  return r;
}

// Works on local copies so that the compiler need not assume v aliases r.
inline void apply_plane_rotation(const PlaneRotation &r, double v[3]) {
  double x = v[0], y = v[1], z = v[2];
  const double n0 = r.n[0], n1 = r.n[1], n2 = r.n[2];
  if (r.tilt) {
    const double a0 = r.axb[0], a1 = r.axb[1], a2 = r.axb[2];
    const double w = (a0 * x + a1 * y + a2 * z) * r.inv_1pc;
    const double tx = r.c * x + (a1 * z - a2 * y) + w * a0;
    const double ty = r.c * y + (a2 * x - a0 * z) + w * a1;
    const double tz = r.c * z + (a0 * y - a1 * x) + w * a2;
    x = tx, y = ty, z = tz;
  }
  if (r.spin) {
    const double kv = (n0 * x + n1 * y + n2 * z) * (1.0 - r.cs);
    const double sx = x * r.cs + (n1 * z - n2 * y) * r.sn + n0 * kv;
    const double sy = y * r.cs + (n2 * x - n0 * z) * r.sn + n1 * kv;
    const double sz = z * r.cs + (n0 * y - n1 * x) * r.sn + n2 * kv;
    x = sx, y = sy, z = sz;
  }
  const double vn = n0 * x + n1 * y + n2 * z;  // re-projection onto the plane
  v[0] = x - vn * n0;
  v[1] = y - vn * n1;
  v[2] = z - vn * n2;
}

// Spec section 4.4. spin_rad = ((w1 + w2)/2 . n) dt [rad]. The normals need not be exactly
// unit (they are normalised here); a zero n_old skips the tilt, a zero n_new leaves v unchanged.
inline void rotate_into_plane(double v[3], const double n_old[3], const double n_new[3],
                              double spin_rad) {
  double a[3], b[3];
  if (!unit_copy(n_new, b)) return;
  if (!unit_copy(n_old, a)) copy3(b, a);
  apply_plane_rotation(make_plane_rotation(a, b, spin_rad), v);
}

}  // namespace softbond
